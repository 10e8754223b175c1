#!/usr/bin/env python3
"""Stability at the extremes, as a report (issue #15 item 5; ../shared/design/fidelity.md, "Numerical stability
at the extremes"): the design's list of extremes for the bit, the table and the string, each run once and
judged against the outcome it must have — a valid result (exit 0, finite figures, the warning it should carry)
or the clear error it must give (its exit code and a message naming the key, cutter or axis).

    /usr/bin/python3 bench/fidelity/extremes.py [--out runs/extremes] [--only NAME]

Writes the block `extremes` of docs/fidelity.md and runs/extremes/extremes.json. The DEM's extremes run on a
small cut (bench/fidelity/extremes_cut.yaml: seconds each); three of them are the engine's own checks, which no
scene can reach (a timestep forced above the critical one, an undamped collision, a grain leaving the domain): the
report runs those unit tests from build/tests/test_dem and says so.
"""
import argparse
import json
import math
import os
import re
import subprocess
import sys
import time

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.normpath(os.path.join(HERE, "..", ".."))
DOC = os.path.join(ROOT, "docs", "fidelity.md")
sys.path.insert(0, HERE)

BIT = "configs/scenes/bit_8in_carthage.yaml"
BIT_DEM = ["table=tables/carthage_coarse.h5"]
# The bit cases were written for the scene's earlier point (60 kN, 20 MPa) on the synthetic table (0.02-3 MN/m,
# 0.05-5 m/s, 0-50 MPa); the scene now runs on the DEM table at the quickstart's point (decisions 73-74), so each
# bit case states them first (a case's own --set comes after and wins).
BIT_BASE = ["operating.wob=60 kN", "operating.bhp=20 MPa"]
BIT_SYN = ["table=tables/synthetic_carthage.h5"] + BIT_BASE
QS = "configs/scenes/quickstart.yaml"
SHORT = ["time.duration=3s", "time.steady_after=1s", "bit.model.interval=none", "bit.compare_tables=[]",
         "compare_without_vard=false"]
FIELD = "configs/scenes/drill_field_2500m.yaml"
DEM = "bench/fidelity/extremes_cut.yaml"
TINY_TABLE = "tests/app/data/table_tiny.yaml"
WEAK_BONDS = ["material.bond.{}_strength_{}={}".format(k, m, v) for k in ("tensile", "shear")
              for m, v in (("mean", "1 kPa"), ("sd", "0 Pa"))]
# A table with one point on its BHP axis (the synthetic law at 20 MPa only), made before the cases that read it.
ONE_BHP_TABLE = ["run", "tables/synthetic_carthage.yaml", "--out", "{out}/one_bhp", "--quiet", "--no-plots",
                 "--set", "axes.bhp=[20 MPa]", "--set", "output={out}/one_bhp/one_bhp.h5"]


def finite(*xs):
    return all(isinstance(x, (int, float)) and math.isfinite(x) for x in xs)


def warned(s, text):
    return any(text in w for w in s.get("warnings", []))


def layout(cutters, diameter="8.5 in", name="x"):
    return "layout={{name: {}, bit_diameter: {}, defaults: {{diameter: 13 mm, back_rake: 20 deg}}, cutters: [{}]}}".format(
        name, diameter, ", ".join("{{radius: {} mm, angle: {} deg, blade: {}}}".format(r, a, i + 1)
                                  for i, (r, a) in enumerate(cutters)))


# expect: "valid" (exit 0; `check(summary)` true) or ("error", exit code, regex the message must match).
CASES = [
    # ---- bit --------------------------------------------------------------------------------------
    dict(name="bit: zero WOB", scene=BIT, sets=["operating.wob=0 kN"], expect="valid",
         check=lambda s: s.get("off_bottom") is True and s.get("rop_m_per_h") == 0 and s.get("mse_teale_Pa") is None,
         must="off bottom: ROP 0, MSE null, never NaN"),
    dict(name="bit: zero RPM", scene=BIT, sets=["operating.rpm=0 rpm"], expect="valid",
         check=lambda s: s.get("off_bottom") is True and s.get("rop_m_per_h") == 0, must="off bottom"),
    dict(name="bit: WOB beyond the table's force range (clamp false)", scene=BIT, sets=["operating.wob=20 MN", "model.clamp=false"],
         expect=("error", 1, r"force"), must="exit 1 naming the cutter and the force axis"),
    dict(name="bit: WOB beyond the table's force range (clamp true)", scene=BIT,
         sets=["operating.wob=20 MN", "model.clamp=true"], expect="valid",
         check=lambda s: (s.get("table_clamped_queries_force_high") or 0) > 0 and len(s.get("warnings", [])) > 0,
         must="runs, the clamped look-ups counted and warned"),
    dict(name="bit: BHP beyond the table (100 MPa, clamp false)", scene=BIT, sets=["operating.bhp=100 MPa", "model.clamp=false"],
         expect=("error", 1, r"(?i)bhp"), must="exit 1 naming the BHP axis"),
    dict(name="bit: below the DEM table's cut threshold (60 kN at 20 MPa)", scene=BIT, sets=BIT_DEM,
         expect="valid", check=lambda s: s.get("below_cut_threshold") is True,
         must="says 'below the cut threshold', MSE n/a"),
    dict(name="bit: a cutter at the axis (lab 5-cutter bit)", scene=BIT,
         sets=["layout=configs/bits/lab_5cutter_55mm.yaml", "operating.wob=5 kN"], expect="valid",
         check=lambda s: (s.get("split_axis_cutters") or 0) >= 1 and (s.get("rop_m_per_h") or 0) > 0,
         must="the axis cutter split into two half-cutters"),
    dict(name="bit: two cutters in the same place", scene=BIT, sets=[layout([(50, 0), (50, 1)])],
         expect=("error", 2, r"(?i)same place|cutter"), must="exit 2 naming the cutters"),
    dict(name="bit: a ring no cutter covers", scene=BIT, sets=[layout([(6.5, 0), (60, 120), (101, 240)]),
                                                               "operating.wob=3 kN"],
         expect="valid", check=lambda s: (s.get("uncovered_rings") or 0) > 0, must="uncovered rings counted"),
    dict(name="bit: 1 cutter", scene=BIT, sets=[layout([(101, 0)]), "operating.wob=1 kN"], expect="valid",
         check=lambda s: (s.get("rop_m_per_h") or 0) > 0 and (s.get("uncovered_rings") or 0) > 0,
         must="runs; the uncovered core said"),
    dict(name="bit: 500 cutters (a sunflower spiral over the face)", scene=BIT,
         sets=[layout([(round(101 * math.sqrt((i + 0.5) / 500), 3), round(137.508 * i % 360, 3)) for i in range(500)]),
               "operating.wob=500 kN", "model.settle=false"],
         expect="valid", check=lambda s: s.get("cutter_count") == 500 and (s.get("rop_m_per_h") or 0) > 0,
         must="runs"),
    # ---- DEM (a small coarse cut, seconds each) ------------------------------------------------------
    dict(name="DEM: timestep above the critical one (safety 1.2)", scene=DEM, sets=["numerics.timestep_safety=1.2"],
         expect=("error", 2, r"numerics\.timestep_safety"), must="exit 2 naming the timestep's key, before any work"),
    dict(name="DEM: timestep just below the critical one (safety 0.99)", scene=DEM,
         sets=["numerics.timestep_safety=0.99"], expect="valid",
         check=lambda s: finite(s.get("mean_cut_depth_m")) and abs(s.get("energy_residual_fraction", 1)) < 0.02,
         must="valid; the energy account closes within 2 %"),
    dict(name="DEM: timestep forced past the critical one; a diverging run (engine)", gtest="Timestep.*",
         expect="valid", must="refused naming the timestep; a diverging run stops naming the step, time and cause"),
    dict(name="DEM: an undamped elastic collision (engine)", gtest="ElasticCollision.*", expect="valid",
         must="kinetic energy conserved (spin and spring included)"),
    dict(name="DEM: a very large force (50 MN/m)", scene=DEM, sets=["loading.force=50 MN/m"],
         expect=("error", 1, r"reached the bottom of the specimen.*specimen\.depth"),
         must="exit 1: the cutter reached the specimen bottom, said so (never through the rock or the walls)"),
    dict(name="DEM: V = 0 (indentation only)", scene=DEM, sets=["loading.speed=0 m/s"], expect="valid",
         check=lambda s: s.get("cut_length_m") == 0 and finite(s.get("mean_cut_depth_m"), s.get("mean_vertical_force_N_per_m")),
         must="valid: no travel, a finite indentation"),
    dict(name="DEM: BHP 100 MPa", scene=DEM, sets=["loading.pressure=100 MPa"], expect="valid",
         check=lambda s: finite(s.get("mean_cut_depth_m"), s.get("mean_horizontal_force_N_per_m"))
         and abs(s.get("energy_residual_fraction", 1)) < 0.02, must="valid, finite; the energy account closes"),
    dict(name="DEM: a force oscillating at 10 kHz (2.5 output samples per period)", scene=DEM,
         sets=["loading.force={mean: 0.3 MN/m, amplitude: 0.3, frequency: 10 kHz}"], expect="valid",
         check=lambda s: warned(s, "output samples") and finite(s.get("mean_cut_depth_m")),
         must="valid, warned: the series cannot show the oscillation"),
    dict(name="DEM: a specimen with all bonds broken (bond strengths 1 kPa)", scene=DEM, sets=WEAK_BONDS,
         expect="valid", check=lambda s: warned(s, "no intact bond") and s.get("mse_Pa") is None,
         must="valid, warned: a cohesionless bed, MSE null"),
    dict(name="DEM: particles escaping the domain (engine)", gtest="ParticleRemoval.*", expect="valid",
         must="counted, removed, listed (a cut's summary: particles_removed)"),
    # ---- table ------------------------------------------------------------------------------------
    dict(name="table: one point on an axis (a synthetic table at BHP 20 MPa only), queried on it", scene=BIT,
         pre=ONE_BHP_TABLE, sets=["table={out}/one_bhp/one_bhp.h5"], expect="valid",
         check=lambda s: (s.get("rop_m_per_h") or 0) > 0 and (s.get("table_clamped_queries_bhp_high") or 0) == 0,
         must="valid, no clamp"),
    dict(name="table: off a one-point axis (BHP 30 MPa, clamp false)", scene=BIT, pre=ONE_BHP_TABLE,
         sets=["table={out}/one_bhp/one_bhp.h5", "operating.bhp=30 MPa", "model.clamp=false"],
         expect=("error", 1, r"(?i)bhp"), must="exit 1 naming the BHP axis"),
    dict(name="table: a failed case inside a sweep (50 MN/m drives the cutter through)", scene=TINY_TABLE,
         sets=["grid.force=[0.2 MN/m, 50 MN/m]", "grid.bhp=[0 MPa]", "output={out}/failed.h5"], expect="valid",
         check=lambda s: s.get("cases_failed") == 1 and warned(s, "failed"),
         must="the table records it and the sweep goes on; warned"),
    dict(name="table: query on the corner of the axes (WOB at the lowest force, BHP 0)", scene=BIT,
         sets=["operating.wob={} N".format(0.02e6 * 0.013 * 42), "operating.bhp=0 MPa"], expect="valid",
         check=lambda s: (s.get("rop_m_per_h") or 0) > 0, must="valid, on the grid's corner"),
    dict(name="table: the DEM table's speed below its axis near the axis", scene=BIT, sets=BIT_DEM, expect="valid",
         check=lambda s: (s.get("table_clamped_queries_speed_low") or 0) > 0 and len(s.get("warnings", [])) > 0,
         must="counted per axis and side, warned with the share of the work"),
    # ---- drillstring ------------------------------------------------------------------------------
    dict(name="string: very stiff bit contact (1e12 N/m)", scene=QS, sets=SHORT + ["contact.stiffness=1e12 N/m"],
         expect="valid", check=lambda s: s.get("mean_rop_m_per_h") is not None, must="valid (implicit solver)"),
    dict(name="string: start from rest", scene=QS, sets=SHORT + ["operation.start=rest"], expect="valid",
         check=lambda s: s.get("mean_rop_m_per_h") is not None, must="valid"),
    dict(name="string: WOB 0 with the bit model", scene=QS, sets=SHORT + ["operation.wob=0 kN"],
         expect=("error", 2, r"operation\.wob"), must="exit 2 naming operation.wob"),
    dict(name="string: RPM 0 with the bit model", scene=QS, sets=SHORT + ["operation.rpm=0"],
         expect=("error", 2, r"operation\.rpm"), must="exit 2 naming operation.rpm"),
    dict(name="string: WOB 5 MN on the field string", scene=QS, sets=SHORT + ["operation.wob=5 MN"],
         expect=("error", 2, r"operation\.wob.*hook load"), must="exit 2 naming operation.wob: a negative hook load"),
    dict(name="string: VARD at 3 Hz (near a low axial mode)", scene=QS, sets=SHORT + ["vard.frequency=3 Hz"],
         expect="valid", check=lambda s: s.get("wob_amplitude_N") is not None, must="valid"),
    dict(name="string: stick-slip (field stick-slip scene)", scene="configs/scenes/drill_field_stick_slip.yaml",
         sets=["time.duration=10s", "time.steady_after=3s"], expect="valid",
         check=lambda s: (s.get("stick_slip_severity") or 0) > 0.5, must="stick-slip reported as such"),
    dict(name="string: 1 element per section", scene=QS, sets=SHORT + ["solver.element_factor=0.001"],
         expect="valid", check=lambda s: s.get("mean_rop_m_per_h") is not None, must="valid"),
    dict(name="string: ~2000 elements", scene=QS, sets=SHORT + ["solver.element_factor=16.5", "time.duration=1.5s",
                                                                "time.steady_after=0.5s"],
         expect="valid", check=lambda s: (s.get("nodes") or 0) >= 1900, must="valid"),
    dict(name="string: CVODE gives up (1 step per output)", scene=QS,
         sets=SHORT + ["solver.max_steps_per_output=1", "operation.start=rest"],
         expect=("error", 1, r"(?i)cvode|solver|step"), must="exit 1 with the time and the reason"),
]
for _c in CASES:
    if _c.get("scene") == BIT:
        _c["sets"] = (BIT_BASE if any(x.startswith("table=") for x in _c.get("sets", [])) else BIT_SYN) + _c.get("sets", [])


def run(case, out):
    env = dict(os.environ, OMP_WAIT_POLICY="passive")
    t0 = time.time()
    if "gtest" in case:  # the engine's own check: its unit tests, which must pass
        p = subprocess.run(["build/tests/test_dem", "--gtest_filter=" + case["gtest"], "--gtest_brief=1"], cwd=ROOT,
                           capture_output=True, text=True, env=env, timeout=900)
        passed = re.search(r"PASSED.*?(\d+) tests?", p.stdout)
        return p.returncode, time.time() - t0, {"_gtest_passed": passed.group(1) if passed else None}, p.stdout, ""
    if "pre" in case:  # a file the case reads, made first (e.g. a table)
        subprocess.run(["build/drillsim"] + [a.replace("{out}", out) for a in case["pre"]], cwd=ROOT,
                       capture_output=True, env=env, timeout=900, check=True)
    cmd = ["build/drillsim", "run", case["scene"], "--out", out, "--quiet", "--no-plots", "--threads", "1"]
    for s in case["sets"]:
        cmd += ["--set", s.replace("{out}", out)]
    p = subprocess.run(cmd, cwd=ROOT, capture_output=True, text=True, env=env, timeout=900)
    wall = time.time() - t0
    s = {}
    path = os.path.join(ROOT, out, "summary.json")
    if p.returncode == 0 and os.path.exists(path):
        with open(path) as f:
            s = json.load(f)
    errs = [l for l in p.stderr.splitlines() if l.strip() and not l.startswith("warning")]
    return p.returncode, wall, s, p.stderr, (errs[-1] if errs else "")


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--out", default="runs/extremes")
    ap.add_argument("--only", help="a substring of the case names")
    args = ap.parse_args()
    rows = []
    for i, c in enumerate(CASES):
        if args.only and args.only not in c["name"]:
            continue
        out = os.path.join(args.out, "{:02d}".format(i))
        if os.path.exists(os.path.join(ROOT, out, "summary.json")):
            os.remove(os.path.join(ROOT, out, "summary.json"))
        rc, wall, s, stderr, last = run(c, out)
        if "gtest" in c:
            ok = rc == 0 and s.get("_gtest_passed") is not None
            outcome = "unit tests `{}`: {}".format(c["gtest"], "{} passed".format(s["_gtest_passed"]) if ok else "FAILED")
        elif c["expect"] == "valid":
            ok = rc == 0 and bool(c["check"](s))
            outcome = "exit {}; {}".format(rc, "; ".join(s.get("warnings", []))[:160] if rc == 0 else last[:160])
        else:
            _, code, pattern = c["expect"]
            ok = rc == code and re.search(pattern, stderr) is not None
            outcome = "exit {}: {}".format(rc, last[:200])
        rows.append({"name": c["name"], "must": c["must"], "ok": ok, "rc": rc, "wall": wall, "outcome": outcome,
                     "sets": c.get("sets", [])})
        print("{:<4} {:<60} {:.1f}s {}".format("ok" if ok else "FAIL", c["name"], wall, outcome), flush=True)
    os.makedirs(os.path.join(ROOT, args.out), exist_ok=True)
    with open(os.path.join(ROOT, args.out, "extremes.json"), "w") as f:
        json.dump(rows, f, indent=1)
    if args.only:
        return
    lines = ["`/usr/bin/python3 bench/fidelity/extremes.py` on {} ({} cores, loaded), {}: {} of {} cases as they must be."
             .format(os.uname().nodename, os.cpu_count(), time.strftime("%Y-%m-%d", time.gmtime()),
                     sum(r["ok"] for r in rows), len(rows)), "",
             "| case | must | outcome | as it must be | wall s |", "| --- | --- | --- | --- | --- |"]
    for r in rows:
        lines.append("| {} | {} | {} | {} | {:.1f} |".format(r["name"], r["must"], r["outcome"].replace("|", "/"),
                                                           "yes" if r["ok"] else "**no**", r["wall"]))
    text = open(DOC).read()
    begin, end = "<!-- fidelity_study:extremes -->", "<!-- /fidelity_study:extremes -->"
    block = begin + "\n" + "\n".join(lines + [""]) + "\n" + end
    text = text[:text.index(begin)] + block + text[text.index(end) + len(end):] if begin in text else text + "\n" + block
    with open(DOC, "w") as f:
        f.write(text)
    print("wrote the extremes block of docs/fidelity.md")
    sys.exit(0 if all(r["ok"] for r in rows) else 1)


if __name__ == "__main__":
    main()
