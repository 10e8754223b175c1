#!/usr/bin/python3
"""Grain-size convergence of the reference cut: the steady cut depth and forces of
configs/scenes/cut_carthage.yaml (1 MN/m, 2 m/s, BHP 0, 300 x 50 mm, 0.125 s) for several R_min and
specimen seeds (each seed is another packing and another draw of bond strengths).

    /usr/bin/python3 bench/cutting/grain_size_study.py [--radii 1.4,1.0,0.7] [--seeds 1,2,3]
        [--extra 0.5:2] [--jobs 2] [--out runs/grain_size] [--set KEY=VALUE --name NAME]

Runs go to OUT/r<R_min mm>_s<seed>/ and are skipped when their summary.json exists (a killed study
resumes where it stopped). Runs are started dearest first, `--jobs` at a time, one thread each.
Writes docs/data/cut_grain_size.json, docs/img/cut_grain_size.png and prints a markdown table.
"""
import argparse
import concurrent.futures
import json
import math
import os
import statistics
import subprocess
import sys
import time

import h5py
import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
SCENE = os.path.join(ROOT, "configs/scenes/cut_carthage.yaml")


def energy_shares(out):
    """Where the cutter's work went (fractions of the input at the end of the run): local damping,
    friction, broken bonds (results.h5 series)."""
    with h5py.File(os.path.join(out, "results.h5"), "r") as f:
        e = {k: float(f["series/energy_" + k + "_J_per_m"][-1]) for k in ("input", "damping", "friction", "bonds")}
    return {k + "_share": e[k] / e["input"] for k in ("damping", "friction", "bonds")}


def run_one(binary, out_root, r_mm, seed, extra_sets):
    out = os.path.join(out_root, f"r{r_mm:g}_s{seed}")
    summary = os.path.join(out, "summary.json")
    if os.path.exists(summary):  # done before (a failed cut writes its summary too, with the reason)
        sm = json.load(open(summary))
        if str(sm.get("stop_reason", "")).startswith("failed"):
            return r_mm, seed, None, 0.0, sm["stop_reason"]
        return r_mm, seed, sm, 0.0, "reused"
    cmd = [binary, "run", SCENE, "--out", out, "--threads", "1", "--quiet", "--no-plots",
           "--set", f"specimen.radius_min={r_mm:g} mm", "--set", f"specimen.seed={seed}",
           "--set", "output.snapshot_times=[0.125 s]"]
    for kv in extra_sets:
        cmd += ["--set", kv]
    t0 = time.time()
    p = subprocess.run(cmd, cwd=ROOT, capture_output=True, text=True)
    wall = time.time() - t0
    if p.returncode != 0 or not os.path.exists(summary):
        return r_mm, seed, None, wall, (p.stderr.strip().splitlines() or ["failed"])[-1]
    sm = json.load(open(summary))
    if str(sm.get("stop_reason", "")).startswith("failed"):
        return r_mm, seed, None, wall, sm["stop_reason"]
    return r_mm, seed, sm, wall, "ran"


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--radii", default="1.4,1.0,0.7", help="R_min values, mm")
    ap.add_argument("--seeds", default="1,2,3")
    ap.add_argument("--extra", default="", help="more single runs, R:seed[,R:seed...] (e.g. 0.5:1,0.5:2)")
    ap.add_argument("--jobs", type=int, default=2)
    ap.add_argument("--out", default=os.path.join(ROOT, "runs/grain_size"))
    ap.add_argument("--binary", default=os.path.join(ROOT, "build/drillsim"))
    ap.add_argument("--set", action="append", default=[], dest="sets",
                    help="a further --set for every run (e.g. numerics.local_damping=0.1); give --name too")
    ap.add_argument("--name", default="cut_grain_size", help="docs/img/NAME.png, docs/data/NAME.json")
    a = ap.parse_args()
    cases = [(float(r), int(s)) for r in a.radii.split(",") for s in a.seeds.split(",")]
    if a.extra:
        cases += [(float(e.split(":")[0]), int(e.split(":")[1])) for e in a.extra.split(",")]
    cases.sort(key=lambda c: (c[0], c[1]))  # finest (dearest) first
    os.makedirs(a.out, exist_ok=True)
    results = []
    with concurrent.futures.ThreadPoolExecutor(max_workers=a.jobs) as pool:
        futures = [pool.submit(run_one, a.binary, a.out, r, s, a.sets) for r, s in cases]
        for f in concurrent.futures.as_completed(futures):
            r_mm, seed, sm, wall, how = f.result()
            depth = f"{1e3 * sm['mean_cut_depth_m']:.2f} mm" if sm else "-"
            print(f"R_min {r_mm:g} mm seed {seed}: {how} ({wall:.0f} s) depth {depth}", flush=True)
            shares = energy_shares(os.path.join(a.out, f"r{r_mm:g}_s{seed}")) if sm else {}
            results.append({"radius_min_mm": r_mm, "seed": seed, "status": how, "wall_s": wall,
                            "summary": sm, **shares})
    results.sort(key=lambda x: (-x["radius_min_mm"], x["seed"]))
    ok = [x for x in results if x["summary"]]

    keys = [("mean_cut_depth_m", 1e3, "mean depth, mm"), ("mean_horizontal_force_N_per_m", 1e-6, "F_h, MN/m"),
            ("mse_Pa", 1e-6, "MSE, MPa")]
    print("\n| R_min, mm | seed | grains | depth, mm (± s.e.) | F_h, MN/m | MSE, MPa | steady from, ms | "
          "work to damping / friction / bonds | wall, s |")
    print("| --- | --- | --- | --- | --- | --- | --- | --- | --- |")
    for x in ok:
        s = x["summary"]
        print(f"| {x['radius_min_mm']:g} | {x['seed']} | {s['particles']} | {1e3 * s['mean_cut_depth_m']:.1f} "
              f"(± {1e3 * s['mean_cut_depth_stderr_m']:.1f}) | {1e-6 * s['mean_horizontal_force_N_per_m']:.2f} | "
              f"{1e-6 * s['mse_Pa']:.0f} | {1e3 * s['steady_state_start_s']:.0f} | "
              f"{x['damping_share']:.0%} / {x['friction_share']:.0%} / {x['bonds_share']:.1%} | "
              f"{s.get('wall_seconds', x['wall_s']):.0f} |")
    by_r = {}
    for x in ok:
        by_r.setdefault(x["radius_min_mm"], []).append(x["summary"])
    stats = []
    print("\n| R_min, mm | seeds | depth mean ± sd, mm | F_h mean ± sd, MN/m | MSE mean ± sd, MPa |")
    print("| --- | --- | --- | --- | --- |")
    for r in sorted(by_r, reverse=True):
        row = {"radius_min_mm": r, "seeds": len(by_r[r])}
        cells = []
        for k, scale, _ in keys:
            v = [scale * s[k] for s in by_r[r]]
            m, sd = statistics.mean(v), (statistics.stdev(v) if len(v) > 1 else float("nan"))
            row[k + "_mean"], row[k + "_sd"] = m / scale, sd / scale
            cells.append(f"{m:.2f} ± {sd:.2f}" if k != "mse_Pa" else f"{m:.0f} ± {sd:.0f}")
        stats.append(row)
        print(f"| {r:g} | {len(by_r[r])} | " + " | ".join(cells) + " |")

    failed = [x for x in results if not x["summary"]]
    for x in failed:
        print(f"failed: R_min {x['radius_min_mm']:g} mm, seed {x['seed']}: {x['status']}")
    data = os.path.join(ROOT, f"docs/data/{a.name}.json")
    with open(data + ".tmp", "w") as f:
        json.dump({"sets": a.sets, "runs": results, "by_radius": stats}, f, indent=1)
    os.replace(data + ".tmp", data)
    print(f"\nwrote {data}")
    if not ok:
        sys.exit("every run failed: no plot")
    fig, axes = plt.subplots(1, 3, figsize=(13, 4))
    for ax, (k, scale, label) in zip(axes, keys):
        for x in ok:
            ax.plot(x["radius_min_mm"], scale * x["summary"][k], "o", color="0.6", ms=5)
        rs = [st["radius_min_mm"] for st in stats]
        ax.errorbar(rs, [scale * st[k + "_mean"] for st in stats],
                    yerr=[0 if math.isnan(st[k + "_sd"]) else scale * st[k + "_sd"] for st in stats],
                    fmt="s-", color="C0", capsize=4, label="mean ± sd over seeds")
        ax.set_xlabel("R_min, mm (grain radii R_min to 1.66 R_min)")
        ax.set_ylabel(label)
        ax.set_xlim(0, max(rs) * 1.1)
        ax.set_ylim(bottom=0)
        ax.grid(alpha=0.3)
    axes[0].legend()
    fig.suptitle("Reference cut (1 MN/m, 2 m/s, BHP 0, 13 mm cutter" + "".join(", " + kv for kv in a.sets) +
                 "): steady depth, F_h and MSE against grain size; grey: single seeds")
    fig.tight_layout()
    img = os.path.join(ROOT, f"docs/img/{a.name}.png")
    tmp = img + ".tmp.png"
    fig.savefig(tmp, dpi=110)
    os.replace(tmp, img)
    print(f"wrote {img}")
    if failed:
        sys.exit(f"{len(failed)} runs failed")


if __name__ == "__main__":
    main()
