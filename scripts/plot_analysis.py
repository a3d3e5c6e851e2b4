#!/usr/bin/env python3
"""Plots of `bedshear analyze`: one PNG per figure of Gonzalez & Franklin (2024) that the run's
data supports, from <analysis folder>/analysis.h5 into <analysis folder>/plots/.

Usage: python3 scripts/plot_analysis.py ANALYSIS_FOLDER
Needs matplotlib and h5py (Debian: python3-matplotlib python3-h5py)."""
import os
import sys
import warnings

import h5py
import matplotlib

matplotlib.use("Agg")
# Empty bins are NaN and a log axis of a profile with no positive value is left linear: neither
# is worth a warning per plot.
warnings.simplefilter("ignore", UserWarning)
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402


def scalar(f, name):
    return float(f["scalars/" + name][0]) if "scalars/" + name in f else float("nan")


def levels(ax, f, d, horizontal=True):
    """z_s, z_c, z_f as lines in z/d."""
    for name, style in (("z_s", "-"), ("z_c", "--"), ("z_f", ":")):
        z = scalar(f, name) / d
        if np.isfinite(z):
            (ax.axhline if horizontal else ax.axvline)(z, color="grey", ls=style, lw=0.8,
                                                       label=name)


def profile(ax, f, name, zd, scale=1.0, label=None, **kw):
    key = "profiles/" + name
    if key not in f:
        return
    y = f[key][:] / scale
    err = f[key + "_error"][:] / scale if key + "_error" in f else None
    ax.errorbar(y, zd, xerr=err, fmt="o-", ms=2.5, lw=0.8, label=label or name, **kw)


def main(folder):
    f = h5py.File(os.path.join(folder, "analysis.h5"), "r")
    out = os.path.join(folder, "plots")
    os.makedirs(out, exist_ok=True)
    d = scalar(f, "d")
    zd = f["profiles/z_over_d"][:]
    groups = [g for g in f["profiles"] if isinstance(f["profiles"][g], h5py.Group)]
    species = [g for g in groups if g != "all"]
    written = []

    def save(fig, name):
        path = os.path.join(out, name)
        fig.tight_layout()
        fig.savefig(path, dpi=130)
        plt.close(fig)
        written.append(path)

    # Fig. 2: <phi>, <V_x>, <eps>.
    fig, ax = plt.subplots(1, 3, figsize=(10, 4), sharey=True)
    profile(ax[0], f, "all/phi", zd)
    profile(ax[1], f, "all/vx", zd)
    profile(ax[2], f, "all/strain", zd)
    for a, x in zip(ax, ("<phi>", "<V_x> [m/s]", "<eps>")):
        a.set_xlabel(x)
        levels(a, f, d)
    ax[0].set_ylabel("z/d")
    ax[0].legend(fontsize=7)
    save(fig, "fig02_phi_vx_strain.png")

    # Fig. 3: V_x(z), linear and log.
    fig, ax = plt.subplots(1, 2, figsize=(8, 4), sharey=True)
    for a, log in zip(ax, (False, True)):
        for g in groups:
            profile(a, f, g + "/vx", zd, label=g)
        if log:
            a.set_xscale("log")
        a.set_xlabel("<V_x> [m/s]" + (" (log)" if log else ""))
        levels(a, f, d)
    ax[0].set_ylabel("z/d")
    ax[0].legend(fontsize=7)
    save(fig, "fig03_velocity.png")

    # Fig. 4: phi, V_x/U_lid, P_p, I_v (z from z_c), eta_eff/eta.
    u = scalar(f, "lid_velocity")
    zc = scalar(f, "z_c") / d
    fig, ax = plt.subplots(1, 5, figsize=(14, 4))
    profile(ax[0], f, "all/phi", zd)
    profile(ax[1], f, "all/vx", zd, scale=u if u > 0 else 1.0)
    ax[1].set_xscale("log")
    profile(ax[2], f, "all/confinement", zd)
    profile(ax[3], f, "all/viscous_number", zd - (zc if np.isfinite(zc) else 0.0))
    ax[3].set_xscale("log")
    profile(ax[4], f, "all/effective_viscosity_over_eta", zd)
    ax[4].set_xscale("log")
    for a, x in zip(ax, ("<phi>", "<V_x>/U_lid", "<P_p> [Pa]", "<I_v>", "<eta_eff>/eta")):
        a.set_xlabel(x)
    ax[0].set_ylabel("z/d")
    ax[3].set_ylabel("(z - z_c)/d")
    save(fig, "fig04_rheology.png")

    t = f["maps/time"][:]
    if "maps/concentration_large" in f and len(t) > 1:
        # Fig. 5: C_l(z, t) and <C_l>(z) at the start and at the end.
        fig, ax = plt.subplots(1, 2, figsize=(10, 4), gridspec_kw={"width_ratios": [2, 1]})
        c = f["maps/concentration_large"][:]
        m = ax[0].pcolormesh(t, zd, c.T, shading="nearest", vmin=0, vmax=1, cmap="viridis")
        fig.colorbar(m, ax=ax[0], label="C_l")
        ax[0].set_xlabel("t [s]")
        ax[0].set_ylabel("z/d")
        ax[1].plot(f["profiles/concentration_large_start"][:], zd, "o", ms=3, label="start")
        profile(ax[1], f, "concentration_large_tail", zd, label="end")
        ax[1].set_xlabel("<C_l>")
        ax[1].legend(fontsize=7)
        save(fig, "fig05_concentration.png")

        # Fig. 6: alpha(t) and its fit.
        fig, ax = plt.subplots(figsize=(5, 4))
        ta, alpha = f["segregation/time"][:], f["segregation/alpha"][:]
        ax.plot(ta, alpha, "o", ms=3, label="alpha")
        amp, tau = f["segregation/fit_amplitude"][0], f["segregation/fit_time_constant"][0]
        if np.isfinite(amp) and np.isfinite(tau):
            tt = np.linspace(ta[0], ta[-1], 200)
            ax.plot(tt, amp * (1 - np.exp(-(tt - ta[0]) / tau)), "-",
                    label=f"A = {amp:.3g}, tau = {tau:.3g} s")
        elif "segregation/initial_slope" in f and len(ta) > 1:
            # Not saturating within the window: its initial slope is what the data measure.
            s = f["segregation/initial_slope"][0]
            ax.plot(ta, s * (ta - ta[0]), "-", label=f"initial slope {s:.3g} 1/s (no saturation)")
        ax.set_xlabel("t [s]")
        ax.set_ylabel("alpha")
        ax.legend(fontsize=7)
        save(fig, "fig06_alpha.png")

    if "maps/contact_z_large_over_all" in f and len(t) > 1:
        # Fig. 11: F_cl,z / F_c,z against time at heights z/d 6-8 and 9-10 (where the bed has them).
        ratio = f["maps/contact_z_large_over_all"][:]
        fig, ax = plt.subplots(1, 2, figsize=(10, 4), sharey=True)
        for a, (lo, hi) in zip(ax, ((6, 8), (9, 10))):
            for k in np.nonzero((zd >= lo) & (zd < hi))[0]:
                a.plot(t, ratio[:, k], lw=0.8, label=f"z/d = {zd[k]:.2f}")
            a.set_title(f"z/d from {lo} to {hi}", fontsize=8)
            a.set_xlabel("t [s]")
            a.legend(fontsize=6)
        ax[0].set_ylabel("F_cl,z / F_c,z")
        save(fig, "fig11_contact_z_large.png")

    layers = [n for n in ("creep", "bedload_bottom", "bedload_middle", "bedload_top")
              if "tracked/" + n + "/z" in f]
    if layers:
        # Fig. 7 and 9: tracked large grains, z(t) and N(t).
        fig, ax = plt.subplots(1, 2, figsize=(10, 4))
        tt = f["tracked/time"][:]
        for i, n in enumerate(layers):
            z, nc = f["tracked/" + n + "/z"][:], f["tracked/" + n + "/contacts"][:]
            for c in range(z.shape[1]):
                ax[0].plot(tt, z[:, c] / d, color=f"C{i}", lw=0.8, label=n if c == 0 else None)
                ax[1].plot(tt, nc[:, c], color=f"C{i}", lw=0.8)
        ax[0].set_ylabel("z/d")
        ax[1].set_ylabel("N")
        for a in ax:
            a.set_xlabel("t [s]")
        ax[0].legend(fontsize=7)
        save(fig, "fig07_09_tracked.png")

    angle_layers = [n for n in ("creep", "bedload_bottom", "bedload_middle", "bedload_top")
                    if "contact_angles/" + n in f]
    if angle_layers:
        # Fig. 8: contact-angle roses around large grains by layer.
        th = np.radians(f["contact_angles/angle"][:])
        fig, ax = plt.subplots(1, len(angle_layers), subplot_kw={"projection": "polar"},
                               figsize=(3.2 * len(angle_layers), 3.4))
        for a, n in zip(np.atleast_1d(ax), angle_layers):
            a.bar(th, f["contact_angles/" + n][:], width=th[1] - th[0], alpha=0.7)
            a.set_title(n, fontsize=8)
        save(fig, "fig08_contact_angles.png")

    if species and "profiles/" + species[0] + "/force_fluid_x_over_weight" in f:
        # Fig. 10: fluid and contact force components on each species, over its m g.
        fig, ax = plt.subplots(1, len(species), figsize=(5 * len(species), 4), sharey=True)
        for a, s in zip(np.atleast_1d(ax), species):
            for part, mark in (("fluid", "o"), ("contact", "s")):
                for comp in ("x", "z"):
                    key = f"profiles/{s}/force_{part}_{comp}_over_weight"
                    a.plot(f[key][:], zd, mark + "-", ms=2.5, lw=0.8,
                           mfc="none" if part == "contact" else None,
                           label=f"F_{part},{comp}")
            a.set_xlabel(f"F / (m g), {s}")
            levels(a, f, d)
        np.atleast_1d(ax)[0].set_ylabel("z/d")
        np.atleast_1d(ax)[0].legend(fontsize=7)
        save(fig, "fig10_forces_by_species.png")

        # Fig. 12: <F_fp>/(m_p g) and <F_c>/<F_fp> of all grains, with z_s, z_c, z_f.
        fig, ax = plt.subplots(1, 2, figsize=(8, 4), sharey=True)
        profile(ax[0], f, "all/force_fluid_over_weight", zd)
        ax[1].plot(f["profiles/all/contact_over_fluid"][:], zd, "o-", ms=2.5, lw=0.8)
        ax[0].set_xlabel("<F_fp> / (m_p g)")
        ax[1].set_xlabel("<F_c> / <F_fp>")
        for a in ax:
            levels(a, f, d)
        ax[0].set_ylabel("z/d")
        ax[0].legend(fontsize=7)
        save(fig, "fig12_forces_all.png")

    if len(t) > 1:
        # Fig. 13: Z(z, t) and <Z>(z).
        fig, ax = plt.subplots(1, 2, figsize=(10, 4), gridspec_kw={"width_ratios": [2, 1]})
        zmap = f["maps/coordination/all"][:]
        m = ax[0].pcolormesh(t, zd, zmap.T, shading="nearest", cmap="magma")
        fig.colorbar(m, ax=ax[0], label="Z")
        ax[0].set_xlabel("t [s]")
        ax[0].set_ylabel("z/d")
        for g in groups:
            profile(ax[1], f, g + "/coordination", zd, label=g)
        ax[1].set_xlabel("<Z>")
        ax[1].legend(fontsize=7)
        save(fig, "fig13_coordination.png")

    for p in written:
        print("wrote", p)


if __name__ == "__main__":
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    main(sys.argv[1])
