#!/usr/bin/python3
"""The scratch response of tables made at several grain sizes, against the depth of cut in grains, d/R_min
(docs/cutting.md, "Depth of cut and grain size are one variable"; issue #12 item 7, decision 123).

A bonded-particle rock with fixed micro-parameters has no length of its own but its grains' (docs/length_scale.md:
its strengths do not depend on R_min, its toughness grows as sqrt(R_min)). A scratch of depth d on grains of R_min
then gives intrinsic stresses

    eps = F_h / d,    sigma = F_v / d     (w = 1 m in 2D)

that depend on d and R_min only through x = d / R_min, apart from the lengths the scene fixes in metres (the
cutter's face and chamfer, the side-flow cap, the specimen and the cut length). Plotting eps and sigma against x for
tables made at several R_min shows whether they fall on one curve (the grain size and the depth of cut are then one
variable, and convergence in R_min at a fixed depth is the curve's flattening at large x), and from which x the two
finest agree.

    /usr/bin/python3 bench/cutting/depth_over_grain.py TABLE.h5 [TABLE.h5 ...] [--bhp P] [--speed V ...]
        [--plot PNG [--ucs MPa] [--mark X=TEXT ...]] [--markdown] [--richardson]

Each table's R_min is read from its recipe ("rmin"). --richardson also extrapolates the two coarsest tables to
R_min -> 0 at first order (f0 = f2 + (f2 - f1) R2 / (R1 - R2) at each shared depth) and compares the line's value at
every finer table's R_min with what that table measured.
"""
import argparse
import re
import sys

import h5py
import numpy as np

from table_text import print_table


def read_table(path):
    with h5py.File(path, "r") as f:
        if "scratch" not in f:
            sys.exit(f"{path}: no /scratch group: not a table made from scratches")
        recipe = f.attrs["recipe"]
        recipe = recipe.decode() if isinstance(recipe, bytes) else str(recipe)
        m = re.search(r"\brmin ([0-9.eE+-]+)", recipe)
        if not m:
            sys.exit(f"{path}: its recipe names no grain size (rmin)")
        s = f["scratch"]
        return dict(path=path, rmin=float(m.group(1)), depth=s["depth_m"][:], speed=f["axes/speed_m_per_s"][:],
                    bhp=f["axes/bhp_Pa"][:], fh=s["mean_horizontal_force_N_per_m"][:],
                    fh_se=s["mean_horizontal_force_std_N_per_m"][:], fv=s["mean_thrust_N_per_m"][:],
                    fv_se=s["mean_thrust_std_N_per_m"][:])


def column(t, speed, bhp):
    """The table's scratches at (speed, bhp), or None when it has no such column."""
    j = np.flatnonzero(np.isclose(t["speed"], speed, rtol=1e-9))
    k = np.flatnonzero(np.isclose(t["bhp"], bhp, rtol=1e-9))
    if len(j) == 0 or len(k) == 0:
        return None
    j, k = j[0], k[0]
    return dict(depth=t["depth"], fh=t["fh"][:, j, k], fh_se=t["fh_se"][:, j, k], fv=t["fv"][:, j, k],
                fv_se=t["fv_se"][:, j, k])


def rows_of(tables, speeds, bhp):
    rows = []
    for t in tables:
        for v in speeds:
            c = column(t, v, bhp)
            if c is None:
                continue
            for i, d in enumerate(c["depth"]):
                if not (np.isfinite(c["fh"][i]) and np.isfinite(c["fv"][i])):
                    continue
                rows.append(dict(rmin=t["rmin"], speed=v, depth=d, x=d / t["rmin"], eps=c["fh"][i] / d,
                                 eps_se=c["fh_se"][i] / d, sig=c["fv"][i] / d, sig_se=c["fv_se"][i] / d))
    return sorted(rows, key=lambda r: (r["speed"], r["x"]))


def print_rows(rows, markdown):
    head = ["V (m/s)", "d/R_min", "R_min (mm)", "d (mm)", "ε = F_h/d (MPa)", "σ = F_v/d (MPa)", "ζ = F_v/F_h"]
    print_table(head, [[f"{r['speed']:g}", f"{r['x']:.2f}", f"{r['rmin'] * 1e3:g}", f"{r['depth'] * 1e3:g}",
                        f"{r['eps'] / 1e6:.0f} ± {r['eps_se'] / 1e6:.0f}",
                        f"{r['sig'] / 1e6:.0f} ± {r['sig_se'] / 1e6:.0f}", f"{r['sig'] / r['eps']:.2f}"]
                       for r in rows], markdown)


def richardson(tables, speeds, bhp, markdown):
    """First order in R_min from the two coarsest tables, checked against every finer one."""
    ts = sorted(tables, key=lambda t: -t["rmin"])
    if len(ts) < 3:
        print("(--richardson needs three tables: two to extrapolate, one to check)")
        return
    a, b = ts[0], ts[1]
    head = ["V (m/s)", "d (mm)", "force", f"R_min {a['rmin'] * 1e3:g} / {b['rmin'] * 1e3:g} mm (kN/m)",
            "R_min → 0, first order", "predicted at", "measured", "(pred − meas)/se"]
    out = []
    for v in speeds:
        ca, cb = column(a, v, bhp), column(b, v, bhp)
        if ca is None or cb is None:
            continue
        for t in ts[2:]:
            ct = column(t, v, bhp)
            if ct is None:
                continue
            for i, d in enumerate(ct["depth"]):
                ia = np.flatnonzero(np.isclose(ca["depth"], d))
                ib = np.flatnonzero(np.isclose(cb["depth"], d))
                if len(ia) == 0 or len(ib) == 0:
                    continue
                ia, ib = ia[0], ib[0]
                for name in ("fv", "fh"):
                    f1, f2 = ca[name][ia], cb[name][ib]
                    s1, s2 = ca[name + "_se"][ia], cb[name + "_se"][ib]
                    slope = (f2 - f1) / (b["rmin"] - a["rmin"])
                    f0 = f2 - slope * b["rmin"]
                    pred = f2 + slope * (t["rmin"] - b["rmin"])
                    w = (t["rmin"] - a["rmin"]) / (b["rmin"] - a["rmin"])  # pred = (1 - w) f1 + w f2
                    pred_se = np.hypot((1 - w) * s1, w * s2)
                    meas, meas_se = ct[name][i], ct[name + "_se"][i]
                    z = (pred - meas) / np.hypot(pred_se, meas_se)
                    cells = [f"{v:g}", f"{d * 1e3:g}", "thrust" if name == "fv" else "F_h",
                             f"{f1 / 1e3:.0f} / {f2 / 1e3:.0f}", f"{f0 / 1e3:.0f}",
                             f"{t['rmin'] * 1e3:g} mm: {pred / 1e3:.0f} ± {pred_se / 1e3:.0f}",
                             f"{meas / 1e3:.0f} ± {meas_se / 1e3:.0f}", f"{z:+.1f}"]
                    out.append(cells)
    print_table(head, out, markdown)


def plot(rows, path, bhp, ucs=None, marks=()):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, axes = plt.subplots(1, 2, figsize=(11, 4.4), sharex=True)
    v_min = min(r["speed"] for r in rows)
    markers = {}
    for r in rows:
        markers.setdefault(r["rmin"], "osD^v<>"[len(markers) % 7])
    for ax, key, label in ((axes[0], "eps", "ε = F_h / d (MPa)"), (axes[1], "sig", "σ = F_v / d (MPa)")):
        for (rmin, v) in sorted({(r["rmin"], r["speed"]) for r in rows}, key=lambda p: (p[1], -p[0])):
            sel = [r for r in rows if r["rmin"] == rmin and r["speed"] == v]
            x = [r["x"] for r in sel]
            y = [r[key] / 1e6 for r in sel]
            e = [r[key + "_se"] / 1e6 for r in sel]
            slowest = v == v_min  # the slowest speed solid and filled, the others dotted and open
            ax.errorbar(x, y, yerr=e, marker=markers[rmin], capsize=3, linestyle="-" if slowest else ":",
                        color="C0" if slowest else "C3", mfc=None if slowest else "none",
                        label=f"R_min {rmin * 1e3:g} mm, {v:g} m/s")
        if ucs and key == "eps":
            ax.axhline(ucs, color="k", linestyle="--", linewidth=1, label=f"the model rock's UCS ({ucs:g} MPa)")
        for x, text in marks:
            ax.axvline(x, color="0.4", linestyle=":", linewidth=1)
            ax.annotate(text, (x, 0.02), xycoords=("data", "axes fraction"), rotation=90, fontsize=8, color="0.3",
                        ha="right", va="bottom")
        ax.set_xscale("log")
        ax.set_xlabel("depth of cut in grains, d / R_min")
        ax.set_ylabel(label)
        ax.set_ylim(bottom=0)
        ax.grid(True, which="both", alpha=0.3)
    axes[0].legend(fontsize=8)
    sizes = len({r["rmin"] for r in rows})
    fig.suptitle(f"Scratches at {bhp / 1e6:g} MPa on {sizes} grain sizes against the depth of cut in grains, d / R_min")
    fig.tight_layout()
    fig.savefig(path, dpi=120)
    print(f"wrote {path}")


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("tables", nargs="+")
    ap.add_argument("--bhp", type=float, default=30.0, help="MPa (default 30)")
    ap.add_argument("--speed", type=float, action="append", help="m/s (default: every speed of the first table)")
    ap.add_argument("--plot")
    ap.add_argument("--ucs", type=float, help="MPa: draw the model rock's UCS on the ε panel")
    ap.add_argument("--mark", action="append", default=[], metavar="X=TEXT",
                    help="a vertical line at d/R_min = X labelled TEXT (repeatable)")
    ap.add_argument("--markdown", action="store_true")
    ap.add_argument("--richardson", action="store_true")
    a = ap.parse_args()
    tables = [read_table(p) for p in a.tables]
    speeds = a.speed or list(tables[0]["speed"])
    bhp = a.bhp * 1e6
    rows = rows_of(tables, speeds, bhp)
    if not rows:
        sys.exit(f"no scratch at {a.bhp:g} MPa and speeds {speeds} in these tables")
    print_rows(rows, a.markdown)
    if a.richardson:
        print()
        richardson(tables, speeds, bhp, a.markdown)
    if a.plot:
        marks = [(float(m.split("=", 1)[0]), m.split("=", 1)[1] if "=" in m else "") for m in a.mark]
        plot(rows, a.plot, bhp, a.ucs, marks)


if __name__ == "__main__":
    main()
