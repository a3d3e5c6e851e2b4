#!/usr/bin/python3
"""The atlas's quick variant end to end (workflow/campaigns/atlas_quick.yaml, docs/atlas.md),
through scripts/atlas.sh. Checks, against the runs' own files read here:
  * the page (atlas.md) and its figures are written, and every run is a row of the page; with
    --report R they are copied to R/atlas/, where `bedshear verify --report R` links them;
  * each row that ran has a wall time > 0 and, when analysed, a change with an error bar for
    every quantity;
  * the reference row's own change is exactly 0, and so is that of the same scene run again
    ("paper-copy"), whose last snapshot is bit for bit the reference's (determinism);
  * the z_s change of "novm" is |z_s - z_s,ref| / z_s,ref of the two runs' scalars.csv;
  * the null variant ("null-lid", noise: true) is named on the page and in atlas.json with its
    changes; no change of another row is bold unless it exceeds both its error bar and the
    null's change of that quantity, and the null's own bold cells are exactly those beyond their
    error bars; two variants marked noise: true are refused (exit 2 naming the remedy);
  * the DEM step above the stability bound is a row whose result is bedshear's refusal (exit 2),
    the one above the recommended step records bedshear's warning;
  * a campaign with a key bedshear does not know, or a table the base scene lacks, exits 2
    naming the key, before anything runs.

    tests/workflow/test_atlas.py ROOT BEDSHEAR SCRATCH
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
import yaml

ROOT, BEDSHEAR, SCRATCH = (os.path.abspath(a) for a in sys.argv[1:4])
failures = []


def check(ok, what):
    print(("ok   " if ok else "FAIL ") + what)
    if not ok:
        failures.append(what)


def campaign(path, **changes):
    """The quick campaign with its scenes found from SCRATCH and this build's bedshear."""
    with open(f"{ROOT}/workflow/campaigns/atlas_quick.yaml") as f:
        c = yaml.safe_load(f)
    c["settle"] = [{**s, "scene": f"{ROOT}/{s['scene']}"} if isinstance(s, dict)
                   else f"{ROOT}/{s}" for s in c["settle"]]
    c.update(scene=f"{ROOT}/{c['scene']}", bedshear=BEDSHEAR, **changes)
    with open(path, "w") as f:
        yaml.safe_dump(c, f)
    return c


def atlas(path, *extra):
    return subprocess.run([f"{ROOT}/scripts/atlas.sh", "--campaign", path, "--directory",
                           SCRATCH, "--cores", "2", *extra], capture_output=True, text=True)


def scalar(folder, name):
    with open(f"{folder}/analysis/scalars.csv") as f:
        return next(float(r["value"]) for r in csv.DictReader(f) if r["name"] == name)


shutil.rmtree(SCRATCH, ignore_errors=True)
os.makedirs(SCRATCH)
c = campaign(f"{SCRATCH}/quick.yaml")
r = atlas(f"{SCRATCH}/quick.yaml", "--report", f"{SCRATCH}/report")
with open(f"{SCRATCH}/atlas.log", "w") as f:
    f.write(r.stdout + r.stderr)
check(r.returncode == 0, f"scripts/atlas.sh --quick exits 0 (got {r.returncode})")
if r.returncode != 0:
    print(r.stdout[-3000:], r.stderr[-3000:])
    sys.exit(1)

out = f"{SCRATCH}/{c['out']}"
page = open(f"{out}/atlas.md").read()
data = json.load(open(f"{out}/atlas.json"))
rows = {(row["axis"], row["run"]): row for row in data["rows"]}
check(len(glob.glob(f"{out}/atlas_figures/cost_*.png")) == 6, "a cost plot per quantity")
check(open(f"{SCRATCH}/report/atlas/atlas.md").read() == page
      and os.path.isdir(f"{SCRATCH}/report/atlas/atlas_figures"),
      "the page and its figures copied into the report's folder (--report)")
check(all(f"`{v['name']}`" in page for v in c["variants"]), "every run is a row of the page")
QUANTITIES = ("phi", "vx", "z_s", "z_c", "coordination", "alpha")
for (axis, run), row in rows.items():
    if row["exit_status"] == 0:
        check(row["wall_seconds"] > 0 and row["cpu_seconds"] > 0, f"{axis}/{run}: wall time > 0")
    if row["outcome"] == "ok":
        ch = row["changes"]
        check(all(np.isfinite(ch[q][0]) and np.isfinite(ch[q][1]) and ch[q][1] >= 0
                  for q in QUANTITIES if q != "z_c"),
              f"{axis}/{run}: a change and an error bar for every quantity")
for axis, run in (("ablation", "paper"), ("dem_step", "dt0.5"), ("ablation", "paper-copy")):
    ch = rows[(axis, run)]["changes"]
    check(all(ch[q][0] == 0.0 for q in QUANTITIES if np.isfinite(ch[q][0])),
          f"{axis}/{run}: every change is exactly 0 ({[ch[q][0] for q in QUANTITIES]})")


def last(run):
    with h5py.File(sorted(glob.glob(f"{out}/{run}/snapshots/*.h5"))[-1]) as f:
        return f["grains/position"][()], f["grains/velocity"][()]


a, b = last("paper"), last("paper-copy")
check(all(np.array_equal(x, y) for x, y in zip(a, b)), "the same scene twice: the same bits")
zs, zs_ref = scalar(f"{out}/novm", "z_s"), scalar(f"{out}/paper", "z_s")
got = rows[("ablation", "novm")]["changes"]["z_s"][0]
check(abs(got - abs(zs - zs_ref) / zs_ref) <= 1e-12 * max(1.0, got),
      f"novm: z_s change {got:.6g} is |z_s - z_s,ref| / z_s,ref = {abs(zs - zs_ref) / zs_ref:.6g}")
refused = rows[("dem_step", "dt20")]
check(refused["exit_status"] == 2 and "stability bound" in refused["outcome"],
      f"dt 2e-5 s: the row is the refusal ({refused['outcome'][:90]})")
check(any("dt = 5e-06 s is above the recommended" in w for w in rows[("dem_step", "dt5")]
          ["warnings"]), "dt 5e-6 s: the row records the warning")

# The null variant: the noise floor of every table's bold cells.
check(data.get("null") == "null-lid" and data.get("noise") is not None
      and "Null variant: `null-lid`" in page, "the null variant is named, with its changes")
noise = data.get("noise") or {}
for line in page.splitlines():
    cells = [c.strip() for c in line.split("|")[1:-1]]
    if len(cells) != 13 or not cells[1].startswith("`"):
        continue
    run = cells[1].strip("`")
    for q, cell in zip(QUANTITIES, cells[4:10]):
        if cell in ("–", "n/a"):
            continue
        v, e = (float(x) for x in cell.strip("*").split(" ± "))
        scale = 1 if q == "alpha" else 100
        floor = 0 if run == "null-lid" or not np.isfinite(noise[q][0]) else scale * noise[q][0]
        # The page rounds to 3 and 2 digits: judge only where the rounding cannot decide.
        if abs(v - e) <= 0.02 * max(abs(v), abs(e)) or abs(v - floor) <= 0.02 * max(v, floor):
            continue
        bold = cell.startswith("**")
        check(bold == (v > e and v > floor),
              f"{run} {q}: bold only beyond its error bar and the null's change ({cell})")
man = json.load(open(f"{out}/manifest.json"))
for run in man["runs"]:
    if run.get("variant") and run["variant"].get("name") == "novm":
        run["variant"]["noise"] = True
json.dump(man, open(f"{SCRATCH}/two_manifest.json", "w"))
r = subprocess.run(["/usr/bin/python3", f"{ROOT}/scripts/atlas_report.py",
                    f"{SCRATCH}/two_manifest.json", f"{SCRATCH}/two.md"],
                   capture_output=True, text=True, cwd=SCRATCH)
check(r.returncode == 2 and "noise: true" in r.stderr and "remedy" in r.stderr,
      f"two null variants refused, naming the remedy ({r.stderr.strip()[:120]})")

# Bad input: stops before anything runs, exit 2, naming the key.
for key, value in (("effects.drag.lawz", "difelice"), ("effects.dragg.law", "difelice")):
    bad = dict(c["variants"][0], name="bad", set={key: value})
    campaign(f"{SCRATCH}/bad.yaml", variants=[bad], out="bad")
    r = atlas(f"{SCRATCH}/bad.yaml")
    name = key.split(".")[-1] if "lawz" in key else "effects.dragg"
    check(r.returncode == 2 and name in r.stderr,
          f"{key}: exit 2 naming it (got {r.returncode}: {r.stderr.strip()[:160]})")
    check(not os.path.exists(f"{SCRATCH}/bad/settle"), f"{key}: nothing ran")

# A bin above the bed with a value but no error bar (a grain there in a snapshot or two) is left
# out of a profile's change, as an empty bin is, instead of making the change unknown.
sys.path.insert(0, os.path.join(ROOT, "scripts"))
import atlas_measures as am  # noqa: E402


def synthetic(coordination, error):
    z = np.array([0.001, 0.002, 0.003, 0.004])
    prof = {q: np.array([0.6, 0.6, 0.5, np.nan]) for q in ("phi", "vx")}
    d = {"z": z, "z_s": 0.003, "d": 0.001, "scalars": {"z_s": 0.003, "z_c": 0.002},
         "errors": {"z_s": 1e-5, "z_c": 1e-4}, "alpha_t": np.array([0.0, 1.0, 2.0]),
         "alpha": np.zeros(3), "coordination": np.array(coordination),
         "coordination_error": np.array(error)}
    for q, v in prof.items():
        d[q], d[f"{q}_error"] = v, np.full(4, 0.01)
    return d


ref = synthetic([4.6, 4.4, 3.0, 1.0], [0.1, 0.1, 0.2, np.nan])
run = synthetic([4.7, 4.4, 3.0, 1.0], [0.1, 0.1, 0.2, np.nan])
change, bar = am.differences(run, ref)["coordination"]
check(np.isfinite(change) and np.isfinite(bar) and
      abs(change - np.sqrt(0.01 / 3) / 4.6) < 1e-12,
      f"a bin without an error bar is left out of <Z>'s change ({change:.4g} +- {bar:.4g})")

# The null variant's floor, on numbers given here: a change beyond its error bar but within the
# null's change is neither bold nor a setting that changes the bed.
import atlas_report as ar  # noqa: E402

one = {"z_c": (0.30, 0.20)}
check(ar.fmt(one, "z_c") == "**30 ± 20**", f"no null: bold beyond the error bar ({ar.fmt(one, 'z_c')})")
check(ar.fmt(one, "z_c", {"z_c": (0.35, 0.1)}) == "30 ± 20",
      "within the null's change: not bold")
check(ar.fmt(one, "z_c", {"z_c": (0.25, 0.1)}) == "**30 ± 20**", "beyond the null's change: bold")
every = {q: (0.2, 0.1) for q in QUANTITIES}
check(not am.within(every, 0.05) and am.within(every, 0.05, {q: (0.2, 0.0) for q in QUANTITIES})
      and not am.within(every, 0.05, {q: (0.19, 0.0) for q in QUANTITIES}),
      "within X %: at most X, the error bar or the null's change")

print(f"{len(failures)} failure(s)")
sys.exit(1 if failures else 0)
