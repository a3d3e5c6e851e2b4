#!/usr/bin/env bash
# The tiny campaign through workflow/profiles/slurm on a private single-node SLURM cluster
# (scripts/slurm_local.sh). Exit status 77 (ctest: skipped) without slurm-wlm and munge or
# without root; otherwise test_campaign.py's checks, and each run's sbatch time and memory limits
# are the workflow's resources from `bedshear estimate`.
#   tests/workflow/campaign_slurm.sh ROOT BEDSHEAR SCRATCH
set -euo pipefail
root=$1 bedshear=$2 scratch=$3
for b in /usr/sbin/slurmctld /usr/sbin/slurmd /usr/sbin/munged sbatch scontrol; do
  command -v "$b" >/dev/null || { echo "skipped: $b not installed (apt-get install slurm-wlm munge)"; exit 77; }
done
[ "$(id -u)" -eq 0 ] || { echo "skipped: slurmd needs root to start jobs"; exit 77; }
cluster=$(mktemp -d /tmp/bedshear-slurm.XXXXXX)
trap '"$root/scripts/slurm_local.sh" stop "$cluster"' EXIT
# Ports of this test's own: away from SLURM's 6817, from another run of this test, and below the
# kernel's ephemeral range (from 32768 here), where an outgoing connection can hold the port
# for a moment and the controller's bind then fails.
"$root/scripts/slurm_local.sh" start "$cluster" $((20000 + $$ % 6000 * 2))
export SLURM_CONF=$cluster/slurm.conf
SLURM=1 /usr/bin/python3 "$root/tests/workflow/test_campaign.py" "$root" "$bedshear" "$scratch"
# Every run was a SLURM job whose limits are the workflow's resources of its cost estimate
# (workflow/Snakefile: twice the wall time and 10 min; 1.5 times the memory and 200 MB).
/usr/bin/python3 - "$scratch" <<'PY'
import glob, json, os, subprocess, sys
scratch = sys.argv[1]
out = subprocess.run(["squeue", "-h", "-t", "all", "-o", "%j %l %m"], capture_output=True,
                     text=True, check=True).stdout
limits = {l.split()[0]: l.split()[1:] for l in out.splitlines() if l.strip()}
bad = 0
for path in sorted(glob.glob(f"{scratch}/tiny/estimates/*.json")):
    stage = os.path.basename(path)[:-5]
    cost = json.load(open(path))
    want = (int(2 * cost["wall_seconds"] / 60) + 10,
            int(1.5 * cost["peak_memory_bytes"] / 2**20) + 200)
    got = limits.get(f"bedshear-run-{stage}")
    if got is None:
        print(f"FAIL run {stage}: no SLURM job ({sorted(limits)})"); bad += 1; continue
    # squeue's [days-][hours:]minutes:seconds
    days, _, hms = got[0].rpartition("-")
    t = [int(x) for x in hms.split(":")][::-1] + [0, 0]
    minutes = 1440 * int(days or 0) + 60 * t[2] + t[1] + (t[0] > 0)
    mem = int(got[1].rstrip("M"))
    ok = (minutes, mem) == want
    bad += not ok
    print(f"{'ok  ' if ok else 'FAIL'} run {stage}: SLURM --time {minutes} min --mem {mem} MB, "
          f"resources {want}")
sys.exit(1 if bad else 0)
PY
