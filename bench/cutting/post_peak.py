#!/usr/bin/python3
"""The resolved scratch against the confined rock's post-peak strength (docs/cutting.md, "The resolved cut works
against the broken rock's strength"; issue #12).

A biaxial test run on to large strain (ucs scene, loading.post_peak_fraction small, loading.max_axial_strain a few
per cent) records in its summary `residual_axial_stress_Pa`, the mean σ1 over the last 40 % of the strain reached;
a scratch records ε = F_h/d (`specific_energy_Pa`). Each --pair names one rock at one pressure: its biaxial run and
one or more scratch runs (their seeds) on the same rock and pressure. The script prints, per pair, ε (the seeds'
mean), the biaxial peak and residual and the two ratios, and the least-squares k of ε = k σ1_residual through the
origin over the pairs; with --plot, the biaxial curves and ε against the residual.

    /usr/bin/python3 bench/cutting/post_peak.py --pair LABEL=BIAXIAL_DIR:SCRATCH_DIR[,SCRATCH_DIR...] ...
        [--predict LABEL=BIAXIAL_DIR:SCRATCH_DIR[,...] ...] [--fit-min-bhp MPa] [--plot PNG] [--markdown]

--predict names pairs that are not fitted: each is printed with the ε that k predicts from its residual beside the
ε measured, an out-of-sample check of the line.

--fit-min-bhp leaves the pairs at a lower pressure out of k (at 5 MPa the cut carries 2.5–4.3× the biaxial
post-peak, on a 25 × 50 mm and on a 50 × 100 mm specimen alike: the line holds at 15–30 MPa only).
"""
import argparse
import json
import os
import sys
from collections import namedtuple

import h5py
import numpy as np

from table_text import print_table


# One rock at one pressure: its biaxial run, its post-peak and peak σ1 (Pa), the scratches' mean ε (Pa), and whether
# it is fitted or predicted.
Point = namedtuple("Point", "label biaxial residual eps peak fitted predicted")


def summary(run_dir):
    path = os.path.join(run_dir, "summary.json")
    try:
        with open(path) as f:
            s = json.load(f)
    except OSError as e:
        sys.exit(f"{path}: {e.strerror}")
    if s.get("status") != "done":
        sys.exit(f"{path}: the run is not done (status {s.get('status')})")
    return s


def curve(run_dir):
    with h5py.File(os.path.join(run_dir, "results.h5"), "r") as f:
        return f["curve/axial_strain"][:], f["curve/axial_stress_Pa"][:]


def parse_pair(text):
    label, sep, rest = text.partition("=")
    biaxial, sep2, scratches = rest.partition(":")
    if not sep or not sep2 or not scratches:
        sys.exit(f"--pair {text!r}: expected LABEL=BIAXIAL_DIR:SCRATCH_DIR[,SCRATCH_DIR...]")
    return label, biaxial, scratches.split(",")


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--pair", action="append", required=True)
    ap.add_argument("--predict", action="append", default=[])
    ap.add_argument("--fit-min-bhp", type=float, default=0.0, help="MPa: pairs below it are not fitted")
    ap.add_argument("--plot")
    ap.add_argument("--markdown", action="store_true")
    args = ap.parse_args()

    rows, points = [], []
    for label, biaxial, scratches in map(parse_pair, args.pair + args.predict):
        b = summary(biaxial)
        if "residual_axial_stress_Pa" not in b:
            sys.exit(f"{biaxial}: no residual_axial_stress_Pa: run the biaxial test on to large strain "
                     "(loading.post_peak_fraction 0.01, loading.max_axial_strain 0.1)")
        eps = np.array([summary(d)["specific_energy_Pa"] for d in scratches])
        mean = eps.mean()
        spread = f" ({', '.join(f'{e / 1e6:.0f}' for e in eps)})" if len(eps) > 1 else ""
        residual, peak = b["residual_axial_stress_Pa"], b["ucs_Pa"]
        window = f"{100 * b['residual_window_axial_strain_from']:.0f}–{100 * b['residual_window_axial_strain_to']:.0f} %"
        rows.append([label, f"{b['confining_stress_Pa'] / 1e6:.0f}", f"{mean / 1e6:.1f}{spread}", f"{peak / 1e6:.0f}",
                     f"{residual / 1e6:.0f} ({window})", f"{mean / residual:.2f}", f"{mean / peak:.2f}"])
        predicted = len(points) >= len(args.pair)
        fitted = not predicted and b["confining_stress_Pa"] >= args.fit_min_bhp * 1e6
        points.append(Point(label, biaxial, residual, mean, peak, fitted, predicted))
    print_table(["rock", "σ3 = BHP (MPa)", "ε (MPa)", "peak σ1 (MPa)", "residual σ1 (MPa)", "ε / residual",
                 "ε / peak"], rows, args.markdown)
    fitted = [p for p in points if p.fitted]
    if not fitted:
        sys.exit(f"no pair at or above --fit-min-bhp {args.fit_min_bhp} MPa")
    r = np.array([p.residual for p in fitted])
    e = np.array([p.eps for p in fitted])
    k = float(np.dot(e, r) / np.dot(r, r))
    dev = e / (k * r) - 1
    print(f"\nε = k σ1_residual through the origin over the {len(fitted)} pairs at σ3 ≥ {args.fit_min_bhp:g} MPa: "
          f"k = {k:.2f}; ε off the line by {100 * dev.min():+.0f} … {100 * dev.max():+.0f} %")
    for p in points:
        if p.predicted:
            print(f"predicted (not fitted) {p.label}: ε = {k:.2f} × {p.residual / 1e6:.0f} = {k * p.residual / 1e6:.0f} "
                  f"MPa, measured {p.eps / 1e6:.0f} MPa ({100 * (p.eps / (k * p.residual) - 1):+.0f} %)")

    if args.plot:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        fig, (ax1, ax2) = plt.subplots(1, 2, figsize=(11, 4.5))
        for p in points:
            strain, stress = curve(p.biaxial)
            ax1.plot(100 * strain, stress / 1e6, label=p.label)
        ax1.set_xlabel("axial strain (%)")
        ax1.set_ylabel("σ1 (MPa)")
        ax1.set_title("biaxial test run past its peak")
        ax1.legend(fontsize=8)
        ax1.grid(alpha=0.3)
        for p in points:
            ax2.plot(p.residual / 1e6, p.eps / 1e6, "^" if p.predicted else ("o" if p.fitted else "s"),
                     mfc=None if p.fitted else "none")
            ax2.annotate(p.label, (p.residual / 1e6, p.eps / 1e6), fontsize=7, xytext=(4, 2), textcoords="offset points")
            ax2.plot(p.peak / 1e6, p.eps / 1e6, "x", color="grey")
        top = max(max(p.peak for p in points), max(p.eps for p in points)) / 1e6 * 1.1
        x = np.linspace(0, top, 10)
        ax2.plot(x, k * x, "k--", lw=1, label=f"ε = {k:.2f} σ1 (residual), fitted at σ3 ≥ {args.fit_min_bhp:g} MPa")
        ax2.plot([], [], "x", color="grey", label="against the peak σ1 instead")
        ax2.set_xlim(0, top)
        ax2.set_ylim(0, top)
        ax2.set_xlabel("σ1 (MPa): residual (o fitted, □ not, △ predicted); peak (x)")
        ax2.set_ylabel("resolved scratch ε = F_h/d (MPa)")
        ax2.set_title("the resolved cut (d = 8 R_min) against the confined rock")
        ax2.legend(fontsize=8)
        ax2.grid(alpha=0.3)
        fig.tight_layout()
        tmp = args.plot + ".tmp.png"
        fig.savefig(tmp, dpi=110)
        os.replace(tmp, args.plot)
        print(f"plot: {args.plot}")


if __name__ == "__main__":
    main()
