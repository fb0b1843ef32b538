# The documentation site: .venv/bin/mkdocs build --strict (or: uv run --locked mkdocs serve).
# Pages are Markdown under docs/; the API pages render the packages' numpydoc docstrings.
site_name: thickness-bench
site_description: >-
  A reproducible Snakemake benchmark of local thickness estimators (delta_SDF and the robust t)
  on triangle meshes.
docs_dir: docs
site_dir: site
# the build's own templates and hook live beside the pages, but are not pages
exclude_docs: |
  _overrides/

theme:
  name: material
  font: false            # no external fonts: the built site works offline
  features:
    - navigation.sections
    - navigation.top
    - content.code.copy
    - toc.follow

plugins:
  - search
  - mkdocstrings:
      # docs/_overrides/mkdocstrings/python/material/docstring/parameters.html.jinja: each default
      # in a Parameters table is read from the signature (see the template's comment)
      custom_templates: docs/_overrides/mkdocstrings
      handlers:
        python:
          paths: [.]
          options:
            docstring_style: numpy
            show_source: false
            members_order: source
            heading_level: 2
            show_root_heading: true
            separate_signature: true
            show_signature_annotations: false

# drops the Sphinx roles (":func:") before cross-references in rendered docstrings
hooks:
  - docs/_overrides/sphinx_roles.py

extra_css:
  - stylesheets/extra.css

markdown_extensions:
  - admonition
  - tables
  - toc:
      permalink: true
  - pymdownx.details
  - pymdownx.superfences

# Broken links, anchors and pages fail `mkdocs build --strict`.
validation:
  nav:
    omitted_files: warn
    not_found: warn
    absolute_links: warn
  links:
    not_found: warn
    absolute_links: warn
    unrecognized_links: warn
    anchors: warn

nav:
  - Home: index.md
  - Getting started: getting-started.md
  - Running the benchmark:
      - Profiles, outputs, resuming: profiles.md
      - Your own meshes: own-meshes.md
      - On a SLURM cluster: slurm.md
      - Extending the benchmark: extending.md
  - Methods:
      - The estimators: estimators.md
      - Real meshes and their pitfalls: real-meshes.md
      - Distortions: distortions.md
      - Segmentation: segmentation.md
      - Thickness in 3D, the viewer: viewer.md
      - CGAL as the reference: cgal.md
      - Metrics, seeds, floors, ablation: metrics.md
      - The articulated figure: articulated-figure.md
  - Results: results.md
  - Reproducibility and invalidation: reproducibility.md
  - Reliability under faults: reliability.md
  - Code layout: layout.md
  - API reference:
      - pipeline: api/pipeline.md
      - meshes: api/meshes.md
      - analytic: api/analytic.md
      - distortions: api/distortions.md
      - thickness: api/thickness.md
      - segmentation: api/segmentation.md
      - metrics: api/metrics.md
      - reports: api/reports.md
  - Changelog: changelog.md
