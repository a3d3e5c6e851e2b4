#!/usr/bin/python3
"""The reduced campaign side by side with the paper: reads each run's `bedshear analyze` output
(analysis.h5), checks that its film and its theta/theta_c are the paper's and that a bedload
layer moves, and writes the Markdown page and the checks, one line per run ("pass" or "FAIL"),
to CHECKS. The workflow's `check` rule fails on a FAIL line; the page is kept either way.

    scripts/compare_paper.py MANIFEST docs/reduced_campaign.md CHECKS

MANIFEST is the campaign's list of runs (OUT/manifest.json, written by workflow/Snakefile) with
its campaign file's paper_check: the paper's theta/theta_c of each lid speed, the tolerances.
"""
import json
import math
import os
import sys

import h5py
import numpy as np

# The paper's stated numbers (Gonzalez & Franklin 2024, section 3), quantity by quantity.
PAPER = {
    "z_s_over_d": "10-12",
    "z_c_over_d": "6-8",
    "bedload_over_d": "2-6, growing with theta",
    "creep_over_surface": "~1e-5 (5 orders of magnitude)",
    "ffp_creep": "0.25 (called buoyancy)",
    "ffp_surface": "0.6-1.0",
    "z_f_over_d": "8-9, decreasing with theta",
    "fc_over_ffp_below": "1.7 (= S - 1)",
    "fc_over_ffp_above": "1.5",
    "z_creep": "4-5",
    "z_surface": "3-4",
    "alpha": "faster and stronger at higher theta",
    "angle": "-45 deg",
}


def scalar(f, name):
    v = f["scalars/" + name][()]
    e = f["scalars/" + name + "_error"][()]
    return float(np.ravel(v)[0]), float(np.ravel(e)[0])


def band_mean(z, q, lo, hi):
    """Mean of the finite values of q over lo <= z < hi, nan if none."""
    sel = (z >= lo) & (z < hi) & np.isfinite(q)
    return float(np.mean(q[sel])) if sel.any() else math.nan


def measure(path):
    m = {}
    with h5py.File(path, "r") as f:
        for name in ("theta", "theta_over_theta_c", "z_s_over_d", "z_c_over_d", "z_f_over_d",
                     "surface_velocity", "lid_velocity", "film", "d", "phi_sat"):
            m[name] = scalar(f, name)
        d = m["d"][0]
        p = f["profiles"]
        z = p["z"][()] / d
        vx = p["all/vx"][()]
        zs, zc, zf = m["z_s_over_d"][0], m["z_c_over_d"][0], m["z_f_over_d"][0]
        creep_lo = 1.0
        m["bedload_over_d"] = (zs - zc, math.hypot(m["z_s_over_d"][1], m["z_c_over_d"][1]))
        creep_v = band_mean(z, vx, creep_lo, zc)
        m["creep_over_surface"] = creep_v / m["surface_velocity"][0]
        ffp = p["all/force_fluid_over_weight"][()]
        m["ffp_creep"] = band_mean(z, ffp, creep_lo, zc)
        m["ffp_surface"] = band_mean(z, ffp, zs - 1.0, zs)
        cf = p["all/contact_over_fluid"][()]
        m["fc_over_ffp_below"] = band_mean(z, cf, creep_lo, zf)
        m["fc_over_ffp_above"] = band_mean(z, cf, zf, zs - 0.5)
        zz = p["all/coordination"][()]
        m["z_creep"] = band_mean(z, zz, creep_lo, zc)
        m["z_surface"] = band_mean(z, zz, zs - 1.5, zs - 0.5)
        seg = f.get("segregation")
        if seg is not None and "alpha" in seg:
            alpha = seg["alpha"][()]
            m["alpha_end"] = float(alpha[-1])
            m["alpha_tau"] = float(np.ravel(seg["fit_time_constant"][()])[0])
            m["alpha_amp"] = float(np.ravel(seg["fit_amplitude"][()])[0])
            if "initial_slope" in seg:
                m["alpha_slope"] = float(np.ravel(seg["initial_slope"][()])[0])
        ca = f.get("contact_angles")
        if ca is not None and "angle" in ca:
            ang = ca["angle"][()]
            below = ang < 0
            peaks = {}
            for layer in ca:
                if layer == "angle" or layer.endswith("_counts") or not layer.startswith("bedload"):
                    continue
                c = ca[layer][()]
                if c.shape == ang.shape and np.any(c[below] > 0):
                    peaks[layer] = float(ang[below][np.argmax(c[below])])
            m["angle"] = peaks
        m["bedload_moves"] = bool(np.nanmax(vx[(z >= zc) & (z < zs)]) > 100 * abs(creep_v))
    return m


def fmt(x, err=None, digits=3):
    if x is None or (isinstance(x, float) and not math.isfinite(x)):
        return "–"
    s = f"{x:.{digits}g}"
    return s + (f" ± {err:.2g}" if err is not None and math.isfinite(err) else "")


FIGURES = (("fig7_tracked_start", "Fig. 7, start"), ("fig7_tracked_end", "Fig. 7, end"),
           ("fig8_network_roses", "Fig. 8"))


def figures_section(page, runs):
    """The runs' Fig. 7 and 8 images that the workflow copied beside the page (img/PAGE/)."""
    stem = os.path.splitext(os.path.basename(page))[0]
    here = os.path.dirname(page)
    lines = []
    for key, r in runs.items():
        cells = [(f"img/{stem}/{key}_{name}.png", label) for name, label in FIGURES]
        cells = [(rel, label) for rel, label in cells if os.path.isfile(os.path.join(here, rel))]
        if cells:
            lines += [f"**{1000 * r['lid']:.0f} mm/s.** " +
                      " ".join(f"![{label}, {1000 * r['lid']:.0f} mm/s]({rel})"
                               for rel, label in cells), ""]
    if not lines:
        return []
    return ["", "## The paper's Figs. 7 and 8", "",
            "`bedshear render` from each run and its analysis (rule `figures`, "
            "[render.md](render.md)). Fig. 7: the tracked large grains marked by starting layer",
            "(creep red, bedload bottom violet, middle blue, top green) over the faded 5 mm slab,",
            "at the first and the last snapshot. Fig. 8: the contact network with the same grains",
            "marked, under the contact-angle roses of the large grains of each layer (0° downstream,",
            "90° up; petal length: the bin's frequency over the rose's largest).", "", *lines]


def main(manifest_path, page, checks_path):
    with open(manifest_path) as f:
        manifest = json.load(f)
    cfg = manifest["paper_check"]
    # JSON keys are text: the lid speeds as the campaign file wrote them.
    ratio = {float(k): v for k, v in cfg["theta_ratio"].items()}
    runs = {r["id"]: dict(r, theta_ratio=ratio[r["lid"]]) for r in manifest["runs"]}
    rel = cfg["theta_relative_uncertainty"]
    rows, checks, failed = {}, [], False
    for key, r in runs.items():
        m = measure(f"{r['folder']}/analysis/analysis.h5")
        rows[key] = m
        want = r["theta_ratio"]
        got, err = m["theta_over_theta_c"]
        tol = math.hypot(rel * want, 2 * err)
        ok_theta = abs(got - want) <= tol
        ok_moves = m["bedload_moves"]
        film = m["film"][0]
        ok_film = cfg["film_range"][0] <= film <= cfg["film_range"][1]
        failed |= not (ok_theta and ok_moves and ok_film)
        checks.append(f"| {1000 * r['lid']:.0f} | {1000 * film:.2f} ({'pass' if ok_film else 'FAIL'}) | "
                      f"{want} | {got:.3g} ± {err:.2g} | ± {tol:.2g} | "
                      f"{'pass' if ok_theta else 'FAIL'} | {'yes' if ok_moves else 'NO'} |")
    keys = list(runs)
    head = "| quantity | paper | " + " | ".join(
        f"{1000 * runs[k]['lid']:.0f} mm/s" for k in keys) + " |"
    sep = "|---|---|" + "---:|" * len(keys)
    out = ["<!-- Written by scripts/compare_paper.py from the campaign's analyses: do not edit. -->",
           "# The reduced campaign beside the paper", "",
           "Regenerate: `snakemake -s workflow/Snakefile --cores 2` (runs, analyses, this page). "
           "The scenes, the reductions and the definitions: [cases.md](cases.md), "
           "[analysis.md](analysis.md).", "",
           "## Checks", "",
           "The film h_f = H − z_s must lie in the paper's 5.3–5.8 mm; θ/θ_c must be the paper's",
           "label within 9.4 % (θ ∝ 1/h_f over that film range) and twice the run's error bar; the",
           "bedload layer moves when its fastest bin is 100 times the creep layer's mean |V_x|.", "",
           "| U_lid [mm/s] | film [mm] | paper θ/θ_c | measured θ/θ_c | allowed | θ | bedload moves |",
           "|---:|---:|---:|---:|---:|---|---|", *checks, "",
           "## Quantity by quantity", "", head, sep]

    def line(label, key, digits=3, err=False):
        cells = []
        for k in keys:
            v = rows[k].get(key)
            if isinstance(v, tuple):
                cells.append(fmt(v[0], v[1] if err else None, digits))
            else:
                cells.append(fmt(v, None, digits))
        out.append(f"| {label} | {PAPER.get(key, '')} | " + " | ".join(cells) + " |")

    line("θ/θ_c", "theta_over_theta_c", err=True)
    line("bed surface z_s/d", "z_s_over_d", err=True)
    line("creep–bedload kink z_c/d", "z_c_over_d", err=True)
    line("bedload thickness (z_s − z_c)/d", "bedload_over_d", err=True)
    line("creep ⟨V_x⟩ / surface ⟨V_x⟩", "creep_over_surface", 2)
    line("⟨F_fp⟩/(m_p g), creep layer", "ffp_creep")
    line("⟨F_fp⟩/(m_p g), top d below z_s", "ffp_surface")
    line("z_f/d", "z_f_over_d", err=True)
    line("⟨F_c⟩/⟨F_fp⟩ below z_f", "fc_over_ffp_below")
    line("⟨F_c⟩/⟨F_fp⟩ above z_f", "fc_over_ffp_above")
    line("⟨Z⟩ creep layer", "z_creep")
    line("⟨Z⟩ near the surface", "z_surface")
    line("α at the end of the run", "alpha_end")
    line("α initial slope [1/s]", "alpha_slope", 2)
    line("α fit: time constant τ [s] (– : α has not begun to saturate)", "alpha_tau")
    line("α fit: amplitude A", "alpha_amp")
    cells = []
    for k in keys:
        peaks = rows[k].get("angle") or {}
        cells.append(", ".join(f"{v:.0f}°" for _, v in sorted(peaks.items())) or "–")
    out.append(f"| contact-angle peak below the grain, bedload layers (bottom, middle, top) | "
               f"{PAPER['angle']} | " + " | ".join(cells) + " |")
    out += ["", "## Arithmetic behind the paper's numbers", "",
            "* Buoyancy of a grain of the mean diameter d = 2.4 mm is ρ_f/ρ_p = 931/2500 = 0.37 m_p g.",
            "  Averaged over the grains of the 40 : 60 mix by volume (large 3 mm, small 2 mm: 17 % of",
            "  the grains large by number), the mean grain volume is 0.81 of that of d, so the mean",
            "  buoyancy is 0.30 m_p g; the paper's 0.25 m_p g is below both.",
            "* S − 1 = 2500/931 − 1 = 1.69: in a static bed each grain's contacts carry its weight less",
            "  its buoyancy, (S − 1) times the buoyancy, which is the paper's ⟨F_c⟩/⟨F_fp⟩ ≈ 1.7.",
            "* θ = η γ̇_f / ((ρ_p − ρ_f) g d) with the paper's γ̇_f = 5.7–11.3 1/s gives 0.10–0.20, not",
            "  the 0.15–0.32 it states; 0.15–0.32 follows from γ̇_f = U_lid,r/h_f = 8.5–18 1/s, i.e. the",
            "  lid speeds over the film less 5–10 % for the grains' surface velocity. The labels",
            "  θ/θ_c = 1.5–3.2 are compared here.",
            "* The paper writes d = (0.4 d_l + 0.6 d_s)/2 = 2.4 mm; 0.4 d_l + 0.6 d_s = 2.4 mm without",
            "  the /2, which is the d used here (the solid-volume-weighted mean diameter)."]
    out += figures_section(page, runs)
    with open(page, "w") as fh:
        fh.write("\n".join(out) + "\n")
    with open(checks_path, "w") as fh:
        fh.write("\n".join(checks) + "\n")
    print("\n".join(checks))
    print("some checks FAIL" if failed else "every check passes")
    return 0


if __name__ == "__main__":
    if len(sys.argv) != 4:
        sys.exit(__doc__)
    sys.exit(main(sys.argv[1], sys.argv[2], sys.argv[3]))
