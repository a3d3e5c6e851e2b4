#!/usr/bin/python3
"""The reduction study's page (docs/reduction.md): each reduction of the reduced bed against the
fuller run it reduces, quantity by quantity with the analyses' error bars, and what it saves.

    scripts/reduction_compare.py OUT REDUCED_RUN PAGE

OUT holds one campaign per study (OUT/baseline, OUT/footprint, ... written by
workflow/campaigns/reduction/*.yaml) and OUT/shear_time/toT/, the analyses of REDUCED_RUN (the
reduced campaign's 106 mm/s run, 3 s of shear) over the windows [0.2 s, T].
A quantity "holds" when the two runs differ by at most twice their combined error bar
(sqrt(e1^2 + e2^2)); a profile holds when at most a tenth of the compared z bins differ by more.
"""
import glob
import json
import math
import os
import re
import sys

import h5py
import numpy as np

SCALARS = ("z_s_over_d", "z_c_over_d", "theta_over_theta_c", "film", "surface_velocity")


def scalar(f, name):
    return (float(np.ravel(f["scalars/" + name][()])[0]),
            float(np.ravel(f["scalars/" + name + "_error"][()])[0]))


def band(z, q, e, lo, hi):
    """Mean of q over the finite bins lo <= z < hi and its error (independent bins)."""
    sel = (z >= lo) & (z < hi) & np.isfinite(q) & np.isfinite(e)
    if not sel.any():
        return math.nan, math.nan
    return float(np.mean(q[sel])), float(math.sqrt(np.sum(e[sel] ** 2)) / sel.sum())


def measure(path):
    m = {}
    with h5py.File(path, "r") as f:
        for name in SCALARS:
            m[name] = scalar(f, name)
        d = scalar(f, "d")[0]
        p = f["profiles"]
        z = p["z"][()] / d
        m["profile"] = {k: (p[f"all/{k}"][()], p[f"all/{k}_error"][()])
                        for k in ("phi", "vx", "coordination")}
        m["z"] = z
        zs, zc = m["z_s_over_d"][0], m["z_c_over_d"][0]
        m["bedload"] = (zs - zc, math.hypot(m["z_s_over_d"][1], m["z_c_over_d"][1]))
        zz, ze = m["profile"]["coordination"]
        m["Z_creep"] = band(z, zz, ze, 1.0, zc)
        m["Z_surface"] = band(z, zz, ze, zs - 1.5, zs - 0.5)
        ph, pe = m["profile"]["phi"]
        m["phi_bulk"] = band(z, ph, pe, 1.0, zs - 2.0)
        seg = f["segregation"]
        m["alpha_end"] = (float(seg["alpha"][()][-1]), math.nan)
    return m


def run_cpu(folder):
    """CPU seconds of a run (its run_status.json, summed over its pieces), NaN without one."""
    path = f"{folder}/run_status.json"
    if not os.path.isfile(path):
        return math.nan
    with open(path) as fh:
        return float(json.load(fh).get("cpu_seconds", math.nan))


def cost_lines(out, stage):
    """The (grains s, liquid and coupling s) of every cost line in the run's log, in order."""
    log = f"{out}/logs/run_{stage}.log"
    if not os.path.isfile(log):
        return []
    hits = (re.search(r"cost: grains ([\d.e+]+) s .*liquid and coupling ([\d.e+]+) s", line)
            for line in open(log))
    return [(float(h.group(1)), float(h.group(2))) for h in hits if h]


def run_cost(folder, stage, out):
    """(measured s: the run's CPU time, else its last cost line's time; the cost model's
    estimate s). CPU time, since the study's runs share the machine with other work whose turns
    the wall time (and the cost line, which is wall time by phase) would count."""
    measured = run_cpu(folder)
    lines = cost_lines(out, stage)
    if not math.isfinite(measured) and lines:
        measured = sum(lines[-1])
    est = math.nan
    est_path = f"{out}/estimates/{stage}.json"
    if os.path.isfile(est_path):
        with open(est_path) as fh:
            est = json.load(fh)["wall_seconds"]
    return measured, est


def liquid_share(out, stage):
    """The run's liquid and coupling over its grains' time (its first cost line), NaN without
    one."""
    lines = cost_lines(out, stage)
    return lines[0][1] / lines[0][0] if lines else math.nan


def campaign(out, study):
    """The study's one run: (analysis file, measured s, estimated s, liquid over grains), None
    when not run."""
    man = f"{out}/{study}/manifest.json"
    if not os.path.isfile(man):
        return None
    with open(man) as fh:
        r = json.load(fh)["runs"][0]
    h5 = f"{r['folder']}/analysis/analysis.h5"
    if not os.path.isfile(h5):
        return None
    return (h5, *run_cost(r["folder"], r["id"], f"{out}/{study}"),
            liquid_share(f"{out}/{study}", r["id"]))


def holds(a, b):
    (va, ea), (vb, eb) = a, b
    if not (math.isfinite(va) and math.isfinite(vb)):
        return None
    tol = 2 * math.hypot(ea if math.isfinite(ea) else 0, eb if math.isfinite(eb) else 0)
    return abs(va - vb) <= tol


def profile_diff(ref, red, key, log=False):
    """Bins below the surface compared on depth (z_s - z)/d: (bins off by > 2 sigma, compared,
    largest |difference|). V_x is compared as log10 where both are positive."""
    zr = ref["z_s_over_d"][0] - ref["z"]
    zd = red["z_s_over_d"][0] - red["z"]
    qr, er = ref["profile"][key]
    qd, ed = red["profile"][key]
    top = min(ref["z_s_over_d"][0], red["z_s_over_d"][0]) - 1.0  # 1 d above the floor
    sel = (zr >= 0.25) & (zr <= top) & np.isfinite(qr) & np.isfinite(er)
    # The reduced run's profile at the reference's depths (bins of equal width in d).
    order = np.argsort(zd)
    qi = np.interp(zr[sel], zd[order], qd[order])
    ei = np.interp(zr[sel], zd[order], ed[order])
    a, ea = qr[sel], er[sel]
    if log:
        ok = (a > 0) & (qi > 0)
        a, ea, qi, ei = a[ok], ea[ok], qi[ok], ei[ok]
        ea, ei = ea / (a * math.log(10)), ei / (qi * math.log(10))
        a, qi = np.log10(a), np.log10(qi)
    diff = np.abs(a - qi)
    off = int(np.sum(diff > 2 * np.hypot(ea, ei)))
    return off, int(diff.size), float(diff.max()) if diff.size else math.nan


def fmt(v, digits=3):
    x, e = v
    if not math.isfinite(x):
        return "–"
    return f"{x:.{digits}g}" + (f" ± {e:.2g}" if math.isfinite(e) and e > 0 else "")


ROWS = (("z_s/d", "z_s_over_d"), ("z_c/d", "z_c_over_d"), ("(z_s − z_c)/d", "bedload"),
        ("θ/θ_c", "theta_over_theta_c"),
        ("film [mm]", "film"), ("surface V_x [mm/s]", "surface_velocity"),
        ("⟨φ⟩ bulk", "phi_bulk"), ("⟨Z⟩ creep", "Z_creep"), ("⟨Z⟩ surface", "Z_surface"),
        ("α at the end", "alpha_end"))
SCALE = {"film": 1e3, "surface_velocity": 1e3}


def answer(h, by_noise):
    return "yes (within the null runs' spread)" if by_noise else ("yes" if h else "no")


def compare(name, what, ref, red, cost_ref, cost_red, designed=(), noise=None):
    """The table of one reduction; `designed`: quantities the reduction sets (not judged);
    `noise`: per quantity the largest difference of the null runs (what two runs of one bed
    differ by): a difference within it holds too."""
    lines = [f"### {name}", "", what, "",
             "| quantity | fuller | reduced | holds (2σ) |", "|---|---:|---:|---|"]
    verdict = {}  # quantity: (holds or None, |difference|)

    def within_noise(key, diff):
        return bool(noise) and math.isfinite(diff) and diff <= noise.get(key, -1.0)

    for label, key in ROWS:
        s = SCALE.get(key, 1)
        a = (ref[key][0] * s, ref[key][1] * s)
        b = (red[key][0] * s, red[key][1] * s)
        h = holds(a, b) if key != "alpha_end" and key not in designed else None
        diff = abs(a[0] - b[0])
        by_noise = h is False and within_noise(key, diff)
        h = True if by_noise else h
        verdict[key] = ("set" if key in designed else h, diff)
        judged = "set by the reduction" if key in designed else "–"
        lines.append(f"| {label} | {fmt(a)} | {fmt(b)} | "
                     f"{judged if h is None else answer(h, by_noise)} |")
    for label, key, log in (("φ(z)", "phi", False), ("V_x(z), log10", "vx", True),
                            ("Z(z)", "coordination", False)):
        off, n, worst = profile_diff(ref, red, key, log)
        h = n > 0 and off <= max(1, n // 10)
        by_noise = not h and n > 0 and within_noise(key, worst)
        h = h or by_noise
        verdict[key] = (h, worst)
        lines.append(f"| {label}: bins off by > 2σ | {n} compared | {off} (largest "
                     f"\\|Δ\\| {worst:.2g}) | "
                     f"{answer(h, by_noise)} |")
    if cost_ref and cost_red:
        lines += ["", f"Cost: fuller {cost_ref}, reduced {cost_red}."]
    return lines + [""], verdict


def cost_text(c):
    measured, est = c
    parts = []
    if math.isfinite(est):
        parts.append(f"{est:.0f} s estimated")
    if math.isfinite(measured):
        parts.append(f"{measured:.0f} s measured")
    return ", ".join(parts) or "–"


def ratio(x):
    return f"{x:.2f}" if math.isfinite(x) else "– (no cost line)"


def saving(c_ref, c_red):
    (m_ref, e_ref), (m_red, e_red) = c_ref, c_red
    est = 1 - e_red / e_ref if math.isfinite(e_ref) and math.isfinite(e_red) else math.nan
    mea = 1 - m_red / m_ref if math.isfinite(m_ref) and math.isfinite(m_red) else math.nan
    return est, mea


def main(out, reduced_run, page):
    studies = {s: campaign(out, s) for s in ("baseline", "footprint", "depth", "stiffness",
                                             "dem_step", "liquid_euler", "kernel_width",
                                             "euler_width", "perturbed", "perturbed_slower")}
    if studies["baseline"] is None:
        print("reduction_compare: error: no analysed baseline in " + out +
              "; remedy: run scripts/reduction_study.sh", file=sys.stderr)
        return 2
    base = measure(studies["baseline"][0])
    base_cost, base_share = studies["baseline"][1:3], studies["baseline"][3]
    body, table = [], []
    spec = (("Footprint: 30 × 15 mm against 60 × 15 mm", "footprint", True, ()),
            ("Bed depth: 7 d against 10 d", "depth", False, ("z_s_over_d", "z_c_over_d")),
            ("Grain stiffness: E = 46 MPa with dt = 2.5e-6 s against 460 MPa with 1e-6 s",
             "stiffness", False, ()),
            ("DEM step: 2e-6 s against 1e-6 s", "dem_step", False, ()))
    # Model choices the cost model does not price (it counts grains, cells and steps): their
    # saving is the measured CPU time, and the liquid's share is each run's cost line.
    choices = (("Liquid integrator: backward Euler against ark324", "liquid_euler"),
                ("Kernel width: σ = 0.3 d against 0.5 d", "kernel_width"),
                ("Euler and σ = 0.3 d: both against ark324 and σ = 0.5 d", "euler_width"))
    # The null variants first: the yardstick of what two runs of one bed differ by anyway. Each
    # quantity's largest difference over them is the noise every other row is judged against.
    noise = {}
    for study, how in (("perturbed", "faster"), ("perturbed_slower", "slower")):
        if studies[study] is None:
            continue
        lines, v = compare(
            f"Null variant: the lid 1e-6 {how}",
            "Saves nothing and changes nothing the study can resolve: the two runs part at "
            "round-off and grow apart as two runs of one granular bed do. Where it \"changes\", "
            "the error bars over time within a run understate the spread between runs, and a "
            "row sharing the baseline's bed (the DEM step, the model choices) changes there "
            "only if it differs by more than the null variants do.", base,
            measure(studies[study][0]), None, None)
        body += lines
        table.append((f"Null (lid 1e-6 {how})", v, 0.0))
        for key, (_, diff) in v.items():
            if math.isfinite(diff):
                noise[key] = max(noise.get(key, 0.0), diff)
    for title, study, reduced_is_base, designed in spec:
        s = studies[study]
        if s is None:
            body += [f"### {title}", "", "Not run yet (scripts/reduction_study.sh runs it).", ""]
            continue
        other, other_cost = measure(s[0]), s[1:3]
        ref, red = (other, base) if reduced_is_base else (base, other)
        c_ref, c_red = (other_cost, base_cost) if reduced_is_base else (base_cost, other_cost)
        est, mea = saving(c_ref, c_red)
        what = (f"Saves {100 * est:.0f} % of the run's time by the cost model"
                + (f" ({100 * mea:.0f} % of CPU time measured here)" if math.isfinite(mea) else "") + ".")
        lines, v = compare(title, what, ref, red, cost_text(c_ref), cost_text(c_red), designed,
                           noise)
        body += lines
        table.append((title.split(":")[0], v, est))
    for title, study in choices:
        s = studies[study]
        if s is None:
            body += [f"### {title}", "", "Not run yet (scripts/reduction_study.sh runs it).", ""]
            continue
        other, other_cost, share = measure(s[0]), s[1:3], s[3]
        _, mea = saving(base_cost, other_cost)
        what = (f"A model choice, not a reduction: the cost model prices both runs alike; "
                f"saves {100 * mea:.0f} % of CPU time measured here. Liquid and coupling over "
                f"the grains' time (the runs' cost lines): {ratio(base_share)} with the "
                f"defaults, {ratio(share)} with the choice.")
        lines, v = compare(title, what, base, other, cost_text(base_cost), cost_text(other_cost),
                           noise=noise)
        body += lines
        table.append((title.split(":")[0] + " (measured)", v, mea))
    # Shear time: windows of one 3 s run.
    windows = sorted(glob.glob(f"{out}/shear_time/to*/analysis.h5"),
                     key=lambda p: float(re.search(r"to([\d.]+)", p).group(1)))
    if windows:
        full = measure(windows[-1])
        t_full = float(re.search(r"to([\d.]+)", windows[-1]).group(1)) - 0.2
        body += [f"The shear-time rows: windows of the reduced campaign's 3 s run at 106 mm/s, "
                 f"whose film is {1e3 * full['film'][0]:.2f} mm (θ/θ_c "
                 f"{full['theta_over_theta_c'][0]:.3g}); the windows share their start, so "
                 "each difference is what the bed does after the shorter window.", ""]
        for w in windows[:-1]:
            t = float(re.search(r"to([\d.]+)", w).group(1)) - 0.2
            title = f"Shear time: {t:g} s against {t_full:g} s"
            lines, v = compare(title, f"Saves {100 * (1 - t / t_full):.0f} % of the shear "
                               "phase (the windows [0.2 s, 0.2 s + t] of one run).", full,
                               measure(w), None, None)
            body += lines
            table.append((f"Shear time {t:g} s", v, 1 - t / t_full))
    keys = [k for _, k in ROWS if k != "alpha_end"] + ["phi", "vx", "coordination"]
    labels = [l for l, k in ROWS if k != "alpha_end"] + ["φ(z)", "V_x(z)", "Z(z)"]
    conclusion = ["| reduction | saves | " + " | ".join(labels) + " |",
                  "|---|---:|" + "---|" * len(labels)]
    for name, v, est in table:
        cells = ["–" if v[k][0] is None else "set by it" if v[k][0] == "set" else
                 ("safe" if v[k][0] else f"**changes** ({v[k][1]:.2g})") for k in keys]
        conclusion.append(f"| {name} | {100 * est:.0f} % | " + " | ".join(cells) + " |")
    with open(page, "w") as fh:
        fh.write("\n".join(header(base, reduced_run, out) + conclusion + [""] + body +
                           footer()) + "\n")
    print(f"wrote {page}")
    return 0


def study_cpu(out):
    """(CPU minutes, shear runs, settlings) over every stage folder of the study's campaigns."""
    runs = settles = 0
    total = 0.0
    for status in sorted(glob.glob(f"{out}/*/*/run_status.json")):
        cpu = run_cpu(os.path.dirname(status))
        if math.isfinite(cpu):
            total += cpu
            if os.path.basename(os.path.dirname(status)).startswith("settle"):
                settles += 1
            else:
                runs += 1
    return total / 60, runs, settles


def header(base, reduced_run, out):
    minutes, runs, settles = study_cpu(out)
    cost = (f"{minutes:.0f} core-minutes of CPU here for the {runs} shear runs and {settles}"
            if runs else "")
    return ["<!-- Written by scripts/reduction_compare.py from the study's analyses: do not edit "
            "the tables; the text is in the script. -->",
            "# Which reductions are safe for which quantity", "",
            "The reduced campaign ([cases.md](cases.md), \"The reduced campaign\") shrinks the",
            "paper's run in footprint and shear time and keeps its depth, film, grains and steps.",
            "This study varies one reduction at a time on the reduced bed at 106 mm/s",
            "(θ/θ_c = 3.2), all runs 0.2 s at rest and 1 s of shear, analysed over the shear",
            "(`bedshear analyze --from 0.2`), and says what each changes in φ(z), V_x(z), z_s, z_c,",
            "⟨Z⟩ and α(t), with the analyses' error bars (blocking standard errors), and what it",
            "saves in time. Two model choices that the cost model does not price (the liquid's",
            "integrator, the void-fraction kernel's width) are measured the same way, and two null",
            "variants (the lid 1e-6 faster, 1e-6 slower) give the spread between two runs of one",
            "bed that the error bars over time within a run do not hold.", "",
            (f"Regenerate (one run at a time; {cost} settlings, measured while other work shared "
             "the 2 cores):" if cost else "Regenerate (one run at a time):"), "",
            "```sh", "scripts/reduction_study.sh", "```", "",
            "It runs the campaigns `workflow/campaigns/reduction/*.yaml` (baseline, footprint,",
            "depth, stiffness, dem_step, and the model choices liquid_euler, kernel_width and",
            "euler_width, the null variants perturbed and perturbed_slower) with the campaign",
            "workflow ([campaigns.md](campaigns.md)),",
            f"analyses the reduced campaign's 3 s run at 106 mm/s (`{reduced_run}`) over shorter",
            "windows for the shear time, and writes this page (`scripts/reduction_compare.py`).", "",
            "**How to read it.** \"fuller\" is the run without the reduction, \"reduced\" the run",
            "with it. In the conclusion, \"changes\" gives the difference (film and surface V_x",
            "in mm and mm/s; for a profile the largest over its bins, V_x in decades of log10).",
            "A scalar is safe when the two differ by at most twice their combined error",
            "bar; a profile when at most a tenth of the z bins compared (on the depth below z_s,",
            "from d/4 below it to 1 d above the floor of the shallower bed) differ by more. One",
            "second of shear gives 20 snapshots per window: the error bars are short-run ones, and",
            "α (not given an error bar by `analyze`) is listed, not judged. A quantity also holds",
            "when its difference is at most the larger of the two null runs' differences (\"within",
            "the null runs' spread\"): two runs of one bed differ by that much anyway. The null runs",
            "themselves, and the shear-time windows (one run's own evolution), are judged on the",
            "error bars alone.", "",
            "## Conclusion", ""]


def footer():
    return ["## Notes", "",
            "* The depth variant keeps the film (lid = its z_s + 5.74 mm, z_s measured on its",
            "  settled bed), so its θ is the baseline's; its cells keep the baseline's size (11",
            "  in z). The footprint variant doubles the grains and the cells in x.",
            "* The stiffness variant settles and shears with the soft grains (a bed in",
            "  equilibrium with its own stiffness); the DEM-step variant shears the baseline's",
            "  settled bed. Both keep the fluid step at 1e-4 s (40 and 50 DEM steps per fluid step).",
            "* The footprint, depth and stiffness variants settle a bed of their own (other grains",
            "  placed at random), so their differences include the spread between two beds, which",
            "  the error bars (over time within one run) do not hold; the DEM-step variant, the",
            "  model choices and the shear-time windows share one bed. A second seed of the",
            "  baseline (`seeds: [1, 2]` in `baseline.yaml`) would measure that spread.",
            "* The model choices (liquid integrator, kernel width) are read as the reductions:",
            "  \"fuller\" is the run with the defaults (ark324, σ = 0.5 d), \"reduced\" the run",
            "  with the choice. The cells are the paper's size (0.8 of a large grain, 1.3 of a",
            "  small one), so what the kernel's width changes here it changes on the paper's bed.",
            "* |α| stays below 4e-4 in every run: nothing segregates within 1 s of shear (the",
            "  paper's α grows over minutes), so α cannot judge a reduction here.",
            "* The cost model ([campaigns.md](campaigns.md), \"The cost model\") prices each run",
            "  from its grains, cells and steps, independent of the machine's load; the measured",
            "  times are the runs' CPU times (`run_status.json`), which the load of the moment",
            "  moves far less than their wall times (on a shared machine, 1.2-1.6 times longer here)."]


if __name__ == "__main__":
    if len(sys.argv) != 4:
        sys.exit(__doc__)
    sys.exit(main(*sys.argv[1:4]))
