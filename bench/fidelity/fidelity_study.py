#!/usr/bin/env python3
"""The fidelity study: for each reference case, run one knob over its range and report the figure of
interest, its error against the finest setting (or an exact value), and the cost.

    /usr/bin/python3 bench/fidelity/fidelity_study.py [--only NAME] [--quick] [--out runs/fidelity]

Each study is a scene, a knob (a --set key), the values to try (cheapest first, finest last), and the
summary figures to compare. Results: docs/fidelity_results.md (a table per study) and
docs/img/fidelity_<study>.png (error against cost). The studies themselves are listed in studies.py.
"""
import argparse
import json
import math
import os
import subprocess
import sys
import time

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.normpath(os.path.join(HERE, "..", ".."))
sys.path.insert(0, HERE)
from studies import STUDIES  # noqa: E402


def run_case(binary, scene, sets, out_dir):
    cmd = [binary, "run", scene, "--out", out_dir, "--quiet", "--no-plots"]
    for s in sets:
        cmd += ["--set", s]
    t0 = time.time()
    proc = subprocess.run(cmd, cwd=ROOT, capture_output=True, text=True)
    wall = time.time() - t0
    summary = {}
    path = os.path.join(ROOT, out_dir, "summary.json")
    if os.path.exists(path):
        with open(path) as f:
            summary = json.load(f)
    return proc.returncode, wall, summary, proc.stderr.strip().splitlines()[-1:] if proc.returncode else []


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--only", help="run only the study with this name")
    ap.add_argument("--quick", action="store_true", help="skip the dearest value of each knob (the finest then "
                    "becomes the reference)")
    ap.add_argument("--out", default="runs/fidelity")
    ap.add_argument("--binary", default=os.path.join(ROOT, "build", "drillsim"))
    args = ap.parse_args()

    report = ["# Fidelity study results", "",
              "Made by `/usr/bin/python3 bench/fidelity/fidelity_study.py` on {} ({} cores). Error is relative to "
              "the finest setting (or to the exact value where one is stated). Cost is wall seconds of the "
              "whole run.".format(os.uname().nodename, os.cpu_count()), ""]
    os.makedirs(os.path.join(ROOT, "docs", "img"), exist_ok=True)
    for study in STUDIES:
        if args.only and study["name"] != args.only:
            continue
        values = study["values"][:-1] if args.quick and len(study["values"]) > 2 else study["values"]
        rows = []
        for v in values:
            sets = list(study.get("fixed", [])) + ["{}={}".format(study["knob"], v)]
            out = os.path.join(args.out, study["name"], str(v).replace(" ", "_").replace("/", "_"))
            rc, wall, summary, err = run_case(args.binary, study["scene"], sets, out)
            figs = {k: summary.get(k) for k in study["figures"]}
            rows.append({"value": v, "rc": rc, "wall": summary.get("wall_seconds", wall), "figs": figs, "err": err})
            print("{:>24} {:>14}: rc={} wall={:.2f}s {}".format(study["name"], str(v), rc, rows[-1]["wall"], figs),
                  flush=True)
        ref = rows[-1]["figs"]
        exact = study.get("exact", {})
        report += ["## {} — {}".format(study["name"], study["title"]), "",
                   "Scene `{}`, knob `{}`.".format(study["scene"], study["knob"]), ""]
        header = "| {} | wall s | ".format(study["knob"]) + " | ".join(
            "{} (error)".format(f) for f in study["figures"]) + " |"
        report += [header, "|" + " --- |" * (2 + len(study["figures"]))]
        fig, ax = plt.subplots(figsize=(6, 4))
        for f in study["figures"]:
            xs, ys = [], []
            for r in rows:
                val = r["figs"].get(f)
                target = exact.get(f, ref.get(f))
                if val is None or target in (None, 0) or r["rc"] != 0:
                    continue
                e = abs(val - target) / abs(target)
                if r is rows[-1] and f not in exact:
                    continue
                xs.append(r["wall"])
                ys.append(max(e, 1e-6))
            if xs:
                ax.loglog(xs, ys, "o-", label=f)
        for r in rows:
            cells = []
            for f in study["figures"]:
                val = r["figs"].get(f)
                target = exact.get(f, ref.get(f))
                if r["rc"] != 0:
                    cells.append("failed: " + " ".join(r["err"]))
                elif val is None:
                    cells.append("—")
                elif target in (None, 0):
                    cells.append("{:.4g}".format(val))
                else:
                    cells.append("{:.4g} ({:+.1%})".format(val, (val - target) / abs(target)))
            report.append("| {} | {:.2f} | {} |".format(r["value"], r["wall"], " | ".join(cells)))
        report.append("")
        ax.set_xlabel("cost (wall s)")
        ax.set_ylabel("relative error")
        ax.set_title(study["title"])
        ax.grid(True, which="both", alpha=0.3)
        ax.legend(fontsize=8)
        fig.tight_layout()
        png = os.path.join("docs", "img", "fidelity_{}.png".format(study["name"]))
        fig.savefig(os.path.join(ROOT, png), dpi=110)
        plt.close(fig)
        report += ["![{}]({})".format(study["name"], os.path.relpath(png, "docs")), ""]
    with open(os.path.join(ROOT, "docs", "fidelity_results.md.tmp"), "w") as f:
        f.write("\n".join(report) + "\n")
    os.replace(os.path.join(ROOT, "docs", "fidelity_results.md.tmp"), os.path.join(ROOT, "docs", "fidelity_results.md"))
    print("wrote docs/fidelity_results.md")


if __name__ == "__main__":
    main()
