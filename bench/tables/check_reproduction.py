#!/usr/bin/python3
"""Does this build still make a shipped table's cases? Re-run one of them and compare (decision 113).

    /usr/bin/python3 bench/tables/check_reproduction.py configs/scenes/table_carthage_scratch_fine.yaml [--write]

A table records the DEM code version that made its cases (`code_version`), and a drill, bit or table scene that
reuses it says so when the build's version differs — which it does after any edit of cutter_dem/, whether or not
the edit changes a cut. This script re-runs one grid point of the table with this build, through the table scene
itself restricted to that point (same recipe, same derived seeds), and compares what the shipped file holds there:
for a table made from scratches the scratch's mean F_h and thrust and their spreads (`/scratch`), for a table of
force-controlled cuts the case's mean depth and F_h and their spreads. Equal to a relative 1e-12 (a change that
touches a cut moves a chaotic DEM run by far more), the build reproduces the table; with --write its version is then
added to the table's `reproduced_by_code_versions` (the file rewritten under a temporary name and renamed), and
reuse under this build no longer warns. The point is the cheapest one (the shallowest depth or lowest force, the
fastest speed, the lowest BHP) unless --point says which (indices along depth-or-force, speed, BHP).
"""
import argparse
import os
import re
import shutil
import subprocess
import sys
import tempfile

import h5py
import numpy as np
import yaml

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.normpath(os.path.join(HERE, "..", ".."))
FIELDS_SCRATCH = ["mean_horizontal_force_N_per_m", "mean_thrust_N_per_m", "mean_horizontal_force_std_N_per_m",
                  "mean_thrust_std_N_per_m"]
FIELDS_CUT = ["mean_cut_depth_m", "mean_horizontal_force_N_per_m", "mean_cut_depth_std_m",
              "mean_horizontal_force_std_N_per_m"]


def table_path(scene):
    with open(scene) as f:
        s = yaml.safe_load(f)
    return os.path.normpath(os.path.join(os.path.dirname(os.path.abspath(scene)), s["output"]))


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("scene", help="the table scene that made the table")
    ap.add_argument("--point", help="i,j,k: indices along depth (or force), speed, BHP")
    ap.add_argument("--threads", type=int, default=2)
    ap.add_argument("--binary", default=os.path.join(ROOT, "build", "drillsim"))
    ap.add_argument("--write", action="store_true", help="record this build in the table when it reproduces it")
    a = ap.parse_args()
    table = table_path(a.scene)
    with h5py.File(table, "r") as f:
        scratch = "scratch" in f
        first = f["scratch/depth_m"][:] if scratch else f["axes/force_N_per_m"][:]
        speeds, bhps = f["axes/speed_m_per_s"][:], f["axes/bhp_Pa"][:]
        made_by = f.attrs.get("code_version", b"")
        made_by = made_by.decode() if isinstance(made_by, bytes) else str(made_by)
    i, j, k = (map(int, a.point.split(",")) if a.point else (0, len(speeds) - 1, 0))
    point = (first[i], speeds[j], bhps[k])
    work = tempfile.mkdtemp(prefix="check_reproduction_")
    probe = os.path.join(work, "probe.h5")
    sets = ["grid.{}=[{!r} {}]".format("depth" if scratch else "force", float(point[0]), "m" if scratch else "N/m"),
            "grid.speed=[{!r} m/s]".format(float(point[1])), "grid.bhp=[{!r} Pa]".format(float(point[2])),
            "output=" + probe]
    cmd = [a.binary, "run", a.scene, "--out", os.path.join(work, "run"), "--quiet", "--no-plots", "--threads",
           str(a.threads)]
    for s in sets:
        cmd += ["--set", s]
    print("re-running {} at {} = {:g}, V = {:g} m/s, BHP = {:g} MPa ...".format(
        os.path.relpath(table, ROOT), "d" if scratch else "F", point[0], point[1], point[2] / 1e6), flush=True)
    p = subprocess.run(cmd, cwd=ROOT, capture_output=True, text=True, env=dict(os.environ, OMP_WAIT_POLICY="passive"))
    if p.returncode != 0:
        sys.exit("the run failed: " + p.stderr[-2000:])
    info = subprocess.run([a.binary, "info", probe], capture_output=True, text=True).stdout
    m = re.search(r"DEM code version (\S+)", info)
    build = m.group(1) if m else ""
    worst = 0.0
    with h5py.File(table, "r") as f, h5py.File(probe, "r") as g:
        for name in (FIELDS_SCRATCH if scratch else FIELDS_CUT):
            shipped = f[("scratch/" if scratch else "") + name][i, j, k]
            again = g[("scratch/" if scratch else "") + name][0, 0, 0]
            rel = abs(again - shipped) / max(abs(shipped), 1e-300)
            worst = max(worst, rel)
            print("  {:<36} shipped {:.17g}  this build {:.17g}  (relative {:.2g})".format(name, shipped, again, rel))
    same = worst <= 1e-12 and bool(build)
    print("this build (DEM code {}) {} the table made by {}".format(build, "REPRODUCES" if same else "does NOT reproduce",
                                                                   made_by or "an unrecorded version"))
    if same and a.write and build != made_by:
        tmp = table + ".tmp-check"
        shutil.copyfile(table, tmp)
        with h5py.File(tmp, "r+") as f:
            old = f.attrs.get("reproduced_by_code_versions", b"")
            old = old.decode() if isinstance(old, bytes) else str(old)
            versions = [v for v in (x.strip() for x in old.split(",")) if v]
            if build not in versions:
                versions.append(build)
            f.attrs["reproduced_by_code_versions"] = np.bytes_(", ".join(versions))
        os.replace(tmp, table)
        print("recorded in {}: reproduced_by_code_versions = {}".format(os.path.relpath(table, ROOT), ", ".join(versions)))
    shutil.rmtree(work, ignore_errors=True)
    sys.exit(0 if same else 1)


if __name__ == "__main__":
    main()
