#!/usr/bin/python3
"""The DEM speed figures of issue #2, timed beside LAMMPS in the same run.

This machine is a shared virtual machine whose speed drifts by up to 1.5x within an hour (the
benchmark README says so, and docs/benchmarks.md shows it), so a figure alone says little: each
round times LAMMPS on the standard problem, then drillsim on the standard problem and on the
bonded specimen, one thread and two, back to back, and reports every rate with its ratio to the
LAMMPS rate of the same round. The targets are quoted both as they stand and scaled by the
LAMMPS rate of the round to the 1.2e7 particle-steps/s the README measured for LAMMPS on this
machine. The 1 -> 2 thread speed-ups are set beside what two independent one-thread copies of
the standard scene reach together in the same round: the most two cores of the machine give then.

usage: /usr/bin/python3 bench/dem/compare_with_lammps.py [--build build] [--rounds 3]
                                                          [--out bench_results/dem_speed.json]
Runs with the OpenMP default wait policy (threads spin briefly at a barrier, then sleep): on free
cores it is the fastest (standard scene, 2 threads: 5.9e7 default, 5.4e7 active, 4.0e7 passive,
where each barrier waits for a sleeping thread to be woken); the test suite sets passive because
it runs two tests at once on two cores.
Needs a Release build (drillsim, bench_dem) and, for the LAMMPS column, Debian's `lammps`
(`apt-get install -y lammps`); without it the LAMMPS column is left out.
"""
import argparse
import gzip
import json
import os
import re
import shutil
import statistics
import subprocess
import sys
import tempfile
import time

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
LAMMPS_README_RATE = 1.2e7  # particle-steps/s, one core, /work/shared/bench/dem_standard_2d/README.md
TARGETS = {"standard_1t": 2.5e7, "bonded_1t": 1.5e7}
SCALING_TARGET = 1.8


def lammps_rate(workdir, steps):
    """LAMMPS gran/hooke/history on the standard problem, one thread: particle-steps/s."""
    log = os.path.join(workdir, "bench.log")
    subprocess.run(["lmp", "-in", "bench.in", "-var", "nsteps", str(steps), "-log", log, "-screen", "none"],
                   cwd=workdir, check=True, env=dict(os.environ, OMP_NUM_THREADS="1"))
    text = open(log).read()
    m = re.search(r"Loop time of ([0-9.eE+-]+) on 1 procs for (\d+) steps with (\d+) atoms", text)
    if not m:
        sys.exit(f"{log}: no 'Loop time' line")
    return int(m.group(3)) * int(m.group(2)) / float(m.group(1))


def prepare_lammps(workdir):
    with gzip.open(os.path.join(ROOT, "bench/data/settled_xyr.txt.gz"), "rt") as src, \
            open(os.path.join(workdir, "settled_xyr.txt"), "w") as dst:
        dst.write(src.read())
    for name in ("bench.in", "common.in"):
        shutil.copy(os.path.join(ROOT, "bench/dem/lammps", name), workdir)
    subprocess.run([sys.executable, os.path.join(ROOT, "bench/dem/lammps/xyr2lmp.py"), "settled_xyr.txt",
                    "settled.data"], cwd=workdir, check=True)


def drillsim_standard_rate(build, workdir, threads):
    out = os.path.join(workdir, f"standard_{threads}t")
    subprocess.run([os.path.join(build, "drillsim"), "run", os.path.join(ROOT, "configs/scenes/bench_standard_2d.yaml"),
                    "--threads", str(threads), "--out", out], check=True, stdout=subprocess.DEVNULL,
                   stderr=subprocess.DEVNULL)
    s = json.load(open(os.path.join(out, "summary.json")))
    return s["particle_steps_per_second"], s.get("peak_rss_bytes_per_particle")


def two_copies_capacity(build, workdir, alone_rate):
    """What two cores of this machine deliver right now: two independent one-thread copies of the
    standard scene run at once, their summed rate over the one-copy rate (2.0 on two free cores;
    less when the virtual machine's second core is shared with other guests, or memory is)."""
    procs, outs = [], []
    for c in range(2):
        out = os.path.join(workdir, f"copy_{c}")
        outs.append(out)
        procs.append(subprocess.Popen([os.path.join(build, "drillsim"), "run",
                                       os.path.join(ROOT, "configs/scenes/bench_standard_2d.yaml"), "--threads", "1",
                                       "--out", out], stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL))
    for p in procs:
        if p.wait() != 0:
            sys.exit("drillsim run failed in the two-copy run")
    total = sum(json.load(open(os.path.join(o, "summary.json")))["particle_steps_per_second"] for o in outs)
    return total / alone_rate


def bonded_rates(build):
    """Google Benchmark BM_BondedCompression/1 and /2 (median of 3 repetitions of >= 2 s each)."""
    r = subprocess.run([os.path.join(build, "bench/bench_dem"), "--benchmark_filter=BondedCompression",
                        "--benchmark_min_time=2", "--benchmark_repetitions=3", "--benchmark_format=json"],
                       check=True, capture_output=True, text=True)
    data = json.loads(r.stdout)
    out = {}
    for b in data["benchmarks"]:
        if b.get("aggregate_name") != "median":
            continue
        threads = int(b["run_name"].split("/")[1])
        out[threads] = (b["particle_steps_per_s"], b.get("peak_rss_bytes_per_particle"), b.get("bytes_per_particle"))
    return out


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--build", default=os.path.join(ROOT, "build"))
    ap.add_argument("--rounds", type=int, default=3)
    ap.add_argument("--lammps-steps", type=int, default=10000)
    ap.add_argument("--out", default=os.path.join(ROOT, "bench_results/dem_speed.json"))
    a = ap.parse_args()
    have_lammps = shutil.which("lmp") is not None
    if not have_lammps:
        print("lmp not found (apt-get install -y lammps): the LAMMPS column is left out", file=sys.stderr)
    rounds = []
    with tempfile.TemporaryDirectory() as work:
        if have_lammps:
            prepare_lammps(work)
        for k in range(a.rounds):
            t0 = time.time()
            r = {"round": k + 1, "load_average_1min": os.getloadavg()[0]}
            if have_lammps:
                r["lammps_1t"] = lammps_rate(work, a.lammps_steps)
            r["standard_1t"], r["standard_peak_rss_B_per_particle"] = drillsim_standard_rate(a.build, work, 1)
            r["standard_2t"], _ = drillsim_standard_rate(a.build, work, 2)
            r["two_copies_capacity"] = two_copies_capacity(a.build, work, r["standard_1t"])
            b = bonded_rates(a.build)
            r["bonded_1t"], r["bonded_peak_rss_B_per_particle"], r["bonded_engine_B_per_particle"] = b[1]
            r["bonded_2t"] = b[2][0]
            r["seconds"] = time.time() - t0
            rounds.append(r)
            line = ", ".join(f"{key} {val:.3g}" for key, val in r.items() if isinstance(val, float))
            print(f"round {k + 1}: {line}", flush=True)

    def med(key):
        return statistics.median(r[key] for r in rounds)

    summary = {key: med(key) for key in rounds[0] if key not in ("round",)}
    summary["standard_scaling_1_to_2"] = statistics.median(r["standard_2t"] / r["standard_1t"] for r in rounds)
    summary["two_copies_capacity"] = statistics.median(r["two_copies_capacity"] for r in rounds)
    summary["bonded_scaling_1_to_2"] = statistics.median(r["bonded_2t"] / r["bonded_1t"] for r in rounds)
    print("\nmedian over rounds (particle-steps/s; ratio to LAMMPS in the same round):")
    for key in ("standard_1t", "standard_2t", "bonded_1t", "bonded_2t"):
        ratio = ""
        if have_lammps:
            rr = statistics.median(r[key] / r["lammps_1t"] for r in rounds)
            summary[key + "_over_lammps"] = rr
            ratio = f"  = {rr:.2f} x LAMMPS"
        print(f"  {key:12s} {summary[key]:.3g}{ratio}")
    if have_lammps:
        print(f"  lammps_1t    {summary['lammps_1t']:.3g}  (README: {LAMMPS_README_RATE:.2g} on this machine)")
    print("targets:")
    for key, target in TARGETS.items():
        verdict = "met" if summary[key] >= target else "NOT met"
        scaled = ""
        if have_lammps:
            equiv = summary[key + "_over_lammps"] * LAMMPS_README_RATE
            summary[key + "_at_lammps_1.2e7"] = equiv
            scaled = f"; at the README's LAMMPS speed: {equiv:.3g} ({'met' if equiv >= target else 'NOT met'})"
        print(f"  {key}: {summary[key]:.3g} against {target:.2g}: {verdict}{scaled}")
    cap = summary["two_copies_capacity"]
    print(f"  two independent one-thread copies of the standard scene together: {cap:.2f}x one copy "
          "(what two cores of this machine give now)")
    for key in ("standard_scaling_1_to_2", "bonded_scaling_1_to_2"):
        summary[key.replace("scaling", "efficiency")] = summary[key] / cap
        print(f"  {key}: {summary[key]:.2f}x against {SCALING_TARGET}x: "
              f"{'met' if summary[key] >= SCALING_TARGET else 'NOT met'} "
              f"({summary[key] / cap:.0%} of the two-copy capacity)")
    os.makedirs(os.path.dirname(a.out), exist_ok=True)
    tmp = a.out + ".tmp"
    with open(tmp, "w") as f:
        json.dump({"rounds": rounds, "median": summary, "machine": machine()}, f, indent=1)
    os.replace(tmp, a.out)
    print(f"wrote {a.out}")


def machine():
    model = ""
    try:
        for line in open("/proc/cpuinfo"):
            if line.startswith("model name"):
                model = line.split(":", 1)[1].strip()
                break
    except OSError:
        pass
    return {"cpu": model, "cores": os.cpu_count()}


if __name__ == "__main__":
    main()
