# Snakemake 7 profile for a SLURM cluster (docs/campaigns.md, "On a SLURM cluster"):
#   snakemake -s workflow/Snakefile --profile workflow/profiles/slurm --configfile CAMPAIGN
# Every job is one sbatch job of one core; a run's --time and --mem come from its rule's resources,
# which the workflow takes from `bedshear estimate`. Give your account and partition in
# SBATCH_ACCOUNT / SBATCH_PARTITION (sbatch reads them), or add --account/--partition below.
cluster: "mkdir -p slurm-logs && sbatch --parsable --job-name=bedshear-{rule}-{wildcards.stage} --cpus-per-task={threads} --time={resources.runtime} --mem={resources.mem_mb} --output=slurm-logs/{rule}-{wildcards.stage}-%j.out"
cluster-status: "status.py"
cluster-cancel: "scancel"
default-resources: ["runtime=30", "mem_mb=2000"]
jobs: 100
latency-wait: 60
max-status-checks-per-second: 2
rerun-incomplete: true
keep-going: true
printshellcmds: true
