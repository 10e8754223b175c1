#!/usr/bin/env python3
"""Plots of a scratch sweep: the intrinsic specific energy eps = F_h/(w d) against the depth of cut d
(log-log, standard-error bars, the ductile plateau and the transition depth marked, a d^(-1/2) guide
from the transition on) and the drag ratio zeta = F_v/F_h against d (log x). Failed cases are marked x.
usage: scratch.py RUN_DIR   (reads RUN_DIR/results.h5 and summary.json; writes RUN_DIR/scratch_sweep.png)"""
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
        s = json.load(f)
    with h5py.File(os.path.join(run_dir, "results.h5"), "r") as h:
        d = h["/cases/depth_m"][()] * 1e3
        e = h["/cases/specific_energy_Pa"][()] / 1e6
        es = h["/cases/specific_energy_stderr_Pa"][()] / 1e6
        z = h["/cases/drag_ratio"][()]
    ok = np.isfinite(e)
    fig, (a0, a1) = plt.subplots(1, 2, figsize=(10, 4.2))
    a0.errorbar(d[ok], e[ok], yerr=es[ok], marker="o", ms=5, capsize=3, lw=1, label="DEM scratch")
    a1.plot(d[ok], z[ok], "o-", ms=5, lw=1)
    for ax in (a0, a1):
        if (~ok).any():
            ax.plot(d[~ok], np.full((~ok).sum(), np.nan), "x")
        ax.set_xscale("log")
        ax.set_xlabel("depth of cut d (mm)")
        ax.grid(True, which="both", alpha=0.3)
    eps_d = s.get("ductile_specific_energy_Pa")
    d_t = s.get("transition_depth_m")
    if eps_d:
        a0.axhline(eps_d / 1e6, color="grey", ls="--", lw=1, label="ductile plateau {:.0f} MPa".format(eps_d / 1e6))
    if eps_d and d_t:
        a0.axvline(d_t * 1e3, color="tab:red", ls=":", lw=1, label="transition {:.2g} mm".format(d_t * 1e3))
        dd = np.geomspace(d_t * 1e3, d[ok].max(), 20)
        a0.plot(dd, 0.75 * eps_d / 1e6 * (dd / (d_t * 1e3)) ** -0.5, color="tab:red", lw=0.8, alpha=0.6,
                label="d^(-1/2)")
    dmin = s.get("analysis_min_depth_m")
    if dmin:
        for ax in (a0, a1):
            ax.axvspan(d.min() / 1.2, dmin * 1e3, color="grey", alpha=0.12, lw=0,
                       label="not analysed (d < {:g} mm)".format(dmin * 1e3))
    a0.set_yscale("log")
    a0.set_ylabel("specific energy eps = F_h/(w d) (MPa)")
    a0.legend(fontsize=7)
    zd = s.get("ductile_drag_ratio")
    if zd:
        a1.axhline(zd, color="grey", ls="--", lw=1, label="ductile {:.2f}".format(zd))
        a1.legend(fontsize=8)
    a1.set_ylabel("drag ratio zeta = F_v/F_h")
    r = s.get("radius_min_m")
    fig.suptitle("scratch sweep (R_min {} mm){}".format(
        "{:g}".format(r * 1e3) if r else "?", "" if d_t else ": no transition in the sweep"))
    fig.tight_layout()
    out = os.path.join(run_dir, "scratch_sweep.png")
    fig.savefig(out + ".tmp.png", dpi=110)
    os.replace(out + ".tmp.png", out)


if __name__ == "__main__":
    main(sys.argv[1])
