# Slurm (snakemake-executor-plugin-slurm): one sbatch job per subject, then the cohort job.
# Set the account and partition of your cluster here or with
# --default-resources slurm_account=ACCOUNT slurm_partition=PARTITION (docs/cohorts.md,
# "Running on a Slurm cluster").
executor: slurm
jobs: 200
keep-going: true
rerun-incomplete: true
printshellcmds: true
# The cluster's shared file system may show a job's files late on the submitting node.
latency-wait: 60
# A subject job that is killed (scancel, preemption, a node failure, its memory or time
# limit) runs again, with its memory and time times the attempt, and resumes the stages it
# finished.
retries: 2
# Job states from squeue: sacct reports a cancelled job as "CANCELLED by UID", which the
# plugin (2.8.0) does not take for a failure, so a scancel'd job would be waited for
# forever. squeue keeps a finished job for MinJobAge (300 s by default); where it is under
# 120 s the plugin falls back to sacct by itself.
slurm-status-command: squeue
# Every rule declares its memory, time and cores (workflow/config.yaml); these are the
# account and partition of every job.
default-resources:
  slurm_account: "your_account"
  slurm_partition: "your_partition"
