# Slurm (snakemake-executor-plugin-slurm): one sbatch job per subject. Set the account and
# partition of your cluster here or with --default-resources slurm_account=... .
executor: slurm
jobs: 200
keep-going: true
rerun-incomplete: true
printshellcmds: true
latency-wait: 60
default-resources:
  slurm_account: "your_account"
  slurm_partition: "your_partition"
  mem_mb: 6000
  runtime: 60
set-resources:
  cohort:
    mem_mb: 16000
    runtime: 120
