# Snakemake profile: every job of the benchmark as a SLURM job
# (snakemake-executor-plugin-slurm; installed with the project).
#   snakemake --profile config/profiles/slurm                      # paper scale
#   snakemake --profile config/profiles/slurm --configfile config/real.yaml
# Each job asks for the memory, run time and CPUs its rule declares from the config's
# `resources` block and the mesh's size; tables, figures and the report run on this machine
# (they read many small files and compute little). Run it where sbatch, squeue and sacct work
# (a login node), in a clone on a file system the compute nodes share.
executor: slurm
jobs: 200                      # SLURM jobs queued or running at once
retries: 1                     # a failed or cancelled job is submitted once more, asking for twice the memory and time
keep-going: true               # a failing mesh does not stop the others
rerun-incomplete: true
latency-wait: 60               # seconds for a job's outputs to appear on the shared file system
# Job states from squeue, not sacct: sacct prints a cancelled job's state as "CANCELLED by
# UID", which snakemake-executor-plugin-slurm 2.8 does not recognise (it waits for the job
# forever); squeue prints "CANCELLED" and keeps finished jobs for MinJobAge (300 s by
# default), longer than the plugin's longest wait between checks (180 s).
slurm-status-command: squeue
local-cores: 2                 # tables, figures and the report, on this machine
cores: 1                       # CPUs of one SLURM job that runs a batch of jobs (below): the
                               # slurm-jobstep executor runs them one at a time (--jobs 1);
                               # it also caps threads: raise it with estimate_threads
# Your cluster's partition and account, if it needs them, e.g.:
# default-resources:
#   slurm_partition: "standard"
#   slurm_account: "my_group"
# The many short jobs of a rule are batched, to spare the cluster's scheduler hundreds of tiny
# jobs: each SLURM job runs up to N independent jobs of a group, one after another. Each of
# them still starts Snakemake in its job step (about 4.4 s a job on the test node, whatever the
# batch's size: docs/slurm.md). A group must not hold jobs that depend on jobs of another group
# (the reference runs, which the distorted runs of t read): a batch waits for all its inputs.
groups:
  - analytic_mesh=meshes
  - file_mesh=meshes
  - analytic_parts=meshes
  - pose_set_mesh=distortions
  - distort=distortions
  - mapping=mappings
  - estimate_reference=reference_estimates
  - estimate_floor=estimates
  - estimate_distorted=estimates
  - estimate_k_sweep=estimates
  - segment_reference=segments
  - segment_distorted=segments
group-components:
  - meshes=8
  - distortions=16
  - mappings=8
  - reference_estimates=8
  - estimates=8
  - segments=16
