#!/usr/bin/python3
"""Where a threaded DEM step's time goes (issue #17 item 1: 1 -> 2 threads >= 1.85x as the median).

Runs the standard problem (configs/scenes/bench_standard_2d.yaml) on one thread and on two, in
alternation for --rounds rounds, and splits each two-thread run's wall time with the engine's stage
clocks (World::stage_times: the serial stages `neighbours` and `walls`, the parallel `forces` and
`integrate`, and each thread's busy seconds inside the two parallel ones) into

    serial        the stages the calling thread runs alone (neighbour rebuilds, the step's sums, walls)
    ideal         the one-thread run's parallel work split evenly over two threads
    inflation     the extra work the two threads do together over the one thread alone (shared caches,
                  memory bus, the cross-block gathers): (sum of the threads' busy - one thread's busy) / 2
    imbalance     the parallel stages' wall time less the mean of the threads' busy time: the waits at
                  the barrier and the region's end for the slower thread, and the region's start

so that  T2 = serial + ideal + inflation + imbalance  (to the clocks' rounding), and the speed-up's
shortfall from 2x is read off as shares of T2. Then, with --bonded, the bonded specimen
(bench_dem's BM_BondedCompression at 1 and 2 threads, its counters stage_serial_share, stage_wait_share
and thread_busy_s_k over the timed steps) the same way, in shares of its two-thread step.

usage: /usr/bin/python3 bench/dem/thread_scaling.py [--build build] [--rounds 5] [--out runs/thread_scaling] [--bonded]
Uses the OpenMP default wait policy unless OMP_WAIT_POLICY is set (compare_with_lammps.py says why).
"""
import argparse
import json
import os
import statistics
import subprocess
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
SCENE = os.path.join(ROOT, "configs", "scenes", "bench_standard_2d.yaml")


def run(binary, out, threads):
    subprocess.run([binary, "run", SCENE, "--out", out, "--threads", str(threads), "--quiet", "--no-plots"],
                   cwd=ROOT, check=True)
    with open(os.path.join(out, "summary.json")) as f:
        return json.load(f)


def split(one, two):
    """The two-thread run's wall seconds as serial / ideal / inflation / imbalance (and the speed-up)."""
    def stage(s, name):
        return s["stage_{}_seconds".format(name)]
    serial1 = stage(one, "neighbours") + stage(one, "walls")
    parallel1 = stage(one, "forces") + stage(one, "integrate")
    serial2 = stage(two, "neighbours") + stage(two, "walls")
    busy = [two["stage_forces_busy_seconds_thread_{}".format(k)] + two["stage_integrate_busy_seconds_thread_{}".format(k)]
            for k in range(2)]
    parallel2 = stage(two, "forces") + stage(two, "integrate")
    t1, t2 = serial1 + parallel1, serial2 + parallel2
    return {
        "speedup": one["loop_seconds"] / two["loop_seconds"],
        "stage_speedup": t1 / t2,
        "t1": t1, "t2": t2,
        "serial1": serial1, "serial2": serial2,
        "ideal": parallel1 / 2.0,
        "inflation": (sum(busy) - parallel1) / 2.0,
        "imbalance": parallel2 - sum(busy) / 2.0,
        "thread_busy": busy,
        "parallel1_share": parallel1 / t1,
    }


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--build", default=os.path.join(ROOT, "build"))
    ap.add_argument("--rounds", type=int, default=5)
    ap.add_argument("--out", default=os.path.join(ROOT, "runs", "thread_scaling"))
    ap.add_argument("--bonded", action="store_true", help="also the bonded specimen (bench_dem), per round")
    args = ap.parse_args()
    binary = os.path.join(args.build, "drillsim")
    rows = []
    for r in range(args.rounds):
        one = run(binary, os.path.join(args.out, "t1"), 1)
        two = run(binary, os.path.join(args.out, "t2"), 2)
        x = split(one, two)
        x["load"] = os.getloadavg()[0]
        rows.append(x)
        print("round {}: 1 -> 2 threads {:.3f}x (stages {:.3f}x); of T2 = {:.3f} s: serial {:.1%}, ideal {:.1%}, "
              "inflation {:.1%}, imbalance {:.1%}; busy {:.3f} / {:.3f} s; load {:.2f}".format(
                  r + 1, x["speedup"], x["stage_speedup"], x["t2"], x["serial2"] / x["t2"], x["ideal"] / x["t2"],
                  x["inflation"] / x["t2"], x["imbalance"] / x["t2"], x["thread_busy"][0], x["thread_busy"][1],
                  x["load"]), flush=True)
    med = {k: statistics.median(x[k] for x in rows) for k in ("speedup", "t1", "t2", "serial1", "serial2", "ideal",
                                                              "inflation", "imbalance", "parallel1_share")}
    print("median of {} rounds: 1 -> 2 threads {:.3f}x; one thread {:.3f} s ({:.1%} of it in the parallel stages); "
          "two threads {:.3f} s = serial {:.3f} + ideal {:.3f} + inflation {:.3f} + imbalance {:.3f} s".format(
              len(rows), med["speedup"], med["t1"], med["parallel1_share"], med["t2"], med["serial2"], med["ideal"],
              med["inflation"], med["imbalance"]))
    # What the speed-up would be with each loss taken away alone (the others kept): the serial stages split
    # over two threads too, no inflation, no imbalance.
    saved = {"serial part (run on two threads too)": med["serial2"] - med["serial1"] / 2.0,
             "inflation": med["inflation"], "imbalance": med["imbalance"]}
    for name, seconds in saved.items():
        print("  without the {}: {:.3f}x".format(name, med["t1"] / (med["t2"] - seconds)))
    if args.bonded:
        bonded(args)
    return 0


def bonded(args):
    """The bonded specimen's 1 -> 2 threads, its serial and waiting shares and the threads' busy seconds."""
    rows = []
    for r in range(args.rounds):
        out = subprocess.run([os.path.join(args.build, "bench", "bench_dem"), "--benchmark_filter=BM_BondedCompression/",
                              "--benchmark_min_time=2", "--benchmark_format=json"], cwd=ROOT, check=True,
                             capture_output=True, text=True).stdout
        b = {x["name"].split("/")[1]: x for x in json.loads(out)["benchmarks"]}
        one, two = b["1"], b["2"]
        x = {"speedup": two["particle_steps_per_s"] / one["particle_steps_per_s"],
             "serial": two["stage_serial_share"], "wait": two["stage_wait_share"],
             "busy": (two["thread_busy_s_0"], two["thread_busy_s_1"]), "load": os.getloadavg()[0]}
        rows.append(x)
        print("bonded round {}: 1 -> 2 threads {:.3f}x; of the two-thread step: serial {:.1%}, waiting for the slower "
              "thread {:.1%}; busy {:.3f} / {:.3f} s; load {:.2f}".format(r + 1, x["speedup"], x["serial"], x["wait"],
                                                                         x["busy"][0], x["busy"][1], x["load"]),
              flush=True)
    print("bonded, median of {} rounds: 1 -> 2 threads {:.3f}x, serial {:.1%}, waiting {:.1%}".format(
        len(rows), statistics.median(x["speedup"] for x in rows), statistics.median(x["serial"] for x in rows),
        statistics.median(x["wait"] for x in rows)))


if __name__ == "__main__":
    sys.exit(main())
