#!/usr/bin/python3
"""Interleaved rounds of the bonded specimen benchmark for two builds (docs/benchmarks.md, issue #17 item 1).

    /usr/bin/python3 bench/dem/interleave_bonded.py BEFORE/bench_dem AFTER/bench_dem [--rounds 5] [--out rounds.json]

Each round runs BM_BondedCompression (1 and 2 threads) once per build, the order alternating between rounds, and
prints per run: the load average at its start, particle-steps per CPU-second of the one thread (particles × 200
steps / Google Benchmark's cpu_time) and per wall-clock second. On a shared box only the per-CPU-second figure of
one thread compares, and only between runs of the same minutes.
"""
import argparse
import json
import os
import subprocess
import time


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument('before')
    ap.add_argument('after')
    ap.add_argument('--rounds', type=int, default=5)
    ap.add_argument('--out', default=None, help='write every run as JSON here')
    a = ap.parse_args()
    env = dict(os.environ, OMP_WAIT_POLICY=os.environ.get('OMP_WAIT_POLICY', 'passive'))
    bins = {'before': a.before, 'after': a.after}
    runs = []
    for r in range(a.rounds):
        for tag in (('before', 'after') if r % 2 == 0 else ('after', 'before')):
            load = float(open('/proc/loadavg').read().split()[0])
            utc = time.strftime('%H:%M:%S', time.gmtime())
            out = subprocess.run([bins[tag], '--benchmark_filter=BondedCompression/', '--benchmark_min_time=3',
                                  '--benchmark_format=json'], env=env, capture_output=True, text=True, check=True)
            for b in json.loads(out.stdout)['benchmarks']:
                n = b['particles']
                run = dict(round=r + 1, build=tag, threads=int(b['name'].split('/')[1]), utc=utc, load=load,
                           per_cpu_second_one_thread=n * 200 / (b['cpu_time'] / 1e3),
                           per_wall_second=b['particle_steps_per_s'])
                runs.append(run)
                print(f"round {run['round']} {tag:6s} {run['threads']} thread(s) {utc} load {load:.2f}: "
                      f"{run['per_wall_second']:.3g} per wall-s" +
                      (f", {run['per_cpu_second_one_thread']:.3g} per CPU-s" if run['threads'] == 1 else ''),
                      flush=True)
    if a.out:
        with open(a.out, 'w') as f:
            json.dump(runs, f, indent=1)


if __name__ == '__main__':
    main()
