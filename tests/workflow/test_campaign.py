#!/usr/bin/python3
"""The tiny campaign end to end with Snakemake's local executor (docs/campaigns.md): 2 lid speeds
x 2 seeds of tests/workflow/tiny_*.toml. Checks, against the runs' own files read here:
  * every run, analysis, image and figure exists (the paper's Figs. 7 and 8 per run too);
  * the aggregate's mean of every scalar is the mean of the values in the runs' scalars.csv, its
    spread their sample standard deviation; the spread is > 0 over two seeds (two beds) for the
    bed's surface z_s, and 0 for a group whose two runs are the same run;
  * a run cut short (run to half its end time, then the workflow again) is continued from its
    checkpoint, ends with the same grains as uninterrupted, and no finished run is redone.
With SLURM=1 the campaign runs through workflow/profiles/slurm instead (SLURM_CONF set).

    tests/workflow/test_campaign.py ROOT BEDSHEAR SCRATCH
"""
import csv
import glob
import json
import os
import shutil
import subprocess
import sys

import h5py
import numpy as np
import toml

ROOT, BEDSHEAR, SCRATCH = (os.path.abspath(a) for a in sys.argv[1:4])
SLURM = os.environ.get("SLURM") == "1"
LIDS, SEEDS = [0.05, 0.1], [1, 2]
failures = []


def check(ok, what):
    print(("ok   " if ok else "FAIL ") + what)
    if not ok:
        failures.append(what)


def snakemake(*extra):
    cmd = ["snakemake", "-s", f"{ROOT}/workflow/Snakefile", "--configfile", "campaign.yaml",
           "--directory", SCRATCH, "--cores", "2", *extra]
    if SLURM:
        cmd += ["--profile", f"{ROOT}/workflow/profiles/slurm", "--latency-wait", "5"]
    r = subprocess.run(cmd, cwd=SCRATCH, capture_output=True, text=True)
    with open(f"{SCRATCH}/snakemake.log", "a") as f:
        f.write(r.stdout + r.stderr)
    if r.returncode != 0:
        print(r.stdout[-3000:], r.stderr[-5000:])
        sys.exit(1)
    return r.stdout + r.stderr


def jobs_run(log):
    """{rule: count} from the "Job stats" table Snakemake prints before running the jobs."""
    counts, table = {}, False
    for line in log.splitlines():
        f = line.split()
        if f[:2] == ["job", "count"]:
            table = True
        elif table and f and f[0] == "total":
            break
        elif table and len(f) >= 2 and f[1].isdigit():
            counts[f[0]] = int(f[1])
    return counts


def scalars(folder):
    with open(f"{folder}/analysis/scalars.csv") as f:
        return {r["name"]: float(r["value"]) for r in csv.DictReader(f)}


def last_snapshot(folder):
    path = sorted(glob.glob(f"{folder}/snapshots/*.h5"))[-1]
    with h5py.File(path) as f:
        return {k: f[f"grains/{k}"][()] for k in ("position", "velocity")}


shutil.rmtree(SCRATCH, ignore_errors=True)
os.makedirs(SCRATCH)
os.chdir(SCRATCH)  # the campaign's paths (the manifest's folders) are relative to it
with open(f"{SCRATCH}/campaign.yaml", "w") as f:
    json.dump({"bedshear": BEDSHEAR, "out": "tiny",
               "settle": f"{ROOT}/tests/workflow/tiny_settle.toml",
               "scene": f"{ROOT}/tests/workflow/tiny_shear.toml",
               "lid_speeds": LIDS, "seeds": SEEDS,
               "analyze": ["--from", "0.02", "--no-plots"], "figures": True}, f)  # JSON is YAML

log = snakemake()
out = f"{SCRATCH}/tiny"
with open(f"{out}/manifest.json") as f:
    runs = json.load(f)["runs"]
check(len(runs) == 4 and len({r["group"] for r in runs}) == 2,
      f"4 runs in 2 groups: {[r['id'] for r in runs]}")
for r in runs:
    check(os.path.isfile(f"{r['folder']}/finished"), f"{r['id']} finished")
    check(os.path.getsize(f"{r['folder']}/images/last.png") > 0, f"{r['id']} image")
    for fig in ("fig7_tracked_start", "fig7_tracked_end", "fig8_network_roses"):
        check(os.path.getsize(f"{r['folder']}/images/{fig}.png") > 0, f"{r['id']} {fig}")
for name in ("scalars.png", "profile_phi.png", "profile_vx.png", "profile_coordination.png",
             "profile_concentration.png"):
    check(os.path.getsize(f"{out}/aggregate/{name}") > 0, f"figure {name}")

with open(f"{out}/aggregate/scalars.csv") as f:
    agg = {(r["group"], r["quantity"]): r for r in csv.DictReader(f)}
for g in sorted({r["group"] for r in runs}):
    members = [r for r in runs if r["group"] == g]
    values = [scalars(r["folder"]) for r in members]
    worst = 0.0
    for q in values[0]:
        v = np.array([s[q] for s in values])
        a = agg[(g, q)]
        if not np.all(np.isfinite(v)):
            continue
        # Tolerance: the aggregate's CSV keeps 17 digits; numpy's mean of the same doubles.
        for got, want in ((float(a["mean"]), v.mean()), (float(a["spread"]), v.std(ddof=1))):
            worst = max(worst, abs(got - want) / max(abs(want), 1e-300))
    check(worst <= 1e-12, f"{g}: aggregate mean and spread = the runs' values (worst {worst:.1e})")
    zs = float(agg[(g, "z_s")]["spread"])
    check(zs > 0, f"{g}: z_s spreads over two seeds ({zs:.3g} m)")

# A group whose two seeds are one run: spread 0, mean = the run's value.
same = [dict(runs[0], id=f"copy{i}", seed=i, group="same") for i in (1, 2)]
with open(f"{SCRATCH}/same.json", "w") as f:
    json.dump({"runs": same}, f)
subprocess.run(["/usr/bin/python3", f"{ROOT}/scripts/campaign_aggregate.py",
                f"{SCRATCH}/same.json", f"{SCRATCH}/same"], check=True, capture_output=True)
with open(f"{SCRATCH}/same/scalars.csv") as f:
    rows = list(csv.DictReader(f))
one = scalars(runs[0]["folder"])
check(all(float(r["spread"]) == 0 for r in rows), "equal seeds: every spread is 0")
check(all(float(r["mean"]) == one[r["quantity"]] for r in rows if np.isfinite(one[r["quantity"]])),
      "equal seeds: the mean is the run's value")

# Resume: the first run cut short at half its end time, the others finished.
cut = runs[0]
before = last_snapshot(cut["folder"])
others = {p: os.stat(p).st_mtime_ns for r in runs[1:]
          for p in glob.glob(f"{r['folder']}/**", recursive=True) if os.path.isfile(p)}
shutil.rmtree(cut["folder"])
subprocess.run([f"{ROOT}/scripts/run_or_resume.sh", BEDSHEAR, f"{out}/scenes/{cut['id']}.toml",
                cut["folder"], "--end-time", "0.03", "--quiet"], check=True, capture_output=True)
check(os.path.isfile(f"{cut['folder']}/checkpoint.h5") and
      not os.path.exists(f"{cut['folder']}/finished"), "cut-short run: a checkpoint, not finished")
log = snakemake()
jobs = jobs_run(log)
check(jobs.get("run") == 1 and jobs.get("scene") is None,
      f"after the cut: one run job and no new scene (jobs: {jobs})")
with open(f"{out}/logs/run_{cut['id']}.log") as f:
    text = f.read()
check("from t = 0.03 s" in text, "the cut-short run continued from its checkpoint at 0.03 s")
after = last_snapshot(cut["folder"])
check(all(np.array_equal(before[k], after[k]) for k in before),
      "continued run ends with the grains of the uninterrupted one, bit for bit")
changed = [p for p, t in others.items() if os.stat(p).st_mtime_ns != t]
check(not changed, f"no file of a finished run rewritten ({len(changed)} were)")
# A run job redone for a run that already ended (what --forcerun of a later rule can cause)
# leaves the run's files, status and log as they are.
done = runs[1]
files = {p: os.stat(p).st_mtime_ns for p in glob.glob(f"{done['folder']}/**", recursive=True)
         if os.path.isfile(p)}
redo = subprocess.run(["/usr/bin/python3", f"{ROOT}/scripts/campaign_run.py", BEDSHEAR,
                       f"{out}/scenes/{done['id']}.toml", done["folder"]],
                      capture_output=True, text=True)
changed = [p for p, t in files.items() if os.stat(p).st_mtime_ns != t]
check(redo.returncode == 0 and "nothing redone" in redo.stdout and not changed,
      f"a finished run's job redone rewrites nothing ({len(changed)} files changed: {redo.stdout})")
with open(f"{cut['folder']}/run_log.txt") as f:
    pieces = f.read().split("\n== ")
check(len(pieces) == 1 and "from t = 0.03 s" in pieces[0],
      "the run's own log holds its resumed piece (the first piece ran outside the workflow)")
with open(f"{done['folder']}/run_log.txt") as f:
    check(f.read().count("bedshear: cost:") == 1, "a finished run's own log: its one piece")

# The scene writer: a key the base has not is refused naming it (exit 2); others are set.
bad = subprocess.run(["/usr/bin/python3", f"{ROOT}/scripts/campaign_scene.py",
                      f"{ROOT}/tests/workflow/tiny_shear.toml", f"{SCRATCH}/bad.toml",
                      "--folder", "x", "--set", "effectz.drag.law=\"gidaspow\""],
                     capture_output=True, text=True)
check(bad.returncode == 2 and "effectz" in bad.stderr and "remedy" in bad.stderr,
      f"unknown key refused with exit 2: {bad.stderr.strip()}")
subprocess.run(["/usr/bin/python3", f"{ROOT}/scripts/campaign_scene.py",
                f"{ROOT}/tests/workflow/tiny_settle.toml", f"{SCRATCH}/good.toml", "--folder", "x",
                "--seed", "3", "--set", "grains.1.diameter=0.0021", "--set", "run.dt=5e-7"],
               check=True)
with open(f"{SCRATCH}/good.toml") as f:
    good = toml.load(f)
check([g["seed"] for g in good["grains"]] == [3000, 3001] and
      good["grains"][1]["diameter"] == 0.0021 and good["run"]["dt"] == 5e-7 and
      good["output"]["folder"] == "x", "seed, indexed and dotted keys set")

# settle_set: the settle stage's scene takes the keys (what the dry run prices is that scene).
with open(f"{SCRATCH}/settle_set.yaml", "w") as f:
    json.dump({"bedshear": BEDSHEAR, "out": "tiny_set", "render": False,
               "settle": f"{ROOT}/tests/workflow/tiny_settle.toml",
               "scene": f"{ROOT}/tests/workflow/tiny_shear.toml", "lid_speeds": [0.05],
               "settle_set": {"run.end_time": 0.0123, "grains.0.seed": 77}}, f)
subprocess.run(["snakemake", "-s", f"{ROOT}/workflow/Snakefile", "--configfile",
                "settle_set.yaml", "--directory", SCRATCH, "--cores", "1", "-n"],
               cwd=SCRATCH, capture_output=True, check=True)
with open(f"{SCRATCH}/tiny_set/estimates/settle.toml") as f:
    settle = toml.load(f)
check(settle["run"]["end_time"] == 0.0123 and settle["grains"][0]["seed"] == 77,
      "settle_set: the settle scene has the keys set")

# A run stage is priced with its settle stage's grains, even when the base scene's own
# from_snapshot names a bed that exists in the working folder (here one with more grains).
decoy = f"{SCRATCH}/out/tiny_settle/snapshots/000002.h5"
os.makedirs(os.path.dirname(decoy), exist_ok=True)
shutil.copy(sorted(glob.glob(f"{out}/*/snapshots/*.h5"))[-1], decoy)
with h5py.File(decoy) as f:
    decoy_grains = len(f["grains/position"])
with open(f"{SCRATCH}/decoy.yaml", "w") as f:
    json.dump({"bedshear": BEDSHEAR, "out": "tiny_decoy", "render": False,
               "settle": f"{ROOT}/tests/workflow/tiny_settle.toml",
               "scene": f"{ROOT}/tests/workflow/tiny_shear.toml", "lid_speeds": [0.05],
               "settle_set": {"grains.0.solid_volume": 2e-7}}, f)
subprocess.run(["snakemake", "-s", f"{ROOT}/workflow/Snakefile", "--configfile",
                "decoy.yaml", "--directory", SCRATCH, "--cores", "1", "-n"],
               cwd=SCRATCH, capture_output=True, check=True)
estimates = {os.path.basename(p)[:-5]: json.load(open(p))
             for p in glob.glob(f"{SCRATCH}/tiny_decoy/estimates/*.json")}
settle_grains = estimates.pop("settle")["grains"]
check(len(estimates) == 1 and all(e["grains"] == settle_grains for e in estimates.values()) and
      settle_grains != decoy_grains,
      f"a run is priced with its settle's {settle_grains} grains, not the {decoy_grains} of "
      f"the base scene's snapshot ({[e['grains'] for e in estimates.values()]})")

# Numbers written as YAML 1.2 writes them (2e-6, which YAML 1.1 reads as text) are numbers.
with open(f"{SCRATCH}/yaml12.yaml", "w") as f:
    f.write(f"bedshear: {BEDSHEAR}\nout: tiny_yaml12\nrender: false\n"
            f"settle: {ROOT}/tests/workflow/tiny_settle.toml\n"
            f"scene: {ROOT}/tests/workflow/tiny_shear.toml\nlid_speeds: [5e-2]\n"
            "settle_set: {run.end_time: 1.5e-2, run.dt: 2e-6}\n")
subprocess.run(["snakemake", "-s", f"{ROOT}/workflow/Snakefile", "--configfile",
                "yaml12.yaml", "--directory", SCRATCH, "--cores", "1", "-n"],
               cwd=SCRATCH, capture_output=True, check=True)
with open(f"{SCRATCH}/tiny_yaml12/estimates/settle.toml") as f:
    settle = toml.load(f)
check(settle["run"]["dt"] == 2e-6 and settle["run"]["end_time"] == 0.015,
      "YAML 1.2 numbers (2e-6) are numbers, not text")

print(f"{len(failures)} failures")
sys.exit(1 if failures else 0)
