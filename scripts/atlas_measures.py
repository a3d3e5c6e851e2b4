"""The atlas's measures of a run's bed against a reference run (scripts/atlas_report.py).

Each quantity's change is one number with an error bar (docs/atlas.md, "How a change is
measured"):
  profiles phi(z), V_x(z), <Z>(z): RMS over the bins below z_s,ref + 2 d of q - q_ref, over the
    reference's largest |q| there; error bar: the RMS of sqrt(e^2 + e_ref^2) of the same bins
    (e the block-averaged error bars of `bedshear analyze`), over the same scale; a bin with a
    value or an error bar missing in either run (no grain there, or too few snapshots with one
    to estimate an error) is left out;
  z_s, z_c: |z - z_ref| / z_ref (heights above the floor), error sqrt(e^2 + e_ref^2) / z_ref;
  alpha(t): RMS of alpha - alpha_ref on the reference's times (alpha is 0 to 1, so absolute),
    error sqrt(s^2 + s_ref^2), s the RMS scatter of each series about its least-squares line.
"""
import glob
import math

import h5py
import numpy as np

from gci import gci, representative_size  # noqa: F401  (the report's GCI of the mesh axis)

QUANTITIES = ("phi", "vx", "z_s", "z_c", "coordination", "alpha")
LABELS = {"phi": "φ(z)", "vx": "V_x(z)", "z_s": "z_s", "z_c": "z_c",
          "coordination": "⟨Z⟩(z)", "alpha": "α(t)"}
PROFILES = ("phi", "vx", "coordination")
GCI_SCALARS = (("z_s", "z_s (m)"), ("z_c", "z_c (m)"), ("phi_sat", "φ_sat"),
               ("surface_velocity", "surface velocity (m/s)"))
BED_MARGIN = 2.0  # grain diameters above the reference's z_s that the profiles' change covers
METHOD = ("How a change is measured: φ, V_x, ⟨Z⟩ — the RMS over the bins from the floor to "
          f"z_s,ref + {BED_MARGIN:g} d of the difference of the profiles, over the reference's "
          "largest value there (%), error bar the RMS of the two runs' combined block errors on "
          "the same scale (bins without a value or an error bar in either run left out); z_s, "
          "z_c — |Δz| / z_ref (heights above the floor, %), error bar the "
          "combined block errors; α(t) — the RMS difference on the reference's snapshot times (α "
          "in its own units, 0 to 1), error bar the two series' combined scatter about their "
          "least-squares lines. Max liquid speed in the bed: the largest cell-centre liquid speed "
          "below z_s over the window's snapshots (the divided kernel's jets show here); ⟨F_c⟩/(m "
          "g): the mean contact force over a grain's weight in the bins below z_s.")


def read_analysis(path):
    with h5py.File(path, "r") as f:
        p = f["profiles/all"]
        d = {"z": f["profiles/z"][()], "z_over_d": f["profiles/z_over_d"][()]}
        for q in PROFILES:
            d[q] = p[q][()]
            d[f"{q}_error"] = p[f"{q}_error"][()]
        fc = p["force_contact_over_weight"][()]
        s = f["scalars"]
        d["scalars"] = {k: float(s[k][0]) for k in s if not k.endswith("_error")}
        d["errors"] = {k[: -len("_error")]: float(s[k][0]) for k in s if k.endswith("_error")}
        d["alpha_t"] = f["segregation/time"][()]
        d["alpha"] = f["segregation/alpha"][()]
    d["z_s"], d["d"] = d["scalars"]["z_s"], d["scalars"]["d"]
    d["t_from"] = float(d["alpha_t"][0])
    bed = (d["z"] < d["z_s"]) & np.isfinite(fc)
    d["fc_over_weight"] = float(np.mean(fc[bed])) if bed.any() else math.nan
    return d


def liquid_speed_in_bed(snapshots, t_from, z_s):
    """The largest liquid speed at a cell centre below z_s over the snapshots from t_from."""
    top = 0.0
    for path in sorted(glob.glob(f"{snapshots}/*.h5")):
        with h5py.File(path, "r") as f:
            if float(f.attrs["time"]) < t_from - 1e-12 or "fluid" not in f:
                continue
            g = f["fluid"]
            nx, ny, nz = (int(g.attrs[a]) for a in ("nx", "ny", "nz"))
            u = g["velocity"][()].reshape(nz, ny, nx, 3)
            z = g["grid/z"][()]
            below = 0.5 * (z[1:] + z[:-1]) < z_s
            if below.any():
                top = max(top, float(np.linalg.norm(u[below], axis=-1).max()))
    return top


def _rms(x):
    return float(np.sqrt(np.mean(np.square(x)))) if len(x) else math.nan


def _scatter(t, a):
    """RMS residual of a about its least-squares line in t."""
    if len(t) < 3:
        return 0.0
    coef = np.polyfit(t, a, 1)
    return _rms(a - np.polyval(coef, t))


def differences(run, ref):
    """{quantity: (change, error bar)} of run against ref, as in the module's docstring."""
    out = {}
    bed = ref["z"] < ref["z_s"] + BED_MARGIN * ref["d"]
    for q in PROFILES:
        n = min(len(run[q]), len(ref[q]))
        # A bin above the bed that a grain visits in a snapshot or two has a value but no error
        # bar: left out, as an empty bin is, rather than making the whole change unknown.
        mask = (bed[:n] & np.isfinite(run[q][:n]) & np.isfinite(ref[q][:n]) &
                np.isfinite(run[f"{q}_error"][:n]) & np.isfinite(ref[f"{q}_error"][:n]))
        scale = float(np.max(np.abs(ref[q][:n][mask]))) if mask.any() else math.nan
        diff = run[q][:n][mask] - ref[q][:n][mask]
        err = np.hypot(run[f"{q}_error"][:n][mask], ref[f"{q}_error"][:n][mask])
        out[q] = (_rms(diff) / scale, _rms(err) / scale)
    for q in ("z_s", "z_c"):
        v, r = run["scalars"][q], ref["scalars"][q]
        e = math.hypot(run["errors"].get(q, math.nan), ref["errors"].get(q, math.nan))
        out[q] = (abs(v - r) / abs(r), e / abs(r))
    a = np.interp(ref["alpha_t"], run["alpha_t"], run["alpha"])
    out["alpha"] = (_rms(a - ref["alpha"]),
                    math.hypot(_scatter(run["alpha_t"], run["alpha"]),
                               _scatter(ref["alpha_t"], ref["alpha"])))
    return out


def noise_floor(noise, q):
    """The null variant's change of quantity q (`noise`: its differences), 0 without one."""
    return noise[q][0] if noise and math.isfinite(noise[q][0]) else 0.0


def within(diff, fraction, noise=None):
    """Every change at most fraction (alpha: fraction in its own units), within its error bar or
    at most the null variant's change of the same quantity (not told apart from the runs'
    noise); NaN is not within."""
    return all(diff[q][0] <= max(fraction, diff[q][1], noise_floor(noise, q)) for q in QUANTITIES)
