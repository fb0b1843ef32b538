"""Figures, tables and the HTML report of the benchmark: the last stage of the data flow
(pipeline -> meshes -> analytic -> distortions -> thickness -> segmentation -> metrics -> reports).

Every figure step is one module with one public function (``fig07_sphere_torus.py``...)
that is also a Snakemake ``script:``; the look shared by all of them is in :mod:`reports.style`.
"""
