"""The workflow's plumbing, shared by every stage: steps, config, invalidation, environment.

:func:`run_step` runs a stage's step module as a Snakemake ``script:`` (its log, one clear
line on failure); :func:`atomic_output` writes a file all at once or not at all;
``workflow_config`` checks the config against ``config/schema.yaml`` and names the first wrong
key in one line; :func:`source_hash` fingerprints a stage's code, so a change reruns what it
affects; ``software_environment`` records the lock (``uv.lock``) and the installed versions.

Data flows pipeline -> meshes -> analytic -> distortions -> thickness -> segmentation ->
metrics -> reports; this package imports from no other package of the project.
"""

from .atomic_output import atomic_output
from .source_hash import source_hash
from .workflow_step import run_step

__all__ = ["atomic_output", "run_step", "source_hash"]
