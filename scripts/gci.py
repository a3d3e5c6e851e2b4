"""Grid Convergence Index after Roache, in the procedure of Celik et al. (2008), J. Fluids Eng.
130, 078001, for the atlas page (scripts/atlas_report.py); the same procedure as the C++ one of
the verification cases (core/analysis/Gci.hpp), with the same statuses and options:
  eps21 = phi2 - phi1, eps32 = phi3 - phi2, s = sign(eps32 / eps21),
  p = |ln|eps32/eps21| + ln((r21^p - s)/(r32^p - s))| / ln r21   (fixed-point iteration),
  phi_ext = (r21^p phi1 - phi2)/(r21^p - 1),  GCI_fine = Fs |(phi1 - phi2)/phi1| / (r21^p - 1).
tests/workflow/test_gci.py checks it on Celik's worked example.
"""
import math

SAFETY_FACTOR = 1.25
MIN_ORDER = 0.5  # an apparent order below this is taken as "not converging"


def representative_size(measure, cells, dim=3):
    """(measure / cells)^(1/dim): the representative cell size of a mesh."""
    return (measure / cells) ** (1.0 / dim)


def gci(h, phi, max_iterations=200, tolerance=1e-12):
    """h: cell sizes fine to coarse (h1 < h2 < h3); phi: the matching solutions. Returns a dict:
    status (monotone, oscillatory, not converging, exact), p, phi_ext, e_a21, gci_fine,
    message (why there is no GCI)."""
    out = {"status": "not converging", "p": 0.0, "phi_ext": 0.0, "e_a21": 0.0, "gci_fine": 0.0,
           "message": ""}
    r21, r32 = h[1] / h[0], h[2] / h[1]
    e21, e32 = phi[1] - phi[0], phi[2] - phi[1]
    scale = max(abs(phi[0]), abs(phi[1]), abs(phi[2]), 1e-300)
    if abs(e21) <= 1e-13 * scale and abs(e32) <= 1e-13 * scale:
        out.update(status="exact", phi_ext=phi[0], message="solutions agree to round-off")
        return out
    ratio = e21 / e32 if e32 != 0 else math.inf  # 0 < ratio < 1 for monotone convergence
    if e32 == 0 or ratio >= 1 or not math.isfinite(ratio):
        out["message"] = (f"differences do not shrink with the mesh (eps21/eps32 = {ratio:.3g}): "
                          "no converged value, so no GCI")
        return out
    s = 1.0 if ratio > 0 else -1.0
    p = abs(math.log(abs(e32 / e21))) / math.log(r21)  # first guess: q = 0
    for _ in range(max_iterations):
        q = math.log((r21**p - s) / (r32**p - s))
        nxt = abs(math.log(abs(e32 / e21)) + q) / math.log(r21)
        done = abs(nxt - p) < tolerance * max(1.0, p)
        p = nxt
        if done:
            break
    rp = r21**p
    out.update(p=p, phi_ext=(rp * phi[0] - phi[1]) / (rp - 1),
               e_a21=abs((phi[0] - phi[1]) / phi[0]))
    out["gci_fine"] = SAFETY_FACTOR * out["e_a21"] / (rp - 1)
    if p < MIN_ORDER:
        out.update(status="not converging",
                   message=f"apparent order {p:.3g} is below {MIN_ORDER}: no GCI")
        return out
    out["status"] = "monotone" if s > 0 else "oscillatory"
    return out
