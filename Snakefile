# thickness-bench: every experiment, figure and table of the paper's Section 5.
#
#   snakemake --cores 2                                   # paper scale (config/config.yaml)
#   snakemake --cores 2 --configfile config/smoke.yaml    # the whole DAG in miniature
#   snakemake --cores 2 --configfile config/real.yaml     # + the real meshes of ../shared/meshes
#
# Data flow: shapes -> distorted meshes -> seeded runs -> metrics tables -> figures -> report,
# with each stage's rules beside its code (analytic/, distortions/, thickness/, metrics/,
# reports/). Outputs go to results/ (git-ignored).

import os
import sys
from pathlib import Path

import jsonschema
import yaml
from snakemake.utils import validate

# Estimate jobs set their own ray-casting threads; keep BLAS from oversubscribing the cores.
for _variable in ("OMP_NUM_THREADS", "OPENBLAS_NUM_THREADS", "MKL_NUM_THREADS"):
    os.environ.setdefault(_variable, "1")

ROOT = Path(workflow.basedir)
configfile: str(ROOT / "config" / "config.yaml")


def check_config(config, schema_path):
    """Stop before any job, with one line naming the first wrong key or value."""
    with open(schema_path) as handle:
        schema = yaml.safe_load(handle)
    error = jsonschema.exceptions.best_match(jsonschema.Draft202012Validator(schema).iter_errors(config))
    if error is not None:
        key = ".".join(str(p) for p in error.absolute_path) or "(top level)"
        sys.exit(f"config error at key {key}: {error.message}")


check_config(config, ROOT / "config" / "schema.yaml")
validate(config, str(ROOT / "config" / "schema.yaml"))  # fills in the defaults

from analytic.mesh_catalog import mesh_catalog
from analytic.source_hash import source_hash
from distortions import names as _distortion_names
from distortions.plan import POSE_SET, plan

try:
    MESHES = mesh_catalog(config, ROOT)
    DISTORTED, SKIPPED = plan(config, MESHES)
except ValueError as error:
    sys.exit(f"config error: {error}")
for _skip in SKIPPED:
    print(f"skipping {_skip['distortion']} at {_skip['level']} on {_skip['mesh']}: "
          f"{_skip['reason']}", file=sys.stderr)

METHODS = list(config["methods"])
CODE = {stage: source_hash(ROOT / stage) for stage in
        ("analytic", "distortions", "thickness", "metrics", "reports")}


def _alternatives(names):
    """A regex matching exactly these names (and nothing when there is none)."""
    import re
    return "|".join(re.escape(n) for n in names) if names else "(?!x)x"


wildcard_constraints:
    mesh=_alternatives(MESHES),
    method=_alternatives(METHODS),
    level=r"-?[0-9][0-9.]*",
    distortion=_alternatives(list(_distortion_names()) + [POSE_SET]),


include: "analytic/rules.smk"
include: "distortions/rules.smk"
include: "thickness/rules.smk"
include: "metrics/rules.smk"
include: "reports/rules.smk"


rule all:
    input:
        TABLES,
        FIGURES,
        COLORED,
        "results/report.html",
    default_target: True
