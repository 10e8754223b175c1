#!/usr/bin/env python3
"""Plots of a surrogate table's slices: mean cut depth and mean horizontal force against force per unit
width, one panel per BHP, one line per speed, with standard-error bars; failed points are marked.
usage: table.py RUN_DIR   (reads summary.json's table_file; writes RUN_DIR/table_slices.png)"""
import json
import os
import sys

import h5py
import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402


def main(run_dir):
    with open(os.path.join(run_dir, "summary.json")) as f:
        table_file = json.load(f)["table_file"]
    with h5py.File(table_file, "r") as h:
        F = h["/axes/force_N_per_m"][()]
        V = h["/axes/speed_m_per_s"][()]
        P = h["/axes/bhp_Pa"][()] if "/axes/bhp_Pa" in h else np.array([0.0])
        shape = (len(F), len(V), len(P))
        d = h["/mean_cut_depth_m"][()].reshape(shape)
        ds = h["/mean_cut_depth_std_m"][()].reshape(shape)
        hf = h["/mean_horizontal_force_N_per_m"][()].reshape(shape)
        hs = h["/mean_horizontal_force_std_N_per_m"][()].reshape(shape)
    fig, axes = plt.subplots(2, len(P), figsize=(3.6 * len(P) + 1, 7), squeeze=False, sharex=True)
    colours = plt.cm.viridis(np.linspace(0, 0.85, len(V)))
    for k, p in enumerate(P):
        for j, v in enumerate(V):
            ok = np.isfinite(d[:, j, k])
            lab = "V = {:g} m/s".format(v)
            axes[0, k].errorbar(F[ok] / 1e6, d[ok, j, k] * 1e3, yerr=ds[ok, j, k] * 1e3, marker="o", ms=4,
                                capsize=3, color=colours[j], label=lab)
            axes[1, k].errorbar(F[ok] / 1e6, hf[ok, j, k] / 1e6, yerr=hs[ok, j, k] / 1e6, marker="o", ms=4,
                                capsize=3, color=colours[j], label=lab)
            bad = ~ok
            if bad.any():
                for r in (0, 1):
                    axes[r, k].plot(F[bad] / 1e6, np.zeros(bad.sum()), "x", color=colours[j], ms=8)
        axes[0, k].set_title("BHP {:g} MPa".format(p / 1e6))
        axes[1, k].set_xlabel("force per unit width F (MN/m)")
        for r in (0, 1):
            axes[r, k].grid(True, alpha=0.3)
    axes[0, 0].set_ylabel("mean cut depth (mm)")
    axes[1, 0].set_ylabel("mean horizontal force (MN/m)")
    axes[0, -1].legend(fontsize=8)
    fig.suptitle("{} (x on the axis: failed case)".format(os.path.basename(table_file)))
    fig.tight_layout()
    out = os.path.join(run_dir, "table_slices.png")
    fig.savefig(out + ".tmp.png", dpi=110)
    os.replace(out + ".tmp.png", out)


if __name__ == "__main__":
    main(sys.argv[1])
