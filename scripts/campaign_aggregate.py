#!/usr/bin/python3
"""Aggregates a campaign's runs (workflow/Snakefile, rule aggregate): for each group of runs that
differ only in their seed, the mean and the spread over seeds of every scalar of `bedshear
analyze` (scalars.csv) and of the profiles, and the paper-style figures with one curve per lid
speed (docs/campaigns.md, "What the aggregate holds").

    scripts/campaign_aggregate.py MANIFEST OUT_DIR

Writes OUT_DIR/scalars.csv (group, lid_speed, settings, quantity, unit, runs, mean, spread,
values), OUT_DIR/profiles.csv (group, z_over_d, then mean and spread of each profile) and the
figures OUT_DIR/profile_*.png and OUT_DIR/scalars.png. The spread is the sample standard deviation
over the group's seeds (n - 1 in the denominator), 0 for a group of one run.
"""
import csv
import json
import math
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

# Profiles of the paper's figures: column of profiles.csv, axis label, log scale.
PROFILES = [
    ("all/phi", "phi", "solid fraction", False),
    ("all/vx [m/s]", "vx", "grain velocity v_x [m/s]", True),
    ("all/coordination", "coordination", "coordination number", False),
    ("concentration_large_tail", "concentration", "large-grain concentration", False),
]
# Scalars against the lid speed, one curve per group of the other settings.
SCALARS = ["theta_over_theta_c", "z_s_over_d", "z_c_over_d", "z_f_over_d", "surface_velocity",
           "film"]


def read_scalars(folder):
    with open(os.path.join(folder, "analysis", "scalars.csv")) as f:
        return {r["name"]: (float(r["value"]), r["unit"]) for r in csv.DictReader(f)}


def read_profiles(folder):
    with open(os.path.join(folder, "analysis", "profiles.csv")) as f:
        rows = list(csv.DictReader(f))
    return {k: np.array([float(r[k]) for r in rows]) for k in rows[0]} if rows else {}


def spread(values):
    return float(np.std(values, ddof=1)) if len(values) > 1 else 0.0


def groups_of(runs):
    groups = {}
    for r in runs:
        groups.setdefault(r["group"], []).append(r)
    return groups


def label(members):
    r = members[0]
    parts = [] if r["lid"] is None else [f"{1000 * r['lid']:g} mm/s"]
    parts += [f"{k} = {v}" for k, v in sorted(r["set"].items())]
    return ", ".join(parts) or r["group"]


def write_scalars(groups, out):
    rows = []
    for g, members in groups.items():
        read = [read_scalars(r["folder"]) for r in members]
        for q in read[0]:
            values = [s[q][0] for s in read]
            rows.append({"group": g, "lid_speed": members[0]["lid"],
                         "settings": json.dumps(members[0]["set"], sort_keys=True),
                         "quantity": q, "unit": read[0][q][1], "runs": len(values),
                         "mean": repr(float(np.mean(values))), "spread": repr(spread(values)),
                         "values": ";".join(repr(v) for v in values)})
    with open(os.path.join(out, "scalars.csv"), "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=list(rows[0]))
        w.writeheader()
        w.writerows(rows)
    return rows


def profile_stats(groups):
    """Per group: z/d of its first run and the mean and spread of each profile on it."""
    stats = {}
    for g, members in groups.items():
        read = [read_profiles(r["folder"]) for r in members]
        z = read[0]["z_over_d"]
        s = {"z_over_d": z}
        for col, name, _, _ in PROFILES:
            if col not in read[0]:
                continue
            # Bins follow each run's mean diameter: the other seeds' profiles are interpolated
            # onto the first run's bin centres.
            on = np.array([np.interp(z, p["z_over_d"], p[col]) for p in read])
            s[name] = (on.mean(axis=0), on.std(axis=0, ddof=1) if len(read) > 1 else 0 * z)
        stats[g] = s
    return stats


def write_profiles(stats, out):
    names = [name for _, name, _, _ in PROFILES]
    with open(os.path.join(out, "profiles.csv"), "w", newline="") as f:
        w = csv.writer(f)
        cols = [c for n in names for c in (n, n + "_spread")]
        w.writerow(["group", "z_over_d"] + cols)
        for g, s in stats.items():
            for i, z in enumerate(s["z_over_d"]):
                row = [g, repr(float(z))]
                for n in names:
                    row += [repr(float(s[n][0][i])), repr(float(s[n][1][i]))] if n in s else ["", ""]
                w.writerow(row)


def plot_profiles(stats, groups, out):
    for _, name, axis, log in PROFILES:
        fig, ax = plt.subplots(figsize=(4, 5))
        for g, s in stats.items():
            if name not in s:
                continue
            mean, sd = s[name]
            z = s["z_over_d"]
            x = np.abs(mean) if log else mean
            line, = ax.plot(x, z, label=label(groups[g]))
            if np.any(sd > 0):
                lo, hi = mean - sd, mean + sd
                ax.fill_betweenx(z, np.abs(lo) if log else lo, np.abs(hi) if log else hi,
                                 color=line.get_color(), alpha=0.25, lw=0)
        if log:
            ax.set_xscale("log")
        ax.set_xlabel(axis)
        ax.set_ylabel("z / d")
        ax.legend(fontsize=7)
        fig.tight_layout()
        fig.savefig(os.path.join(out, f"profile_{name}.png"), dpi=110)
        plt.close(fig)


def plot_scalars(rows, out):
    fig, axes = plt.subplots(2, 3, figsize=(10, 6))
    for ax, q in zip(axes.flat, SCALARS):
        curves = {}
        for r in rows:
            if r["quantity"] == q and r["lid_speed"] is not None:
                curves.setdefault(r["settings"], []).append(
                    (1000 * r["lid_speed"], float(r["mean"]), float(r["spread"])))
        for settings, pts in sorted(curves.items()):
            pts.sort()
            u, m, s = zip(*pts)
            ax.errorbar(u, m, yerr=s, marker="o", capsize=3,
                        label=settings if settings != "{}" else None)
        ax.set_xlabel("lid speed [mm/s]")
        ax.set_title(q, fontsize=9)
        if any(k != "{}" for k in curves):
            ax.legend(fontsize=6)
    fig.tight_layout()
    fig.savefig(os.path.join(out, "scalars.png"), dpi=110)
    plt.close(fig)


def main(manifest_path, out):
    with open(manifest_path) as f:
        runs = json.load(f)["runs"]
    os.makedirs(out, exist_ok=True)
    groups = groups_of(runs)
    rows = write_scalars(groups, out)
    stats = profile_stats(groups)
    write_profiles(stats, out)
    plot_profiles(stats, groups, out)
    plot_scalars(rows, out)
    bad = [r["quantity"] for r in rows if not math.isfinite(float(r["mean"]))]
    print(f"campaign_aggregate: {len(runs)} runs in {len(groups)} groups -> {out}"
          + (f" (not finite: {sorted(set(bad))})" if bad else ""))


if __name__ == "__main__":
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    main(sys.argv[1], sys.argv[2])
