#!/usr/bin/env python3
"""The fidelity study of the bit and the string: for each reference case, run one knob over its range and
report the figure of interest, its error against the finest setting (or an exact value), and the cost
(wall seconds and peak memory of the run); then the presets' distance from `fine` and the error budget of
the quickstart's ROP, MSE and VARD gain.

    /usr/bin/python3 bench/fidelity/fidelity_study.py --all      every study, the presets and the budget
    /usr/bin/python3 bench/fidelity/fidelity_study.py --quick    the studies marked quick (under 20 minutes)
    /usr/bin/python3 bench/fidelity/fidelity_study.py --only NAME [--only NAME ...]   (NAME `budget`: the budget)

Results: the generated blocks of docs/fidelity.md (between `<!-- fidelity_study:NAME -->` and
`<!-- /fidelity_study:NAME -->`; the prose around them is kept), docs/img/fidelity_<study>.png (error
against cost), docs/img/fidelity_error_budget.png, and runs/fidelity/results.json (every row). A study
not run this time keeps its block from the last run (results.json is merged). The studies are listed in
studies.py.
"""
import argparse
import json
import math
import os
import re
import subprocess
import sys
import time

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.normpath(os.path.join(HERE, "..", ".."))
sys.path.insert(0, HERE)
from studies import QS, QS_TABLE_SOURCES, STUDIES  # noqa: E402

DOC = os.path.join(ROOT, "docs", "fidelity.md")


def run_case(binary, scene, sets, out_dir):
    """Runs one case; returns (rc, wall s, peak RSS MiB, summary, last stderr line on failure)."""
    cmd = [binary, "run", scene, "--out", out_dir, "--quiet", "--no-plots", "--threads", "1"]
    for s in sets:
        cmd += ["--set", s]
    env = dict(os.environ, OMP_WAIT_POLICY="passive")
    # Peak memory by /usr/bin/time (%M, KiB): the child's own maximum resident set after exec (os.wait4 on a
    # child forked from this Python would count the interpreter's pages it started with).
    os.makedirs(os.path.join(ROOT, out_dir), exist_ok=True)
    tfile = os.path.join(ROOT, out_dir, "peak_rss_kib.txt")
    t0 = time.time()
    proc = subprocess.run(["/usr/bin/time", "-f", "%M", "-o", tfile] + cmd, cwd=ROOT, stdout=subprocess.DEVNULL,
                          stderr=subprocess.PIPE, text=True, env=env)
    wall = time.time() - t0
    try:
        rss = float(open(tfile).read().split()[-1]) / 1024.0
    except (OSError, ValueError, IndexError):
        rss = float("nan")
    err = proc.stderr
    summary = {}
    path = os.path.join(ROOT, out_dir, "summary.json")
    if proc.returncode == 0 and os.path.exists(path):
        with open(path) as f:
            summary = json.load(f)
    return proc.returncode, wall, rss, summary, err.strip().splitlines()[-1:] if proc.returncode else []


def rel_error(val, target):
    if val is None or target is None or target == 0 or not all(map(math.isfinite, (val, target))):
        return None
    return (val - target) / abs(target)


def stderr_key(figure):
    """The summary key of a cut figure's standard error (mean_thrust_N_per_m -> mean_thrust_stderr_N_per_m)."""
    return figure[:-len("_N_per_m")] + "_stderr_N_per_m" if figure.endswith("_N_per_m") else None


def stderr_keys(study):
    return [stderr_key(f) for f in study["figures"] if stderr_key(f)] if study.get("group") == "dem" else []


def mean_figures(study, rows):
    """The mean of each figure over the rows that ran (the reference of a `reference: mean` study)."""
    out = {}
    for f in study["figures"]:
        vals = [r["figs"].get(f) for r in rows if r["rc"] == 0 and r["figs"].get(f) is not None]
        out[f] = sum(vals) / len(vals) if vals else None
    return out


def run_study(study, args, ctx):
    rows = []
    for v in study["values"]:
        sets = list(study.get("fixed", []))
        sets += study["sets"](v, ctx) if "sets" in study else ["{}={}".format(study["knob"], v)]
        out = os.path.join(args.out, study["name"], re.sub(r"[^A-Za-z0-9._-]", "_", str(v)))
        if os.path.exists(os.path.join(ROOT, out, "summary.json")):
            os.remove(os.path.join(ROOT, out, "summary.json"))
        rc, wall, rss, summary, err = run_case(args.binary, study["scene"], sets, out)
        figs = {k: summary.get(k) for k in study["figures"] + study.get("cost_keys", []) + stderr_keys(study)}
        rows.append({"value": v, "rc": rc, "wall": wall, "rss_mib": rss, "figs": figs, "err": err, "sets": sets})
        print("{:>28} {:>14}: rc={} wall={:.2f}s rss={:.0f}MiB {}".format(study["name"], str(v), rc, wall, rss, figs),
              flush=True)
    return rows


def reference_of(study, rows, results):
    if "reference_study" in study:
        name, value = study["reference_study"]
        for r in results.get(name, {}).get("rows", []):
            if r["value"] == value:
                return r["figs"], "{} = {} of {}".format("value", value, name)
    if study.get("reference") == "mean":
        return mean_figures(study, rows), "the mean of the rows"
    if "reference_row" in study:
        i = study["reference_row"]
        return rows[i]["figs"], "the row {} = {}".format(study["knob"], rows[i]["value"])
    return rows[-1]["figs"], "the last row"


def study_block(study, rows, results):
    ref, ref_text = reference_of(study, rows, results)
    exact = study.get("exact", {})
    lines = ["Run {}. Scene `{}`, knob `{}`, set with `{}`; error against {} ({}).".format(
        results.get(study["name"], {}).get("ran_at", "?"),
        study["scene"], study["knob"], "`, `".join(rows[0]["sets"]) if rows else "", ref_text,
        "exact values given" if exact else ("the default setting" if "reference_row" in study else
                                            "no setting is finer" if study.get("reference") == "mean" else
                                            "the finest setting")), ""]
    if study.get("note"):
        lines += [study["note"], ""]
    costs = study.get("cost_keys", [])
    lines.append("| {} | wall s | peak MiB | ".format(study["knob"]) + "".join(c + " | " for c in costs) +
                 " | ".join(study["figures"]) + " |")
    lines.append("|" + " --- |" * (3 + len(costs) + len(study["figures"])))
    for r in rows:
        cells = []
        for f in study["figures"]:
            val = r["figs"].get(f)
            target = exact.get(f, ref.get(f))
            if r["rc"] != 0:
                cells.append("failed: " + " ".join(r["err"]).replace("|", "/")[:120])
            elif val is None:
                cells.append("n/a")
            else:
                e = rel_error(val, target)
                se = r["figs"].get(stderr_key(f)) if stderr_key(f) else None
                cells.append("{:.4g}".format(val) + (" ± {:.2g}".format(se) if se is not None else "") +
                             (" ({:+.1%})".format(e) if e is not None else ""))
        cost_cells = "".join("{:.3g} | ".format(r["figs"][c]) if r["figs"].get(c) is not None else "n/a | "
                             for c in costs)
        lines.append("| {} | {:.2f} | {:.0f} | {}{} |".format(r["value"], r["wall"], r["rss_mib"], cost_cells,
                                                             " | ".join(cells)))
    if study.get("reference") == "mean":
        ok = [r for r in rows if r["rc"] == 0]
        spread = []
        for f in study["figures"]:
            vals = [r["figs"][f] for r in ok if r["figs"].get(f) is not None]
            if len(vals) > 1:
                m = sum(vals) / len(vals)
                sd = math.sqrt(sum((v - m) ** 2 for v in vals) / (len(vals) - 1))
                spread.append("{} {:.4g}, standard deviation {:.2g} ({:.1%} of the mean; of a {}-seed mean {:.1%})".format(
                    f, m, sd, sd / abs(m), len(vals), sd / abs(m) / math.sqrt(len(vals))))
        lines += ["", "Over the {} seeds: ".format(len(ok)) + "; ".join(spread) + "."]
    lines.append("")
    # error against cost
    fig, ax = plt.subplots(figsize=(6, 4))
    for f in study["figures"]:
        xs, ys, labels = [], [], []
        for r in rows:
            ref_row = None if study.get("reference") == "mean" else rows[study.get("reference_row", -1)]
            if r["rc"] != 0 or (r is ref_row and f not in exact and "reference_study" not in study):
                continue
            e = rel_error(r["figs"].get(f), exact.get(f, ref.get(f)))
            if e is None:
                continue
            xs.append(r["wall"])
            ys.append(max(abs(e), 1e-6))
            labels.append(str(r["value"]))
        if xs:
            ax.loglog(xs, ys, "o-", label=f)
            for x, y, t in zip(xs, ys, labels):
                ax.annotate(t, (x, y), fontsize=6, xytext=(2, 2), textcoords="offset points")
    ax.set_xlabel("cost (wall s of the run)")
    ax.set_ylabel("|relative error| (floor 1e-6)")
    ax.set_title(study["title"], fontsize=9)
    ax.grid(True, which="both", alpha=0.3)
    if ax.get_legend_handles_labels()[0]:
        ax.legend(fontsize=7)
    fig.tight_layout()
    png = os.path.join("img", "fidelity_{}.png".format(study["name"]))
    fig.savefig(os.path.join(ROOT, "docs", png), dpi=110)
    plt.close(fig)
    lines += ["![{}]({})".format(study["name"], png), ""]
    return lines


def row_of(results, study, value):
    for r in results.get(study, {}).get("rows", []):
        if str(r["value"]) == str(value) and r["rc"] == 0:
            return r
    return None


def presets_block(results):
    """coarse/default/fine of the bit rings and the string, against fine, on the reference cases."""
    lines = ["| preset | case | cost (× fine) | distance from `fine` |", "| --- | --- | --- | --- |"]
    cases = [("bit_rings", {"coarse": 50, "default": 150, "fine": 600}, "8.5 in bit, rings (cost: settled-share ms per point; the as-loaded µs are below the noise)",
              ["rop_m_per_h", "tob_N_m", "mse_teale_Pa"]),
             ("drill_rings", {"coarse": "coarse", "default": "default", "fine": "fine"}, "quickstart, bit rings",
              ["mean_rop_m_per_h", "mse_Pa", "vard_rop_gain"]),
             ("string_preset", {"coarse": "coarse", "default": "default", "fine": "fine"}, "quickstart, string",
              ["mean_rop_m_per_h", "wob_amplitude_N", "vard_rop_gain"])]
    for study, names, case, figs in cases:
        fine = row_of(results, study, names["fine"])
        if not fine:
            continue
        for p in ("coarse", "default", "fine"):
            r = row_of(results, study, names[p])
            if not r:
                continue
            dist = []
            for f in figs:
                e = rel_error(r["figs"].get(f), fine["figs"].get(f))
                dist.append("{} {}".format(f, "{:+.2%}".format(e) if e is not None else "n/a"))
            ck = "settled_milliseconds_per_point" if study == "bit_rings" else None
            cost, fcost = (r["figs"].get(ck), fine["figs"].get(ck)) if ck else (r["wall"], fine["wall"])
            unit = " ms" if ck else " s"
            if cost is None or not fcost:
                continue
            lines.append("| {} ({}) | {} | {:.3g}{} ({:.2f}× fine) | {} |".format(p, names[p], case, cost, unit,
                                                                               cost / fcost, ", ".join(dist)))
    return lines + [""]


def budget(results, args, ctx):
    """The error budget of the quickstart's ROP, MSE and VARD gain (relative half-widths)."""
    out = os.path.join(args.out, "budget", "quickstart_intervals")
    if args.run_budget:
        rc, wall, rss, s, err = run_case(args.binary, QS, [], out)
        results["budget_run"] = {"rc": rc, "wall": wall, "rss_mib": rss, "summary": s, "err": err}
        runs = {}
        for i, (name, _, sets, ref_sets) in enumerate(QS_TABLE_SOURCES):
            for tag, st in (("compared", sets), ("reference", ref_sets)):
                if st is None:
                    continue
                st = st(ROOT) if callable(st) else st
                rc, wall, rss, s_, err = run_case(args.binary, QS, st, os.path.join(args.out, "budget", "table_{}_{}".format(i, tag)))
                runs.setdefault(name, {})[tag] = {"rc": rc, "summary": s_, "err": err}
        results["budget_table_runs"] = runs
    b = results.get("budget_run")
    if not b or b["rc"] != 0:
        return ["(the budget's quickstart run has not been made or failed: {})".format(b["err"] if b else "not run"), ""]
    s = b["summary"]
    figs = [("ROP", "mean_rop_m_per_h"), ("MSE", "mse_Pa"), ("VARD gain", "vard_rop_gain")]
    sources = []  # (name, {figure: relative share or None}, how)

    def half_spread(k):
        """The seed interval's half-width over the figure; inf when one end is open (an evaluation that does not
        drill), None when the run has no such figure."""
        c, lo, hi = s.get(k), s.get(k + "_spread_low"), s.get(k + "_spread_high")
        if not c or k + "_spread_low" not in s:
            return None
        if lo is None or hi is None:
            return math.inf
        return (hi - lo) / 2 / abs(c)

    def interp(k):
        c = s.get(k)
        if not c or k + "_interpolation_error" not in s:
            return None
        e = s.get(k + "_interpolation_error")
        return math.inf if e is None else e / abs(c)

    sources.append(("table seed spread (1 s.e.)", {n: half_spread(k) for n, k in figs},
                    "half-width of the slow/fast-corner interval"))
    sources.append(("interpolation", {n: interp(k) for n, k in figs}, "multilinear vs monotone cubic"))

    def knob(study, value, fine):
        r, f = row_of(results, study, value), row_of(results, study, fine)
        if not r or not f:
            return {n: None for n, _ in figs}
        return {n: (abs(rel_error(r["figs"].get(k), f["figs"].get(k))) if rel_error(r["figs"].get(k), f["figs"].get(k))
                    is not None else None) for n, k in figs}

    sources.append(("bit rings (default vs fine)", knob("drill_rings", "default", "fine"), "K 150 vs 600"))
    sources.append(("ODE tolerance (1e-4 vs 1e-7)", knob("string_rtol", "1e-4", "1e-7"), "rtol"))
    sources.append(("string elements (×1 vs ×4)", knob("string_elements", 1, 4), "element_factor"))
    sources.append(("response surface (41×30 vs 81×60)", knob("drill_surface", "41x30", "81x60"), "WOB × rpm points"))
    # Table grid: the shipped DEM table's own scratches re-inverted at a finer force axis (a QS_TABLE_SOURCES
    # entry below; before decision 112 a synthetic-law proxy stood in for it).
    for name, how, _, ref_sets in QS_TABLE_SOURCES:
        g = results.get("budget_table_runs", {}).get(name, {})
        comp, ref = g.get("compared"), (g.get("reference") if ref_sets is not None else {"rc": 0, "summary": s})
        share = {n: None for n, _ in figs}
        if comp and ref and comp["rc"] == 0 and ref["rc"] == 0:
            for n, k in figs:
                e = rel_error(comp["summary"].get(k), ref["summary"].get(k))
                share[n] = abs(e) if e is not None else (math.inf if ref["summary"].get(k) or comp["summary"].get(k) else None)
        sources.append((name, share, how))

    def iv(k, scale, f):
        n = lambda v: f.format(v / scale) if v is not None else "n/a"  # noqa: E731
        return "{} [{}, {}]".format(n(s.get(k)), n(s.get(k + "_low")), n(s.get(k + "_high")))

    lines = ["Quickstart as shipped (`{}`, intervals on: {:.1f} s, {:.0f} MiB): ROP {} m/h, MSE {} MPa, VARD gain "
             "{}.".format(QS, b["wall"], b["rss_mib"], iv("mean_rop_m_per_h", 1, "{:.3g}"), iv("mse_Pa", 1e6, "{:.4g}"),
                          iv("vard_rop_gain", 1, "{:.3f}")), "",
        "| source | how | ROP | MSE | VARD gain |", "| --- | --- | --- | --- | --- |"]
    def cell(v):
        if v is None:
            return "not measured"
        return "unbounded (an evaluation does not drill)" if math.isinf(v) else "{:.2%}".format(v)

    for name, vals, how in sources:
        cells = [cell(vals.get(n)) for n, _ in figs]
        lines.append("| {} | {} | {} |".format(name, how, " | ".join(cells)))
    lines.append("")
    fig, ax = plt.subplots(figsize=(7.5, 4.2))
    names = [n for n, _, _ in sources]
    width = 0.27
    for j, (fname, _) in enumerate(figs):
        ys = [vals.get(fname) for _, vals, _ in sources]
        xs = [i + (j - 1) * width for i in range(len(names))]
        cap = 1000.0  # an unbounded share is drawn to the edge, hatched
        bars = ax.barh(xs, [min(max(y, 1e-5), cap) if y is not None else 0 for y in ys], height=width, label=fname,
                       alpha=0.85)
        for b_, x, y in zip(bars, xs, ys):
            if y is None:
                ax.text(1.2e-5, x, "not measured", fontsize=6, va="center")
            elif math.isinf(y) or y > cap:
                b_.set_hatch("//")
                ax.text(cap, x, " unbounded" if math.isinf(y) else " > {:g}".format(cap), fontsize=6, va="center")
    ax.set_yticks(range(len(names)))
    ax.set_yticklabels(names, fontsize=7)
    ax.set_xscale("log")
    ax.set_xlim(1e-5, 1e4)
    ax.set_xlabel("relative size (fraction of the figure), log; hatched: unbounded")
    ax.set_title("error budget of the quickstart's ROP, MSE and VARD gain", fontsize=9)
    ax.invert_yaxis()
    ax.legend(fontsize=7, loc="lower right")
    ax.grid(True, axis="x", which="both", alpha=0.3)
    fig.tight_layout()
    fig.savefig(os.path.join(ROOT, "docs", "img", "fidelity_error_budget.png"), dpi=110)
    plt.close(fig)
    results["budget"] = {n: v for n, v, _ in sources}
    return lines + ["![error budget](img/fidelity_error_budget.png)", ""]


def replace_block(text, name, lines):
    begin, end = "<!-- fidelity_study:{} -->".format(name), "<!-- /fidelity_study:{} -->".format(name)
    block = begin + "\n" + "\n".join(lines) + "\n" + end
    if begin in text and end in text:
        return text[:text.index(begin)] + block + text[text.index(end) + len(end):]
    return text + "\n" + block + "\n"


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--all", action="store_true", help="every study, the presets and the error budget")
    ap.add_argument("--quick", action="store_true", help="the studies marked quick, the presets and the budget")
    ap.add_argument("--only", action="append", default=[], help="run only these studies (repeatable)")
    ap.add_argument("--no-budget", dest="run_budget", action="store_false", help="do not rerun the budget's case")
    ap.add_argument("--out", default="runs/fidelity")
    ap.add_argument("--binary", default=os.path.join(ROOT, "build", "drillsim"))
    args = ap.parse_args()
    if not (args.all or args.quick or args.only):
        ap.error("say --all, --quick or --only NAME")
    ctx = {"root": ROOT, "out": args.out, "binary": args.binary}
    res_path = os.path.join(ROOT, args.out, "results.json")
    results = {}
    if os.path.exists(res_path):
        with open(res_path) as f:
            results = json.load(f)
    os.makedirs(os.path.join(ROOT, "docs", "img"), exist_ok=True)
    t_all = time.time()
    chosen = [s for s in STUDIES if (args.all or (args.quick and s.get("quick")) or s["name"] in args.only)]
    for study in chosen:
        rows = run_study(study, args, ctx)
        results[study["name"]] = {"rows": rows, "ran_at": time.strftime("%Y-%m-%d %H:%M UTC", time.gmtime())}
        os.makedirs(os.path.dirname(res_path), exist_ok=True)
        with open(res_path, "w") as f:
            json.dump(results, f, indent=1)
    text = open(DOC).read() if os.path.exists(DOC) else "# Fidelity\n"
    for study in STUDIES:
        if study["name"] in results:
            text = replace_block(text, study["name"], study_block(study, results[study["name"]]["rows"], results))
    text = replace_block(text, "presets", presets_block(results))
    if args.all or args.quick or "budget" in args.only:  # `--only budget`: the budget from the rows already run
        text = replace_block(text, "budget", budget(results, args, ctx))
    if args.all or args.quick:  # `--only` runs add their date to their own block instead
        text = replace_block(text, "machine", ["Last made by `{}` on {} ({} cores, shared and loaded), {:.0f} s.".format(
            " ".join(["/usr/bin/python3", "bench/fidelity/fidelity_study.py"] + sys.argv[1:]), os.uname().nodename,
            os.cpu_count(), time.time() - t_all)])
    with open(res_path, "w") as f:
        json.dump(results, f, indent=1)
    with open(DOC + ".tmp", "w") as f:
        f.write(text)
    os.replace(DOC + ".tmp", DOC)
    if args.all:  # the coupling row's DEM check (about 6 minutes on 2 threads) and its plot; its table is by hand
        subprocess.run(["/usr/bin/python3", os.path.join(HERE, "coupling_check.py"), "--out",
                        os.path.join(args.out, "coupling")], cwd=ROOT, check=False)
    print("wrote docs/fidelity.md ({:.0f} s)".format(time.time() - t_all))


if __name__ == "__main__":
    main()
