#!/usr/bin/env python3
"""The loose pile ahead of a 2D scratch at pressure (docs/fidelity.md, "Simulated time"; decision 107):
runs the 3 mm frame-invariant scratch at 30 MPa over 320 mm of cut on a 400 mm specimen with the loose
debris kept, flushed (`loading.debris: above_surface`) and capped at the 3D side-flow height
(`loading.debris: side_flow`, decision 115), prints F_h and the thrust averaged over 40 mm
windows of cut and over the first 20/40/80/160/320 mm, and draws the kept run's snapshots after 80 and
320 mm side by side (docs/img/scratch3mm_30MPa_pile_growth.png).

    /usr/bin/python3 bench/cutting/pile_growth.py            # the three runs (about 6 + 5 + 5 min on one core), then the figures
    /usr/bin/python3 bench/cutting/pile_growth.py --rules side_flow   # run only that rule, read the others' runs
    /usr/bin/python3 bench/cutting/pile_growth.py --no-run   # the figures from runs already in runs/pile_growth/
"""
import argparse
import os
import subprocess
import sys

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.normpath(os.path.join(HERE, "..", ".."))
SCENE = "configs/scenes/scratch_carthage_3mm.yaml"
SETS = ["numerics.damping=relative", "loading.pressure=30 MPa", "loading.depth=3 mm", "specimen.length=400 mm",
        "stop.duration=0.16 s", "output.snapshot_times=[0, 0.04, 0.08, 0.16]"]
SPEED = 2.0  # m/s, the scene's


def run(binary, out, debris):
    cmd = [binary, "run", SCENE, "--out", out, "--quiet", "--no-plots", "--threads", "1"]
    for s in SETS + ["loading.debris=" + debris]:
        cmd += ["--set", s]
    subprocess.run(cmd, cwd=ROOT, check=True, env=dict(os.environ, OMP_WAIT_POLICY="passive"))


def windows(out):
    d = np.genfromtxt(os.path.join(ROOT, out, "timeseries.csv"), delimiter=",", names=True)
    t, fh = d["time_s"], d["force_horizontal_N_per_m"]
    thrust = d["force_vertical_N_per_m"] + d["pressure_force_on_cutter_y_N_per_m"]
    rows = []
    for a in np.arange(0.0, 0.16, 0.02):
        m = (t >= a) & (t < a + 0.02)
        rows.append((a * SPEED * 1e3, (a + 0.02) * SPEED * 1e3, fh[m].mean() / 1e3, thrust[m].mean() / 1e3))
    firsts = []
    for length_mm in (20, 40, 80, 160, 320):
        m = t < length_mm / 1e3 / SPEED
        firsts.append((length_mm, fh[m].mean() / 1e3, thrust[m].mean() / 1e3))
    return rows, firsts


def figure(binary, out):
    subprocess.run([binary, "plot", out], cwd=ROOT, check=True, stdout=subprocess.DEVNULL)
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.image as mpimg
    import matplotlib.pyplot as plt
    fig, axs = plt.subplots(1, 2, figsize=(12, 4.4))
    for ax, name, title in zip(axs, ["cut_snapshot_001.png", "cut_snapshot_003.png"],
                               ["after 80 mm of cut (40 ms)", "after 320 mm of cut (160 ms)"]):
        ax.imshow(mpimg.imread(os.path.join(ROOT, out, name)))
        ax.axis("off")
        ax.set_title(title, fontsize=10)
    fig.suptitle("3 mm scratch at 30 MPa, R_min 1 mm, relative damping: the loose pile ahead of the cutter grows "
                 "with the cut", fontsize=10)
    fig.tight_layout()
    path = os.path.join(ROOT, "docs", "img", "scratch3mm_30MPa_pile_growth.png")
    fig.savefig(path, dpi=90)
    print("wrote", os.path.relpath(path, ROOT))


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--no-run", action="store_true", help="use the runs already in --out")
    ap.add_argument("--out", default="runs/pile_growth")
    ap.add_argument("--binary", default=os.path.join(ROOT, "build", "drillsim"))
    ap.add_argument("--rules", default="keep,above_surface,side_flow", help="the debris rules to run (comma-separated)")
    args = ap.parse_args()
    outs = {r: os.path.join(args.out, r) for r in ("keep", "above_surface", "side_flow")}
    if not args.no_run:
        for rule in args.rules.split(","):
            run(args.binary, outs[rule], rule)
    for rule, out in outs.items():
        if not os.path.exists(os.path.join(ROOT, out, "timeseries.csv")):
            print("debris {}: no run in {}".format(rule, out))
            continue
        rows, firsts = windows(out)
        print("debris {}: F_h / thrust (kN/m) per 40 mm of cut".format(rule))
        for a, b, f, th in rows:
            print("  {:4.0f}-{:4.0f} mm  {:6.0f} / {:6.0f}".format(a, b, f, th))
        print("  over the first " + ", ".join("{} mm {:.0f} / {:.0f}".format(*x) for x in firsts))
    figure(args.binary, outs["keep"])
    return 0


if __name__ == "__main__":
    sys.exit(main())
