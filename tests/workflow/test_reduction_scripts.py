#!/usr/bin/python3
"""The reduction study's page writer and the figure shrinker on files built here:
  * scripts/reduction_compare.py: a variant equal to the baseline holds everywhere; one whose
    z_s lies 10 error bars away and whose phi(z) is 0.05 higher changes in exactly those (and
    the film), each by that difference; the
    saving is 1 - (the variant's estimated wall time) / (the baseline's); a model choice's
    saving is from the runs' CPU times and its text gives both runs' liquid-over-grains shares
    from their cost lines; a difference within a null run's holds, the null run itself is judged
    on its error bars; no baseline: exit 2;
  * scripts/campaign_figures.py: a 1200 x 1000 picture becomes at most 640 wide with its aspect
    kept, under 200 kB, the same bytes twice; a missing image: exit 2 naming it.

    tests/workflow/test_reduction_scripts.py ROOT SCRATCH
"""
import json
import os
import shutil
import subprocess
import sys

import h5py
import numpy as np
from PIL import Image

ROOT, SCRATCH = (os.path.abspath(a) for a in sys.argv[1:3])
failures = []


def check(ok, what):
    print(("ok   " if ok else "FAIL ") + what)
    if not ok:
        failures.append(what)


D = 0.0024


def analysis(path, z_s=0.024, phi_shift=0.0):
    """A bed of phi 0.6 up to z_s, V_x exponential in z, Z 4.5, with small error bars."""
    os.makedirs(os.path.dirname(path), exist_ok=True)
    z = (np.arange(48) + 0.5) * D / 4
    with h5py.File(path, "w") as f:
        def sc(name, v, e):
            f[f"scalars/{name}"] = [v]
            f[f"scalars/{name}_error"] = [e]
        sc("d", D, 0)
        sc("z_s", z_s, 1e-6)
        sc("z_s_over_d", z_s / D, 1e-3)
        sc("z_c_over_d", 7.0, 0.4)
        sc("theta_over_theta_c", 3.2, 0.001)
        sc("film", 0.0299 - z_s, 1e-6)
        sc("surface_velocity", 1.4e-3, 3e-5)
        phi = np.where(z < z_s, 0.6, 0.0) + phi_shift
        f["profiles/z"] = z
        for key, q, e in (("phi", phi, 0.002), ("vx", 1e-3 * np.exp((z - z_s) / D), 1e-6),
                          ("coordination", np.full_like(z, 4.5), 0.05)):
            f[f"profiles/all/{key}"] = q
            f[f"profiles/all/{key}_error"] = np.full_like(z, e)
        f["segregation/alpha"] = np.linspace(0, 1e-4, 5)


def study(out, name, est, cpu=None, cost=None, **kw):
    """cpu: the run's CPU seconds (run_status.json); cost: its cost line's (grains, liquid) s."""
    folder = f"{out}/{name}/run"
    analysis(f"{folder}/analysis/analysis.h5", **kw)
    os.makedirs(f"{out}/{name}/estimates")
    with open(f"{out}/{name}/manifest.json", "w") as f:
        json.dump({"runs": [{"id": "run", "folder": folder}]}, f)
    with open(f"{out}/{name}/estimates/run.json", "w") as f:
        json.dump({"wall_seconds": est}, f)
    if cpu is not None:
        with open(f"{folder}/run_status.json", "w") as f:
            json.dump({"cpu_seconds": cpu}, f)
    if cost is not None:
        os.makedirs(f"{out}/{name}/logs")
        with open(f"{out}/{name}/logs/run_run.log", "w") as f:
            f.write(f"bedshear: cost: grains {cost[0]} s (67 %), liquid and coupling {cost[1]} s "
                    "(33 %, 50 % of the grains' time); 1 fluid steps\n")


shutil.rmtree(SCRATCH, ignore_errors=True)
os.makedirs(SCRATCH)
out = f"{SCRATCH}/reduction"
page = f"{SCRATCH}/reduction.md"
cmd = ["/usr/bin/python3", f"{ROOT}/scripts/reduction_compare.py", out, "RUN", page]
r = subprocess.run(cmd, capture_output=True, text=True)
check(r.returncode == 2 and "baseline" in r.stderr, f"no baseline: exit 2 ({r.stderr.strip()})")
study(out, "baseline", 400.0, cpu=400.0, cost=(300.0, 150.0))
study(out, "dem_step", 300.0)                                   # the same bed, cheaper
# A model choice: the same estimate (the cost model does not price it), 20 % less CPU.
study(out, "liquid_euler", 400.0, cpu=320.0, cost=(300.0, 90.0))
study(out, "perturbed", 400.0)                                  # the null variant
study(out, "stiffness", 100.0, z_s=0.024 + 10 * 1e-3 * D, phi_shift=0.05)
subprocess.run(cmd, check=True, capture_output=True)
text = open(page).read()
rows = {line.split("|")[1].strip(): [c.strip() for c in line.split("|")[2:-1]]
        for line in text.splitlines() if line.startswith("| DEM step |") or
        line.startswith("| Grain stiffness |") or line.startswith("| Liquid integrator")}
dem, stiff = rows.get("DEM step"), rows.get("Grain stiffness")
null = [c.strip() for line in text.splitlines() if line.startswith("| Null (")
        for c in line.split("|")[2:-1]]
check(null[:1] == ["0 %"] and all(c == "safe" for c in null[1:]) and len(null) == 13,
      f"null variant equal to the baseline: saves 0 %, safe everywhere ({null})")
euler = rows.get("Liquid integrator (measured)")
check(euler is not None and euler[0] == "20 %" and all(c == "safe" for c in euler[1:]),
      f"model choice: 20 % of CPU saved, safe everywhere ({euler})")
check("saves 20 % of CPU time" in text and "0.50 with the defaults, 0.30 with the choice" in text,
      "model choice: the measured saving and both runs' liquid shares in its text")
check(dem is not None and dem[0] == "25 %" and all(c == "safe" for c in dem[1:]),
      f"equal variant: 25 % saved, safe everywhere ({dem})")
# Columns: saves, z_s, z_c, z_s - z_c, theta, film, surface V_x, phi bulk, Z creep, Z surface,
# phi, V_x, Z.
# The differences given: z_s 10 error bars of 1e-3 d, the film as much in mm, phi 0.05.
# z_s - z_c moves by 0.01 too, inside its error bar (z_c's 0.4): safe.
want = ["75 %", "**changes** (0.01)", "safe", "safe", "safe", "**changes** (0.024)", "safe",
        "**changes** (0.05)", "safe", "safe", "**changes** (0.05)", "safe", "safe"]
check(stiff == want,
      f"shifted variant changes in z_s, film and phi only, by as much ({stiff})")
check("Not run yet" in text, "a study not run is said so")

# A null run as far off as the shifted variant in z_s: that difference is then the spread of two
# runs of one bed, and holds ("within the null runs' spread"); phi(z), beyond it, still changes.
out2 = f"{SCRATCH}/reduction_noise"
study(out2, "baseline", 400.0)
study(out2, "perturbed_slower", 400.0, z_s=0.024 + 10 * 1e-3 * D)
study(out2, "stiffness", 100.0, z_s=0.024 + 10 * 1e-3 * D, phi_shift=0.05)
page2 = f"{SCRATCH}/reduction_noise.md"
subprocess.run(cmd[:2] + [out2, "RUN", page2], check=True, capture_output=True)
text2 = open(page2).read()
row = next(([c.strip() for c in line.split("|")[2:-1]] for line in text2.splitlines()
            if line.startswith("| Grain stiffness |")), None)
check(row is not None and row[1] == "safe" and row[5] == "safe" and row[10].startswith("**changes"),
      f"within the null runs' spread: z_s and the film hold, phi(z) still changes ({row})")
check("yes (within the null runs' spread)" in text2, "the table says why it holds")
null_row = next(([c.strip() for c in line.split("|")[2:-1]] for line in text2.splitlines()
                 if line.startswith("| Null (lid 1e-6 slower)")), None)
check(null_row is not None and null_row[1].startswith("**changes"),
      f"the null run itself is judged on its error bars alone ({null_row})")

# The figure shrinker.
src, dst = f"{SCRATCH}/big.png", f"{SCRATCH}/small.png"
y, x = np.mgrid[0:1000, 0:1200]
Image.fromarray(np.stack([(x % 256), (y % 256), ((x + y) % 256)], -1).astype(np.uint8)).save(src)
shrink = ["/usr/bin/python3", f"{ROOT}/scripts/campaign_figures.py", src, dst]
subprocess.run(shrink, check=True)
first = open(dst, "rb").read()
with Image.open(dst) as im:
    check(im.size == (640, 533), f"scaled to 640 x 533 ({im.size})")
check(len(first) < 200_000, f"under 200 kB ({len(first)} bytes)")
subprocess.run(shrink, check=True)
check(open(dst, "rb").read() == first, "the same bytes twice")
r = subprocess.run(shrink[:2] + [f"{SCRATCH}/none.png", dst], capture_output=True, text=True)
check(r.returncode == 2 and "none.png" in r.stderr, f"missing image: exit 2 ({r.stderr.strip()})")

print(f"{len(failures)} failures")
sys.exit(1 if failures else 0)
