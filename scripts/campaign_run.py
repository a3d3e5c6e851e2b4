#!/usr/bin/python3
"""One run of a campaign, timed, and its analysis, recorded (workflow/Snakefile).

    scripts/campaign_run.py [--record-failures] BEDSHEAR SCENE FOLDER
    scripts/campaign_run.py --analyze BEDSHEAR FOLDER [ANALYZE_ARGS...]

The first form runs scripts/run_or_resume.sh (a run cut short continues from its checkpoint; one
that already ended with the same scene file is left untouched) and writes FOLDER/run_status.json
and FOLDER/run_log.txt (the output of every piece of the run, appended: the workflow's own job log
holds only the last one): the exit status, the wall and CPU seconds (summed over the
attempts, so a resumed run counts every piece), and the run's error message when it stopped. With
--record-failures a run bedshear refuses or that stops is a result, not a failed job: the exit
status is 0 and the status file says what happened (the accuracy-cost atlas, docs/atlas.md).
The second form runs `bedshear analyze FOLDER ARGS --out FOLDER/analysis` unless the run left no
snapshots, and writes FOLDER/analysis_status.json.
"""
import hashlib
import json
import os
import resource
import signal
import subprocess
import sys
import time

SCRIPTS = os.path.dirname(os.path.abspath(__file__))


def run_logged(cmd, on_stop=None, keep=None):
    """Runs cmd with its output passed through (and appended to the file `keep`); returns its
    status, its last error line and its warnings.
    A SIGTERM or SIGINT (snakemake stopping) ends cmd and calls on_stop() before exiting."""
    proc = subprocess.Popen(cmd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True,
                            errors="replace")
    kept = open(keep, "a") if keep else None
    if kept:
        kept.write(f"== {time.strftime('%Y-%m-%d %H:%M:%S')}: {' '.join(cmd)}\n")

    def stop(signum, _frame):
        proc.terminate()
        proc.wait()
        if on_stop:
            on_stop()
        sys.exit(128 + signum)

    signal.signal(signal.SIGTERM, stop)
    signal.signal(signal.SIGINT, stop)
    last, error, warnings = "", "", []
    for line in proc.stdout:
        sys.stdout.write(line)
        if kept:
            kept.write(line)
            kept.flush()
        if line.strip():
            last = line.strip()
        if "error" in line.lower():
            error = line.strip()
        if "warning:" in line and line.strip() not in warnings:
            warnings.append(line.strip())
    status = proc.wait()
    if kept:
        kept.close()
    return status, error or last, warnings


def read_json(path, default):
    try:
        with open(path) as f:
            return json.load(f)
    except (OSError, json.JSONDecodeError):
        return default


def write_json(path, data):
    part = f"{path}.{os.getpid()}.part"
    with open(part, "w") as f:
        json.dump(data, f, indent=1, sort_keys=True)
    os.replace(part, path)


def cpu_of_children():
    r = resource.getrusage(resource.RUSAGE_CHILDREN)
    return r.ru_utime + r.ru_stime


def sha256_of(path):
    with open(path, "rb") as f:
        return hashlib.sha256(f.read()).hexdigest()


def run(record, bedshear, scene, folder):
    os.makedirs(folder, exist_ok=True)
    status_file = f"{folder}/run_status.json"
    before = read_json(status_file, {})
    scene_hash = sha256_of(scene)
    # A job rerun for a run that already ended with this very scene (e.g. after --forcerun of a
    # later rule) leaves it as it is: resuming it for no step would rewrite its files and status.
    if before.get("exit_status") == 0 and before.get("scene_sha256") == scene_hash:
        print(f"campaign_run: {folder} already ran this scene to its end "
              f"({status_file}); nothing redone")
        return 0
    # A run continued from its checkpoint adds the pieces before; one that starts over does not.
    resumes = os.path.exists(f"{folder}/checkpoint.h5") and "exit_status" in before \
        and before["exit_status"] is None
    start = time.monotonic()

    def record_status(status, message, warnings=()):
        data = {"exit_status": status, "message": message, "warnings": list(warnings),
                "wall_seconds": time.monotonic() - start, "cpu_seconds": cpu_of_children(),
                "attempts": 1, "scene_sha256": scene_hash}
        if resumes:
            for key in ("wall_seconds", "cpu_seconds", "attempts"):
                data[key] += before.get(key, 0)
        write_json(status_file, data)

    status, message, warnings = run_logged(
        [f"{SCRIPTS}/run_or_resume.sh", bedshear, scene, folder],
        on_stop=lambda: record_status(None, "stopped, to be resumed"), keep=f"{folder}/run_log.txt")
    record_status(status, message if status else "", warnings)
    return 0 if record else status


def analyze(bedshear, folder, args):
    snaps = os.path.join(folder, "snapshots")
    data = {"exit_status": None, "message": "the run left no snapshots"}
    if os.path.isdir(snaps) and os.listdir(snaps):
        status, message, _ = run_logged([bedshear, "analyze", folder, *args,
                                         "--out", f"{folder}/analysis"])
        data = {"exit_status": status, "message": message if status else ""}
    write_json(f"{folder}/analysis_status.json", data)
    return 0


def main():
    argv = sys.argv[1:]
    if argv[:1] == ["--analyze"] and len(argv) >= 3:
        return analyze(argv[1], argv[2], argv[3:])
    record = argv[:1] == ["--record-failures"]
    argv = argv[1:] if record else argv
    if len(argv) != 3:
        print(__doc__, file=sys.stderr)
        return 2
    return run(record, *argv)


if __name__ == "__main__":
    sys.exit(main())
