# thickness-bench: every experiment, figure and table of the paper's Section 5.
#
#   snakemake --cores 2                                   # paper scale (config/config.yaml)
#   snakemake --cores 2 --configfile config/smoke.yaml    # the whole DAG in miniature
#   snakemake --cores 2 --configfile config/real.yaml     # + the real meshes of ../shared/meshes
#
# Data flow: shapes and mesh files -> distorted meshes -> seeded runs -> segmentations ->
# metrics tables -> figures -> report, with each stage's planning and rules beside its code
# (STAGE/common.smk and STAGE/rules.smk in analytic/, meshes/, distortions/, thickness/steps/,
# segmentation/, metrics/, reports/; pipeline/ holds the plumbing they share). This file
# validates the config, sets up the jobs' code fingerprints and includes the stages, in the
# order of the data flow. Outputs go to results/ (git-ignored).

import datetime
import os
import sys
from pathlib import Path

from snakemake.exceptions import WorkflowError
from snakemake.utils import min_version, validate

# the lock (uv.lock) holds 9.27, which is what the tests run; the workflow profile
# (profiles/default) and `use rule ... with:` as used here need 8 or later
min_version("8.0")

# Estimate jobs set their own ray-casting threads; keep BLAS from oversubscribing the cores.
for _variable in ("OMP_NUM_THREADS", "OPENBLAS_NUM_THREADS", "MKL_NUM_THREADS"):
    os.environ.setdefault(_variable, "1")

ROOT = Path(workflow.basedir)


configfile: str(ROOT / "config" / "config.yaml")


from pipeline.run_lock import forget_run, record_run, release_stale_lock
from pipeline.workflow_config import alternatives, config_error

# A run killed with SIGKILL (the OOM killer, a power cut) leaves Snakemake's lock behind; the
# next run removes it when the run that took it is gone (a live run's lock stays: Snakemake
# refuses two runs in one directory). With rerun-incomplete (profiles/default) the plain
# command is then the whole recovery (docs/profiles.md, "After a crash").
_released = release_stale_lock()
if _released:
    print(_released, file=sys.stderr)

# Fill in the defaults; stop before any job with one line naming the first wrong key or value
# (Snakemake's own message is a page of schema).
try:
    validate(config, str(ROOT / "config" / "schema.yaml"))
except WorkflowError:
    sys.exit(
        config_error(config, ROOT / "config" / "schema.yaml")
        or "config error: see config/schema.yaml"
    )

from pipeline.job_fingerprint import CONTENT_ADDRESSED_OUTPUT, JobFingerprints
from pipeline.project_bytecode import compile_project_bytecode
from pipeline.scheduler_timers import coalesce_reevaluation_timers
from pipeline.step_job import use_light_preamble
from pipeline.software_environment import environment_mismatch, lock_sha256, write_environment
from distortions import names as _distortion_names
from thickness.estimators import names as _estimator_names

# Every job is a new Python process: its `snakemake` object unpickles without importing
# Snakemake, about 0.1 s of each job's fixed cost (pipeline/step_job.py).
use_light_preamble()
# Snakemake's scheduler starts one more wake-up timer per round, without end while jobs are
# ready: keep one pending (pipeline/scheduler_timers.py).
coalesce_reevaluation_timers()

#: What the run leaves out, and why (skipped.csv): each stage's planning adds its own.
SKIPPED = []

# A job reruns when what it computes with changes, and only then: its `code` param is the
# fingerprint of the modules its step imports, the native code and the library versions they
# load (pipeline/job_fingerprint.py). A job that runs a registry's entry by name (an estimator,
# a distortion, an analytic shape) names that entry (step_code's `entries`); one that only reads
# the labels and flags of the estimators and distortions (a table, a figure) takes each of
# their modules' own code. `python -m pipeline.why PATH` says what changed.
FINGERPRINTS = JobFingerprints(
    ROOT,
    store=".snakemake/thickness-bench/fingerprints",
    cache=".snakemake/thickness-bench/source_analysis.json",
    registries={
        "thickness.estimators": [f"thickness.estimators.{n}" for n in _estimator_names()],
        "distortions": [f"distortions.{n}" for n in _distortion_names()],
    },
)


def step_code(script, entries=None):
    """The `code` param of a rule whose `script:` is ``script`` (beside the rule file), with the
    registry entries ``entries(wildcards)`` it dispatches to."""
    return FINGERPRINTS.step(Path(str(workflow.current_basedir)) / script, entries)


#: The `code` param of a rule whose output is named by its content's checksum: no code can
#: change it, so none is fingerprinted.
CONTENT_ADDRESSED = CONTENT_ADDRESSED_OUTPUT


# The report states the wall time of the invocation that wrote it; a dry run or a lint run
# never gets here, so it cannot move this clock.
INVOCATION_STARTED = "results/.invocation_started"
# The lock's hash and every installed version, for each invocation that computes something.
ENVIRONMENT_RECORD = "results/logs/environment.json"


onstart:
    record_run()
    # every job imports the project's modules: compile them once here, not in each job
    compile_project_bytecode(ROOT)
    Path(INVOCATION_STARTED).parent.mkdir(parents=True, exist_ok=True)
    Path(INVOCATION_STARTED).write_text(datetime.datetime.now().isoformat())
    _mismatch = environment_mismatch(write_environment(ENVIRONMENT_RECORD, ROOT / "uv.lock"))
    if _mismatch:
        print(f"warning: {_mismatch}", file=sys.stderr)


onsuccess:
    forget_run()


onerror:
    forget_run()


include: "analytic/rules.smk"
include: "meshes/rules.smk"
include: "distortions/rules.smk"
include: "thickness/steps/rules.smk"
include: "segmentation/rules.smk"
include: "metrics/rules.smk"
include: "reports/rules.smk"


rule all:
    default_target: True
    input:
        TABLES,
        FIGURES,
        COLORED,
        VIEWER_INDEX,
        "results/report.html",
    localrule: True


# Every step's code fingerprint is its own script's: a rule without one would never rerun.
_unfingerprinted = FINGERPRINTS.unfingerprinted(workflow.rules)
if _unfingerprinted:
    sys.exit(f"workflow error: {_unfingerprinted}")
