#!/usr/bin/python3
"""The coupling row of docs/fidelity.md: per-cutter forces through the table against through the DEM.

    /usr/bin/python3 bench/fidelity/coupling_check.py [--out runs/fidelity/coupling] [--threads 2]
    /usr/bin/python3 bench/fidelity/coupling_check.py --from RUN_DIR[=label] ...   # draw finished runs only

Runs configs/scenes/drill_dem_check_scratch.yaml (the quickstart's drill run with three cutters sent to the DEM
as scratches held to the table's depth along the run; about 6 minutes on 2 threads) unless --from names finished
runs, then draws docs/img/fidelity_coupling.png: for each cutter, the DEM's mean thrust against the force the string
applied and its mean F_h against the table's, as relative errors with the DEM's standard error. The table of
docs/fidelity.md, "Coupling", is these summaries' `dem_check_cutterN_*` keys.
"""
import argparse
import json
import os
import re
import subprocess

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.normpath(os.path.join(HERE, "..", ".."))
SCENE = "configs/scenes/drill_dem_check_scratch.yaml"


def rows(summary):
    out = []
    for n in sorted({int(m.group(1)) for m in (re.match(r"dem_check_cutter(\d+)_", k) for k in summary) if m}):
        p = "dem_check_cutter{}_".format(n)
        g = lambda k: summary.get(p + k)  # noqa: E731
        if g("control") != "depth":
            continue
        out.append(dict(cutter=n, speed=g("mean_speed_m_per_s"),
                        thrust=g("thrust_dem_minus_applied_fraction"),
                        thrust_se=g("thrust_dem_stderr_N_per_m") / g("mean_force_N_per_m"),
                        fh=g("horizontal_force_dem_minus_quasi_static_fraction"),
                        fh_se=g("horizontal_force_dem_stderr_N_per_m") / g("horizontal_force_quasi_static_N_per_m")))
    return out


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--out", default="runs/fidelity/coupling")
    ap.add_argument("--threads", type=int, default=2)
    ap.add_argument("--from", dest="runs", action="append", default=[], help="a finished run folder[=label]")
    a = ap.parse_args()
    runs = [r.split("=", 1) if "=" in r else (r, os.path.basename(r.rstrip("/"))) for r in a.runs]
    if not runs:
        subprocess.run([os.path.join(ROOT, "build", "drillsim"), "run", SCENE, "--out", a.out, "--no-plots",
                        "--threads", str(a.threads)], cwd=ROOT, check=True)
        runs = [(os.path.join(ROOT, a.out), "shipped table")]
    fig, axes = plt.subplots(1, 2, figsize=(8.5, 3.4), sharey=True)
    width = 0.8 / len(runs)
    for j, (d, label) in enumerate(runs):
        with open(os.path.join(d, "summary.json")) as f:
            rs = rows(json.load(f))
        xs = [i + (j - (len(runs) - 1) / 2) * width for i in range(len(rs))]
        for ax, key, title in ((axes[0], "thrust", "DEM thrust vs the applied force"),
                               (axes[1], "fh", "DEM F_h vs the table's")):
            ax.bar(xs, [100 * r[key] for r in rs], width, yerr=[100 * r[key + "_se"] for r in rs], capsize=3,
                   label=label, alpha=0.85)
            ax.set_title(title, fontsize=9)
            ax.set_xticks(range(len(rs)))
            ax.set_xticklabels(["cutter {}\n{:.2f} m/s".format(r["cutter"], r["speed"]) for r in rs], fontsize=8)
            ax.axhline(0, color="k", lw=0.8)
            ax.grid(True, axis="y", alpha=0.3)
    axes[0].set_ylabel("error, % (± the DEM's s.e.)", fontsize=8)
    axes[1].legend(fontsize=7)
    fig.suptitle("quickstart cutters through the DEM (scratch held to the table's depth) against the table", fontsize=9)
    fig.tight_layout()
    path = os.path.join(ROOT, "docs", "img", "fidelity_coupling.png")
    fig.savefig(path, dpi=110)
    print("wrote", os.path.relpath(path, ROOT))


if __name__ == "__main__":
    main()
