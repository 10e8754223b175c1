#!/usr/bin/python3
"""Figures of a UCS / biaxial run: ucs_curve.png (stress-strain, E window marked) and
ucs_specimen.png (the failed specimen: disks, intact bonds faint, cracks coloured by mode).
usage: ucs.py OUTDIR"""
import json
import os
import sys

import matplotlib
matplotlib.use("Agg")
import h5py
import matplotlib.pyplot as plt
import numpy as np
from matplotlib.collections import LineCollection, PatchCollection
from matplotlib.patches import Circle

TENSILE, SHEAR = "#d62728", "#1f77b4"


def curve(out, f, summary):
    c = f["curve"]
    ea, el, sa = c["axial_strain"][:], c["lateral_strain"][:], c["axial_stress_Pa"][:] / 1e6
    ct, cs = c["cracks_tensile"][:], c["cracks_shear"][:]
    E, nu, ucs = f.attrs["youngs_modulus_Pa"], f.attrs["poisson_ratio"], f.attrs["ucs_Pa"] / 1e6
    e50 = f.attrs["strain_at_half_peak"]
    fig, (ax, axc) = plt.subplots(1, 2, figsize=(12, 4.8), gridspec_kw={"width_ratios": [3, 2]})
    ax.plot(ea * 1e3, sa, color="k", lw=1.8, label="axial stress vs axial strain")
    ax.plot(-el * 1e3, sa, color="0.55", lw=1.2, ls="--", label="axial stress vs lateral strain")
    ax.plot([0, e50 * 1e3], [0, 0.5 * ucs], color="tab:orange", lw=2.5, alpha=0.8,
            label=f"secant to half peak: E = {E/1e9:.1f} GPa, ν = {nu:.3f}")
    ax.axhline(0.5 * ucs, color="tab:orange", lw=0.8, ls=":")
    ax.plot([f.attrs["strain_at_peak"] * 1e3], [ucs], "o", color="tab:red", label=f"peak: UCS = {ucs:.1f} MPa")
    ax.set_xlabel("strain (‰)  — axial shortening positive, lateral expansion to the left")
    ax.set_ylabel("axial stress (MPa)")
    conf = summary.get("confining_stress_Pa", 0.0)
    title = "UCS test" if conf == 0 else f"biaxial test, σ₃ = {conf/1e6:.3g} MPa"
    ax.set_title(f"{title} — R_min {summary.get('radius_min_m', 0)*1e3:.2g} mm, "
                 f"{summary.get('particles', '?')} grains, platens {summary.get('platen_speed_m_per_s', 0)} m/s")
    ax.grid(alpha=0.3)
    ax.legend(loc="lower right", fontsize=8.5)
    axc.plot(ea * 1e3, ct, color=TENSILE, lw=1.8, label="tensile cracks")
    axc.plot(ea * 1e3, cs, color=SHEAR, lw=1.8, label="shear cracks")
    axc.set_xlabel("axial strain (‰)")
    axc.set_ylabel("broken bonds")
    axc.set_title("cracking")
    axc.grid(alpha=0.3)
    axc.legend(loc="upper left")
    fig.tight_layout()
    fig.savefig(os.path.join(out, "ucs_curve.png"), dpi=130)
    plt.close(fig)


def specimen(out, f, summary):
    g = f["end"]
    x, y, r = g["x_m"][:] * 1e3, g["y_m"][:] * 1e3, g["radius_m"][:] * 1e3
    ba, bb = g["bond_a"][:], g["bond_b"][:]
    cr = f["cracks"]
    cx, cy, mode = cr["x_m"][:] * 1e3, cr["y_m"][:] * 1e3, cr["mode"][:]
    fig, ax = plt.subplots(figsize=(6.2, 10))
    disks = PatchCollection([Circle((a, b), c) for a, b, c in zip(x, y, r)], facecolor="#e8dcc4",
                            edgecolor="#8c7b5e", linewidths=0.4)
    ax.add_collection(disks)
    if len(ba):
        segs = np.stack([np.column_stack([x[ba], y[ba]]), np.column_stack([x[bb], y[bb]])], axis=1)
        ax.add_collection(LineCollection(segs, colors="#6b8e23", linewidths=0.5, alpha=0.6))
    size = 28.0
    t = mode == 1
    ax.scatter(cx[t], cy[t], s=size, c=TENSILE, marker="o", linewidths=0, label=f"tensile crack ({t.sum()})", zorder=3)
    ax.scatter(cx[~t], cy[~t], s=size * 1.4, c=SHEAR, marker="D", linewidths=0, label=f"shear crack ({(~t).sum()})",
               zorder=3)
    ax.set_aspect("equal")
    pad = 2 * float(np.max(r))
    ax.set_xlim(x.min() - pad, x.max() + pad)
    ax.set_ylim(y.min() - pad, y.max() + pad)
    ax.set_xlabel("x (mm)")
    ax.set_ylabel("y (mm)")
    ax.set_title(f"failed specimen at axial strain {f['curve']['axial_strain'][-1]*1e3:.2f} ‰\n"
                 f"UCS {f.attrs['ucs_Pa']/1e6:.1f} MPa; green: intact bonds")
    ax.legend(loc="upper center", bbox_to_anchor=(0.5, -0.06), ncol=2, frameon=False)
    fig.tight_layout()
    fig.savefig(os.path.join(out, "ucs_specimen.png"), dpi=130)
    plt.close(fig)


def main(out):
    summary = {}
    p = os.path.join(out, "summary.json")
    if os.path.exists(p):
        with open(p) as fh:
            summary = json.load(fh)
    with h5py.File(os.path.join(out, "results.h5"), "r") as f:
        curve(out, f, summary)
        specimen(out, f, summary)


if __name__ == "__main__":
    main(sys.argv[1])
