#!/usr/bin/python3
"""The scratch forces of a table split into a part that grows with the depth of cut and a part that does not
(docs/cutting.md, "Debris in the fluid"; issue #12).

A sharp cutter's forces grow in proportion to the depth of cut d: F_h = ε w d, F_v = ζ ε w d (Detournay &
Defourny 1992; Richard et al. 2012), w = 1 m in 2D. What does not vanish as d → 0 is carried by something other
than the cut itself: in the Detournay–Defourny model, a wear flat's frictional contact. Fitting, per (speed, BHP)
column of a scratch table,

    F_h(d) = ε_c d + F_h0,    F_v(d) = σ_c d + F_v0     (weighted by the scratches' standard errors)

gives the cutting part's slopes ε_c, σ_c (σ_c/ε_c the cutting part's drag ratio) and the intercepts F_h0, F_v0; the
intercepts over the BHP, F_0/p, are lengths: the height of a face over which the fluid's pressure would carry them.

    /usr/bin/python3 bench/cutting/force_decomposition.py LABEL=TABLE.h5 [LABEL=TABLE.h5 ...] [--speed V] [--bhp P]
        [--plot PNG [--ucs MPa]] [--markdown]
"""
import argparse
import sys

import h5py
import numpy as np

from table_text import print_table


def read_scratches(path):
    with h5py.File(path, "r") as f:
        if "scratch" not in f:
            sys.exit(f"{path}: no /scratch group: not a table made from scratches")
        s = f["scratch"]
        return dict(depth=s["depth_m"][:], speed=f["axes/speed_m_per_s"][:], bhp=f["axes/bhp_Pa"][:],
                    fh=s["mean_horizontal_force_N_per_m"][:], fh_se=s["mean_horizontal_force_std_N_per_m"][:],
                    fv=s["mean_thrust_N_per_m"][:], fv_se=s["mean_thrust_std_N_per_m"][:])


def line_fit(d, f, se):
    """Weighted least squares f = a d + b; returns a, b and their standard errors (scaled by the fit's scatter
    when it exceeds the given errors)."""
    w = 1.0 / np.maximum(se, 0.05 * np.abs(f) + 1.0) ** 2
    A = np.vstack([d, np.ones_like(d)]).T
    W = np.diag(w)
    cov = np.linalg.inv(A.T @ W @ A)
    a, b = cov @ A.T @ W @ f
    dof = max(1, len(d) - 2)
    chi2 = float(np.sum(w * (f - (a * d + b)) ** 2)) / dof
    cov = cov * max(1.0, chi2)
    return a, b, np.sqrt(cov[0, 0]), np.sqrt(cov[1, 1])


def decompose(label, t):
    rows = []
    for j, v in enumerate(t["speed"]):
        for k, p in enumerate(t["bhp"]):
            fh, fv = t["fh"][:, j, k], t["fv"][:, j, k]
            if not (np.all(np.isfinite(fh)) and np.all(np.isfinite(fv))):
                continue
            eh, h0, eh_se, h0_se = line_fit(t["depth"], fh, t["fh_se"][:, j, k])
            ev, v0, ev_se, v0_se = line_fit(t["depth"], fv, t["fv_se"][:, j, k])
            rows.append(dict(label=label, speed=v, bhp=p, eps=eh, eps_se=eh_se, fh0=h0, fh0_se=h0_se, sig=ev,
                             sig_se=ev_se, fv0=v0, fv0_se=v0_se, depth=t["depth"], fh=fh, fv=fv,
                             fh_se=t["fh_se"][:, j, k], fv_se=t["fv_se"][:, j, k]))
    return rows


def print_rows(rows, markdown):
    head = ["table", "V (m/s)", "BHP (MPa)", "ε_c (MPa)", "F_h0 (kN/m)", "σ_c (MPa)", "F_v0 (kN/m)",
            "F_h0/p (mm)", "F_h0 share at 1.5 mm"]
    out = []
    for r in rows:
        share = r["fh0"] / (r["eps"] * 1.5e-3 + r["fh0"])
        out.append([r["label"], f"{r['speed']:g}", f"{r['bhp'] / 1e6:g}", f"{r['eps'] / 1e6:.0f} ± {r['eps_se'] / 1e6:.0f}",
                    f"{r['fh0'] / 1e3:.0f} ± {r['fh0_se'] / 1e3:.0f}", f"{r['sig'] / 1e6:.0f} ± {r['sig_se'] / 1e6:.0f}",
                    f"{r['fv0'] / 1e3:.0f} ± {r['fv0_se'] / 1e3:.0f}",
                    f"{r['fh0'] / r['bhp'] * 1e3:.1f}" if r["bhp"] > 0 else "—", f"{share:.2f}"])
    print_table(head, out, markdown)


def plot(rows, png, ucs=None):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, axes = plt.subplots(1, 2, figsize=(11, 4.2))
    colours = plt.rcParams["axes.prop_cycle"].by_key()["color"]
    for i, r in enumerate(rows):
        c = colours[i % len(colours)]
        name = f"{r['label']}, {r['speed']:g} m/s, {r['bhp'] / 1e6:g} MPa"
        dd = np.linspace(0, r["depth"].max() * 1.05, 20)
        for ax, f, se, a, b in ((axes[0], r["fh"], r["fh_se"], r["eps"], r["fh0"]),
                                (axes[1], r["fv"], r["fv_se"], r["sig"], r["fv0"])):
            ax.errorbar(r["depth"] * 1e3, f / 1e3, yerr=se / 1e3, fmt="o", color=c, capsize=3, label=name)
            ax.plot(dd * 1e3, (a * dd + b) / 1e3, "-", color=c, lw=1)
    if ucs:  # the published shallow-cut law for a sharp cutter: F_h = ε w d with ε about the UCS
        dd = np.linspace(0, max(r["depth"].max() for r in rows) * 1.05, 2)
        axes[0].plot(dd * 1e3, ucs * 1e6 * dd / 1e3, "k--", lw=1, label=f"F_h = UCS·d (UCS {ucs:g} MPa)")
    for ax, what in ((axes[0], "horizontal force F_h"), (axes[1], "thrust F_v")):
        ax.set_xlabel("depth of cut (mm)")
        ax.set_ylabel(what + " (kN/m)")
        ax.set_xlim(left=0)
        ax.set_ylim(bottom=0)
        ax.grid(alpha=0.3)
    axes[0].legend(fontsize=7)
    fig.suptitle("Scratch forces against depth: the lines are F = slope·d + intercept (the intercept does not cut)")
    fig.tight_layout()
    fig.savefig(png, dpi=130)
    print(f"wrote {png}")


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("tables", nargs="+", help="LABEL=TABLE.h5")
    ap.add_argument("--plot", help="draw the forces and fits to this PNG")
    ap.add_argument("--markdown", action="store_true")
    ap.add_argument("--bhp", type=float, help="only this BHP column (MPa)")
    ap.add_argument("--speed", type=float, help="only this speed column (m/s)")
    ap.add_argument("--ucs", type=float, help="draw F_h = UCS·d for this UCS (MPa)")
    a = ap.parse_args()
    rows = []
    for spec in a.tables:
        label, _, path = spec.partition("=")
        if not path:
            label, path = spec, spec
        rows += decompose(label, read_scratches(path))
    if a.bhp is not None:
        rows = [r for r in rows if abs(r["bhp"] / 1e6 - a.bhp) < 1e-6]
    if a.speed is not None:
        rows = [r for r in rows if abs(r["speed"] - a.speed) < 1e-9]
    print_rows(rows, a.markdown)
    if a.plot:
        plot(rows, a.plot, a.ucs)


if __name__ == "__main__":
    main()
