#!/usr/bin/python3
"""Snakemake's cluster-status for SLURM: prints running, success or failed for a job id.
`scontrol` knows a job until MinJobAge after its end; later, `sacct` (when the cluster keeps
accounting) does. A job neither knows is reported failed, so that Snakemake looks at it again
rather than waiting for ever."""
import subprocess
import sys

RUNNING = {"PENDING", "CONFIGURING", "RUNNING", "COMPLETING", "SUSPENDED", "REQUEUED", "RESIZING",
           "STAGE_OUT", "SIGNALING"}


def state(job):
    q = subprocess.run(["scontrol", "show", "job", "-o", job], capture_output=True, text=True)
    if q.returncode == 0:
        for field in q.stdout.split():
            if field.startswith("JobState="):
                return field.split("=", 1)[1]
    q = subprocess.run(["sacct", "-X", "-n", "-P", "-j", job, "--format=State"],
                       capture_output=True, text=True)
    if q.returncode == 0 and q.stdout.strip():
        return q.stdout.split()[0].split()[0]
    return "UNKNOWN"


s = state(sys.argv[1])
print("success" if s == "COMPLETED" else "running" if s in RUNNING else "failed")
