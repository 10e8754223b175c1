"""The knobs the fidelity study turns (bench/fidelity/fidelity_study.py) for the bit and the string.
Values run cheapest first, finest last; the finest is the reference unless `exact` gives the true value
of a figure. `sets(value, ctx)`, where given, turns a value into --set strings (and may make files, e.g. a
table with a given grid); otherwise the value is set on `knob`. `quick: True` studies form `--quick`.

The DEM knobs (grain size, specimen depth and length, simulated time, timestep safety, seeds, the
dissipation) are measured on the scratch that makes the shipped tables (group "dem"): the frame-invariant
scratch (relative damping α 0.7) at 30 MPa, the quickstart's pressure, R_min 1 mm, 2 m/s, seed 1, at the
deep cut (3 mm) and, for the grain size and seeds, the shallow one (1.5 mm). `reference: "mean"` makes the
rows' mean the reference (seeds: no seed is finer than another).

Reference cases: the 8.5 in bit (configs/scenes/bit_8in_carthage.yaml) as shipped, on the quickstart's table
(tables/carthage_scratch_fine_side_flow.h5, decision 116), the quickstart (configs/scenes/quickstart.yaml),
which drills with the VARD tool and again without it (compare_without_vard), so every quickstart row
carries both, and the laboratory granite bit scene (configs/scenes/lab_bits_granite.yaml) at one of its points
where the bit cuts (the 11-cutter 13 mm bit at 5,500 lbf and 120 rpm, BHP 0)."""

BIT = "configs/scenes/bit_8in_carthage.yaml"
QS = "configs/scenes/quickstart.yaml"
# The bit scene as shipped: the quickstart's question (80 kN, 120 rpm, 30.3 MPa) on the table the quickstart
# reads. Intervals off so that the cost is the knob's own.
BIT_FIXED = ["model.interval=none"]
QS_FIXED = ["bit.model.interval=none", "bit.compare_tables=[]"]
# The error budget's table sources: the quickstart on another shipped table against the quickstart on a
# reference (None: the scene as shipped), each table named with its table scene so that the recipe matches.
# Each entry: (source name, how, sets of the compared run, sets of the reference run or None); a set list may
# be a function of the repository's root that makes the file its run reads and returns the sets.
def qs_on(table, scene):
    return ["bit.table=tables/" + table, "bit.table_scene=configs/scenes/" + scene, "bit.model.interval=none",
            "bit.compare_tables=[]"]


# The default table and its scene (decision 116: the fine scratches with the loose pile capped at the side-flow height).
DEFAULT_TABLE = "carthage_scratch_fine_side_flow.h5"
DEFAULT_TABLE_SCENE = "table_carthage_scratch_fine_side_flow.yaml"


# The shipped default table's scratches re-inverted at another force axis (decision 108: no DEM run): the drill
# scene's own table scene gives a copy of the shipped file the axis asked for.
def fine_table_at(ctx, points):
    """Copies the shipped default table under ctx["out"]/tables and returns the --set strings that make the
    quickstart read it re-inverted at `points` (a number or a preset name of grid.force.points)."""
    import os
    import shutil
    rel = os.path.join(ctx["out"], "tables", DEFAULT_TABLE.replace(".h5", "_{}.h5".format(points)))
    os.makedirs(os.path.join(ctx["root"], os.path.dirname(rel)), exist_ok=True)
    shutil.copyfile(os.path.join(ctx["root"], "tables", DEFAULT_TABLE), os.path.join(ctx["root"], rel))
    return ["bit.table=" + rel, "bit.table_scene=configs/scenes/" + DEFAULT_TABLE_SCENE,
            "bit.table_scene.output=" + rel,
            "bit.table_scene.grid.force={{from: 0.02 MN/m, to: 1 MN/m, points: {}, spacing: log}}".format(points)]


# The budget's grid row: the default table against its scratches at 129 points, under runs/fidelity.
FINE_GRID_POINTS = 129


def fine_grid_sets(root):
    return fine_table_at({"root": root, "out": "runs/fidelity"}, FINE_GRID_POINTS) + ["bit.model.interval=none",
                                                                                      "bit.compare_tables=[]"]


QS_TABLE_SOURCES = [
    ("table grid (the DEM table, 33 vs {} force points)".format(FINE_GRID_POINTS),
     "the quickstart on the shipped fine table (33 log force points) against the same scratches re-inverted at "
     "{} (decision 108; no DEM run)".format(FINE_GRID_POINTS),
     ["bit.model.interval=none", "bit.compare_tables=[]"], fine_grid_sets),
    ("DEM grain size (R_min 1 vs 0.5 mm)",
     "the quickstart on the R_min 1 mm table (tables/carthage_scratch.h5) against the 0.5 mm one, both with the pile "
     "kept",
     qs_on("carthage_scratch.h5", "table_carthage_scratch.yaml"),
     qs_on("carthage_scratch_fine.h5", "table_carthage_scratch_fine.yaml")),
    ("DEM grain size (R_min 0.5 vs 0.35 mm, 30 MPa)",
     "the quickstart at 30 MPa on the default recipe at R_min 0.35 mm (tables/carthage_scratch_fine_side_flow_r035.h5, "
     "its 30 MPa column only; decision 119) against the default table at 30 MPa",
     qs_on("carthage_scratch_fine_side_flow_r035.h5", "table_carthage_scratch_fine_side_flow_r035.yaml") +
     ["operation.bhp=30 MPa"],
     QS_FIXED + ["operation.bhp=30 MPa"]),
    ("broken rock (bonds keep their faces vs bare contacts, 30 MPa)",
     "the quickstart at 30 MPa on the default recipe on the rock whose broken bonds keep their faces "
     "(tables/carthage_scratch_fine_side_flow_faces.h5, its 30 MPa column only; decision 124: the same UCS, E and "
     "nu, a stronger broken state) against the default table at 30 MPa",
     qs_on("carthage_scratch_fine_side_flow_faces.h5", "table_carthage_scratch_fine_side_flow_faces.yaml") +
     ["operation.bhp=30 MPa"],
     QS_FIXED + ["operation.bhp=30 MPa"]),
    ("debris rule (pile capped vs flushed)",
     "the quickstart on the fine table made with the loose debris above the surface flushed "
     "(tables/carthage_scratch_fine_flushed.h5) against the default, which caps the pile at the side-flow height",
     qs_on("carthage_scratch_fine_flushed.h5", "table_carthage_scratch_fine_flushed.yaml"), None),
    ("debris rule (pile capped vs kept)",
     "the quickstart on the fine table made with the loose debris kept (tables/carthage_scratch_fine.h5, the default "
     "before decision 116) against the default, which caps the pile at the side-flow height",
     qs_on("carthage_scratch_fine.h5", "table_carthage_scratch_fine.yaml"), None),
]
BIT_FIGS = ["rop_m_per_h", "tob_N_m", "mse_teale_Pa", "settled_rop_m_per_h"]
LAB = "configs/scenes/lab_bits_granite.yaml"
LAB_FIXED = ["layouts=[../bits/lab_3.75in_11c_4b_13mm_br25.yaml]", "operating.wob=5500 lbf", "operating.rpm=120 rpm",
             "model.interval=none"]
LAB_FIGS = ["rop_m_per_h", "tob_N_m", "mse_teale_Pa"]
QS_FIGS = ["mean_rop_m_per_h", "tob_mean_N_m", "mse_Pa", "wob_amplitude_N", "without_vard_mean_rop_m_per_h",
           "vard_rop_gain"]

# A stated non-linear cutter law for the table-grid knob (a DEM table's force axis is not re-inverted finer yet):
# d = F_ref/(ζ ε) (F/F_ref)^1.5, ε = (120 MPa + 1.5 BHP) (V/1 m/s)^0.03, ζ = 0.6, over the DEM table's force
# range widened to 20 kN/m – 1 MN/m (25 mm at the top). Depth convex in force, as the DEM's is above its cut threshold.
SYNTH_LAW = """law:
  intrinsic_specific_energy: 120 MPa
  zeta: 0.6
  bhp_coefficient: 1.5
  speed_exponent: 0.03
  reference_speed: 1 m/s
  force_exponent: 1.5
  reference_force: 300 kN/m
  relative_spread: 0.03
"""


def synthetic_table(ctx, force_points, spacing="log", speed_points=9):
    """Makes (once) a synthetic table of the stated law with the given grid; returns its path."""
    import os
    import subprocess
    name = "law15_F{}{}_V{}".format(force_points, spacing, speed_points)
    d = os.path.join(ctx["root"], ctx["out"], "tables")
    os.makedirs(d, exist_ok=True)
    yaml = os.path.join(d, name + ".yaml")
    h5 = os.path.join(d, name + ".h5")
    if not os.path.exists(h5):
        with open(yaml, "w") as f:
            f.write("scene: synthetic_table\nname: {}\noutput: {}.h5\n{}axes:\n"
                    "  force: {{from: 20 kN/m, to: 1 MN/m, points: {}, spacing: {}}}\n"
                    "  speed: {{from: 0.05 m/s, to: 5 m/s, points: {}, spacing: log}}\n"
                    "  bhp: [0 MPa, 10 MPa, 20 MPa, 30 MPa, 50 MPa]\n".format(name, name, SYNTH_LAW, force_points,
                                                                          spacing, speed_points))
        subprocess.run([ctx["binary"], "run", yaml, "--out", os.path.join(d, name + "_run"), "--quiet", "--no-plots"],
                       cwd=ctx["root"], check=True, capture_output=True)
    return os.path.relpath(h5, ctx["root"])


# The DEM's reference case: one scratch of the shipped tables' model at the quickstart's pressure.
SCR = "configs/scenes/scratch_carthage_3mm.yaml"
SCR_FIXED = ["numerics.damping=relative", "loading.pressure=30 MPa"]
SCR_FIGS = ["mean_horizontal_force_N_per_m", "mean_thrust_N_per_m", "mean_vertical_force_N_per_m"]
SCR_COST = ["particles", "steps"]
SCR_NOTE = ("The figures are means over the cut with their standard errors in summary.json ({}); a row's error "
            "is significant only where it exceeds about twice that standard error. A change of the specimen's "
            "size or grain size makes a new packing, so those rows carry the packing's scatter too (the seeds "
            "study gives it).")


STUDIES = [
    # ---- bit ------------------------------------------------------------------------------------
    {
        "name": "bit_rings", "group": "bit", "quick": True,
        "title": "8.5 in bit: rings K (DEM table)",
        "scene": BIT, "fixed": BIT_FIXED, "knob": "model.rings",
        "values": [10, 25, 50, 150, 600, 2400],
        "figures": BIT_FIGS, "cost_keys": ["loaded_microseconds_per_point", "settled_milliseconds_per_point"],
        "note": "The process's wall time is mostly start-up and output; the bit model's own cost per operating point "
                "is in the last two columns before the figures. On the fine scratch table (33 force points) the settled "
                "ROP converges from K = 600 on (K = 150 is 2 % high on the capped-pile default, 12 % on the kept-pile table); on the earlier 4-point table (carthage_coarse.h5) it moved by up to 25 % from K to "
                "K without converging (the settled share's least-squares problem had several near-equal optima).",
    },
    {
        "name": "lab_rings", "group": "bit", "quick": True,
        "title": "3.75 in laboratory bit in Sierra White granite: rings K (5,500 lbf, 120 rpm, BHP 0)",
        "scene": LAB, "fixed": LAB_FIXED, "knob": "model.rings",
        "values": [10, 25, 50, 150, 600, 2400],
        "figures": LAB_FIGS, "cost_keys": ["loaded_microseconds_per_point"],
        "note": "The laboratory reference case: the 11-cutter 13 mm bit at the scene's heaviest WOB, where its cutters "
                "carry 171 kN/m and cut (at lighter WOB the granite table's cut threshold leaves nothing to converge). "
                "Its figures are of the coarse local-damping granite tables (docs/materials.md), not validated.",
    },
    {
        "name": "lab_interpolation", "group": "table", "quick": True,
        "title": "3.75 in laboratory bit in Sierra White granite: table interpolation (5,500 lbf, 120 rpm, BHP 0)",
        "scene": LAB, "fixed": LAB_FIXED, "knob": "model.interpolation",
        "values": ["multilinear", "monotone_cubic"],
        "figures": LAB_FIGS, "reference_row": 0,
        "note": "Two schemes, no 'finest': the monotone-cubic value against the multilinear one (the default). The "
                "granite tables have 4 force points, so the scheme matters more here than on the quickstart's 33.",
    },
    {
        "name": "bit_interpolation", "group": "table", "quick": True,
        "title": "8.5 in bit: table interpolation (DEM table)",
        "scene": BIT, "fixed": BIT_FIXED, "knob": "model.interpolation",
        "values": ["multilinear", "monotone_cubic"],
        "figures": BIT_FIGS, "reference_row": 0,
        "note": "Two schemes, no 'finest': the error column is the monotone-cubic value against the multilinear one "
                "(the default), the interpolation error the intervals add.",
    },
    {
        "name": "table_force_points_log", "group": "table", "quick": True,
        "title": "8.5 in bit: table force points (log spacing, synthetic law n = 1.5)",
        "scene": BIT, "fixed": ["model.interval=none"], "knob": "force points (log)",
        "values": [4, 6, 8, 16, 32, 128],
        "sets": lambda v, ctx: ["table=" + synthetic_table(ctx, v, "log")],
        "figures": BIT_FIGS,
        "note": "MSE does not move: the law's drag is ε times its depth exactly, so MSE is ε at any grid.",
    },
    {
        "name": "table_force_points_linear", "group": "table", "quick": False,
        "title": "8.5 in bit: table force points (linear spacing, synthetic law n = 1.5)",
        "scene": BIT, "fixed": ["model.interval=none"], "knob": "force points (linear)",
        "values": [4, 6, 8, 16, 32, 128],
        "sets": lambda v, ctx: ["table=" + synthetic_table(ctx, v, "linear")],
        "reference_study": ("table_force_points_log", 128),
        "figures": BIT_FIGS,
    },
    {
        "name": "table_speed_points", "group": "table", "quick": False,
        "title": "8.5 in bit: table speed points (log, synthetic law n = 1.5, 32 force points)",
        "scene": BIT, "fixed": ["model.interval=none"], "knob": "speed points (log)",
        "values": [2, 3, 5, 9, 17],
        "sets": lambda v, ctx: ["table=" + synthetic_table(ctx, 32, "log", v)],
        "figures": BIT_FIGS,
    },
    {
        "name": "table_force_presets", "group": "table", "quick": True,
        "title": "quickstart: the scratch table's force-axis presets (grid.force.points; the shipped fine table re-inverted)",
        "scene": QS, "fixed": QS_FIXED, "knob": "grid.force.points",
        "values": ["coarse", 17, "default", 65, "fine"],
        "sets": lambda v, ctx: fine_table_at(ctx, v),
        "figures": QS_FIGS,
        "note": "coarse 9, default 33, fine 129 log points from 0.02 to 1 MN/m (decision 114), with 17 and 65 between. "
                "Each row re-inverts the shipped fine table's 64 scratches at that axis (milliseconds, no DEM run), "
                "so the wall time is the quickstart's own.",
    },
    {
        "name": "drill_rings", "group": "bit", "quick": True,
        "title": "quickstart: bit rings K",
        "scene": QS, "fixed": QS_FIXED, "knob": "bit.model.rings",
        "values": ["coarse", "default", "fine"],
        "figures": QS_FIGS,
    },
    {
        "name": "drill_interpolation", "group": "table", "quick": True,
        "title": "quickstart: table interpolation",
        "scene": QS, "fixed": QS_FIXED, "knob": "bit.model.interpolation",
        "values": ["multilinear", "monotone_cubic"],
        "figures": QS_FIGS, "reference_row": 0,
        "note": "Two schemes, no 'finest': the error column is the monotone-cubic value against the multilinear one "
                "(the default).",
    },
    {
        "name": "drill_surface", "group": "bit", "quick": False,
        "title": "quickstart: bit response-surface points (WOB x rpm), the string's look-up of the bit",
        "scene": QS, "fixed": QS_FIXED, "knob": "surface points (WOB x rpm)",
        "values": ["11x8", "21x15", "41x30", "81x60"],
        "sets": lambda v, ctx: ["bit.surface.wob={{from: 0 kN, to: 200 kN, points: {}}}".format(v.split("x")[0]),
                                "bit.surface.rpm={{from: 12 rpm, to: 300 rpm, points: {}}}".format(v.split("x")[1])],
        "figures": QS_FIGS,
    },
    # ---- string ---------------------------------------------------------------------------------
    {
        "name": "string_elements", "group": "string", "quick": True,
        "title": "quickstart: string elements (solver.element_factor, rtol 1e-4)",
        "scene": QS, "fixed": QS_FIXED, "knob": "solver.element_factor",
        "values": [0.25, 0.5, 1, 2, 4],
        "figures": QS_FIGS,
    },
    {
        "name": "string_rtol", "group": "string", "quick": True,
        "title": "quickstart: ODE relative tolerance (solver.rtol, elements x1)",
        "scene": QS, "fixed": QS_FIXED, "knob": "solver.rtol",
        "values": ["1e-2", "1e-3", "1e-4", "1e-5", "1e-6", "1e-7"],
        "figures": QS_FIGS,
    },
    {
        "name": "string_preset", "group": "string", "quick": True,
        "title": "quickstart: string presets (solver.preset: rtol and elements together)",
        "scene": QS, "fixed": QS_FIXED, "knob": "solver.preset",
        "values": ["coarse", "default", "fine"],
        "figures": QS_FIGS,
    },
    # ---- DEM: the UCS test of the default material (the calibration's reference case) -------------
    {
        "name": "ucs_preset", "group": "dem", "quick": True,
        "title": "UCS test of the default material: fidelity preset (timestep safety and platen speed; R_min 1.4 mm)",
        "scene": "configs/scenes/ucs_carthage.yaml", "fixed": [], "knob": "fidelity",
        "values": ["coarse", "default", "fine"],
        "figures": ["ucs_Pa", "youngs_modulus_Pa", "poisson_ratio"], "cost_keys": ["particles", "steps", "loop_seconds"],
        "note": "coarse: timestep safety 0.9, platen 0.1 m/s; default 0.8, 0.05 m/s; fine 0.5, 0.025 m/s (the "
                "platen speed is the knob that matters: a quasi-static test needs it slow against the specimen's "
                "wave transit). One packing (seed 1).",
    },
    {
        "name": "ucs_grain_size", "group": "dem", "quick": True,
        "title": "UCS test of the default material: grain size R_min (default preset)",
        "scene": "configs/scenes/ucs_carthage.yaml", "fixed": [], "knob": "specimen.radius_min",
        "values": ["1.4 mm", "1 mm", "0.7 mm", "0.5 mm"],
        "figures": ["ucs_Pa", "youngs_modulus_Pa", "poisson_ratio"], "cost_keys": ["particles", "steps", "loop_seconds"],
        "note": "Each row a new packing of the 50 x 100 mm specimen (its scatter is part of each row's error). The bond "
                "strengths are held fixed, so the UCS of a bonded-particle model drifts with R_min as "
                "docs/dem_calibration.md shows; the calibration is made at a stated R_min for that reason.",
    },
    # ---- DEM (the scratch that makes the shipped tables) ---------------------------------------
    {
        "name": "dem_grain_size", "group": "dem", "quick": False,
        "title": "scratch 1.5 mm, 30 MPa: grain size R_min",
        "scene": SCR, "fixed": SCR_FIXED + ["loading.depth=1.5 mm"], "knob": "specimen.radius_min",
        "values": ["1.4 mm", "1 mm", "0.7 mm", "0.5 mm"],
        "figures": SCR_FIGS, "cost_keys": SCR_COST,
        "note": SCR_NOTE.format("F_h about ±6 %, the thrust ±10–20 %"),
    },
    {
        "name": "dem_specimen_depth", "group": "dem", "quick": True,
        "title": "scratch 3 mm, 30 MPa: specimen depth (length 150 mm)",
        "scene": SCR, "fixed": SCR_FIXED, "knob": "specimen.depth",
        "values": ["15 mm", "20 mm", "30 mm", "45 mm", "60 mm"],
        "figures": SCR_FIGS, "cost_keys": SCR_COST,
        "note": SCR_NOTE.format("F_h about ±6 %, the thrust ±10 %"),
    },
    {
        "name": "dem_specimen_length", "group": "dem", "quick": True,
        "title": "scratch 3 mm, 30 MPa: specimen length (depth 30 mm, 80 mm of cut)",
        "scene": SCR, "fixed": SCR_FIXED, "knob": "specimen.length",
        "values": ["120 mm", "150 mm", "200 mm", "300 mm"],
        "figures": SCR_FIGS, "cost_keys": SCR_COST,
        "note": SCR_NOTE.format("F_h about ±6 %, the thrust ±10 %"),
    },
    {
        "name": "dem_cut_length", "group": "dem", "quick": False,
        "title": "scratch 3 mm, 30 MPa: simulated time (cut length at 2 m/s; specimen 400 x 30 mm)",
        "scene": SCR, "fixed": SCR_FIXED + ["specimen.length=400 mm"], "knob": "stop.duration",
        "values": ["0.01 s", "0.02 s", "0.04 s", "0.08 s", "0.16 s"],
        "figures": SCR_FIGS, "cost_keys": SCR_COST,
        "note": SCR_NOTE.format("which shrink as the cut lengthens") +
                " Every row is the same specimen; the shorter cuts are the longer cut's first part.",
    },
    {
        "name": "dem_timestep_safety", "group": "dem", "quick": True,
        "title": "scratch 3 mm, 30 MPa: timestep safety (fraction of the critical step)",
        "scene": SCR, "fixed": SCR_FIXED, "knob": "numerics.timestep_safety",
        "values": [0.95, 0.8, 0.6, 0.4, 0.25],
        "figures": SCR_FIGS, "cost_keys": SCR_COST,
        "note": SCR_NOTE.format("F_h about ±6 %, the thrust ±10 %") +
                " The packing is the same in every row; a different step is a different trajectory of a chaotic "
                "system, so the rows also differ by about the run's own standard error.",
    },
    {
        "name": "dem_seeds_deep", "group": "dem", "quick": True,
        "title": "scratch 3 mm, 30 MPa: specimen seed",
        "scene": SCR, "fixed": SCR_FIXED, "knob": "material.seed",
        "values": [1, 2, 3, 4, 5, 6], "reference": "mean",
        "figures": SCR_FIGS, "cost_keys": SCR_COST,
        "note": "Each row is one packing; the error column is the row's distance from the mean of the six. The "
                "standard deviation over seeds (below) is what one seed's figure is uncertain by; a table point "
                "with n seeds carries it over √n.",
    },
    {
        "name": "dem_seeds_shallow", "group": "dem", "quick": False,
        "title": "scratch 1.5 mm, 30 MPa: specimen seed",
        "scene": SCR, "fixed": SCR_FIXED + ["loading.depth=1.5 mm"], "knob": "material.seed",
        "values": [1, 2, 3, 4, 5, 6], "reference": "mean",
        "figures": SCR_FIGS, "cost_keys": SCR_COST,
        "note": "As the deep cut's seeds, at the shallow cut.",
    },
    {
        "name": "dem_dissipation", "group": "dem", "quick": False,
        "title": "scratch 3 mm, 30 MPa: the dissipation (kind and parameter)",
        "scene": SCR, "fixed": ["loading.pressure=30 MPa"], "knob": "numerics",
        "values": ["relative 0.5", "relative 0.7", "relative 0.9", "dashpots 0.2", "dashpots 0.3", "dashpots 0.7"],
        "sets": lambda v, ctx: (["numerics.damping=relative", "numerics.local_damping=" + v.split()[1]]
                                if v.startswith("relative") else
                                ["numerics.damping=dashpots", "numerics.restitution=" + v.split()[1]]),
        "figures": SCR_FIGS, "cost_keys": SCR_COST, "reference_row": 1,
        "note": "A physical choice rather than a fidelity knob (docs/dem.md, \"Dissipation\"): the error column is "
                "each setting's distance from the shipped tables' (relative α 0.7). Both kinds damp only relative "
                "motion (frame-invariant).",
    },
]
