# The workflow profile Snakemake loads by default (profiles/default beside the Snakefile), under
# any --profile (SLURM's too); `--workflow-profile none` skips it.
#
# A job reruns when its inputs, its params or the set of its inputs change. A step's code is
# one of its params: the fingerprint of exactly the modules, native code and library versions
# it computes with (pipeline/job_fingerprint.py; `python -m pipeline.why PATH` says what
# changed). Snakemake's own `code` trigger is left out: it reruns a job when its script file is
# newer than its outputs, so an edited comment, or a fresh clone, would rerun every job.
rerun-triggers: [mtime, params, input, software-env]
#
# After a crash (SIGKILL, the OOM killer, a power cut) the plain command resumes: the outputs of
# the jobs that were running are marked incomplete, and rerun instead of refused
# (--rerun-incomplete), and the dead run's lock is removed (pipeline/run_lock.py).
rerun-incomplete: true
#
# Each time it selects jobs, about once per finished job, Snakemake's scheduler reads the size
# of every input of every ready job (its update_input_sizes): with the paper-scale DAG's jobs
# ready by the hundreds (471 after its first 190 jobs), its main process took half a core of
# the 2 (py-spy: 80% of its samples there, with the timers of pipeline/scheduler_timers.py).
# It chooses among 100 of them, drawn at random: enough to keep 2 cores, or the SLURM
# profile's 200 job slots, busy; no result depends on the order of jobs.
scheduler-subsample: 100
