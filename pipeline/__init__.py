"""The workflow's plumbing, shared by every stage: steps, config, invalidation, environment.

:func:`run_step` runs a stage's step module as a Snakemake ``script:`` (its log, one clear
line on failure); :func:`atomic_output` writes a file all at once or not at all;
:func:`~pipeline.read_array.read_array` and :func:`~pipeline.read_table.read_table` read a step's result, or fail in one line naming a
damaged or changed file (its SHA-256 recorded by the writer, :func:`record_sha256`);
``workflow_config`` checks the config against ``config/schema.yaml`` and names the first wrong
key in one line; ``job_fingerprint`` fingerprints exactly what each job computes with, so a
change reruns what it affects and nothing else (``python -m pipeline.why`` says why a job
reruns); ``software_environment`` records the lock (``uv.lock``) and the installed versions.

Data flows pipeline -> meshes -> analytic -> distortions -> thickness -> segmentation ->
metrics -> reports; this package imports from no other package of the project.
"""

from .atomic_output import atomic_output
from .recorded_sha256 import file_sha256, record_sha256
from .workflow_step import run_step

__all__ = ["atomic_output", "file_sha256", "record_sha256", "run_step"]
