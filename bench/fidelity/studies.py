"""The knobs the fidelity study turns (bench/fidelity/fidelity_study.py). Values run cheapest first,
finest last; the finest is the reference unless `exact` gives the true value of a figure.

The DEM knobs (R_min, specimen size, timestep safety, seeds) are studied by bench/dem/ and the cut scene's
presets (docs/dem_calibration.md, docs/cutting.md); they are not repeated here because one point costs minutes."""

STUDIES = [
    {
        "name": "bit_rings",
        "title": "8.5 in bit: rings K",
        "scene": "configs/scenes/bit_8in_carthage.yaml",
        "knob": "model.rings",
        "values": [10, 25, 50, 150, 600],
        "figures": ["rop_m_per_h", "tob_N_m", "mse_rotary_Pa", "ring_rop_cv"],
    },
    {
        "name": "drill_tolerance",
        "title": "quickstart drill: ODE tolerance preset",
        "scene": "configs/scenes/quickstart.yaml",
        "knob": "solver.preset",
        "fixed": ["time.duration=10s", "time.steady_after=4s"],
        "values": ["coarse", "default", "fine"],
        "figures": ["mean_rop_m_per_h", "wob_amplitude_N", "vard_transmissibility", "stick_slip_severity"],
    },
]
