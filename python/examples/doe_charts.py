"""Thesis figures 6.5 and 6.8 in matplotlib, from vjsynth sweeps.

Figure 6.5: the maximum undesired rotation of a P1P1 joint (variation 3) against contact radius
and translation angle; figure 6.8: of a P2P2 joint against radius, angle and the channel width
ratio ch1/ch2. The thesis's levels and joint units (channels of width 1), so the sweep evaluates
the same joints as `vjsynth doe`. Each panel is a main-effect plot: the mean rotation over the
other factors at each level of one factor, as the thesis's designed-experiment figures show it.

    python3 doe_charts.py OUT_DIR      # writes OUT_DIR/figure_6_5.png, figure_6_8.png and main_effects.json
"""
import json
import pathlib
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

import vjsynth  # noqa: E402

# The study's levels (thesis section 6.3: figures 6.5 and 6.8).
STUDIES = {
    "figure_6_5": ("P1P1", {"radius": [0.05, 0.10, 0.15], "theta": [50.0, 60.0, 70.0]}),
    "figure_6_8": ("P2P2", {"radius": [0.05, 0.10, 0.15], "theta": [60.0, 70.0, 80.0], "ch1": [0.75, 1.0, 1.25]}),
}
LABELS = {"radius": "contact radius [channel widths]", "theta": "translation angle [deg]", "ch1": "width ratio ch1/ch2"}


def unit_spec():
    """A spec in the thesis's joint units: both channels of width 1 (so ch1 is the ratio)."""
    return vjsynth.Spec.from_dict({
        "name": "thesis_doe",
        "theta_deg": 60,
        "types": ["P1P1", "P2P2"],
        "channels": {"ch1": {"min": 1, "max": 1}, "ch2": {"min": 1, "max": 1}},
        "radius": {"min": 0.05, "max": 0.15},
        "max_size": 10,
        "loads": [{"name": "push", "force": [0, -1], "moment": 0, "point": [0, 0]}],
        "materials": {"pin": {"E": 210000, "nu": 0.3, "allowable_pressure": 1500, "allowable_shear": 250},
                      "link": {"E": 200000, "nu": 0.29, "allowable_pressure": 1200}},
        "thickness": 1,
    })


def main_effects(sweep, factors):
    """factor -> mean rotation [deg] at each level, over the points that could be built."""
    ok = sweep.built & ~sweep.blocked
    out = {}
    for name, levels in factors.items():
        column = sweep.values(name)
        out[name] = [float(np.mean(sweep.rotation_deg[ok & (column == level)])) for level in levels]
    return out


def draw(path, title, factors, effects):
    fig, axes = plt.subplots(1, len(factors), figsize=(4.2 * len(factors), 3.6), sharey=True, constrained_layout=True)
    for ax, (name, levels) in zip(np.atleast_1d(axes), factors.items()):
        ax.plot(levels, effects[name], "o-", color="tab:blue")
        ax.axhline(np.mean(effects[name]), color="grey", lw=0.8, ls="--")
        ax.set_xlabel(LABELS[name])
        ax.set_xticks(levels)
        ax.grid(alpha=0.3)
    np.atleast_1d(axes)[0].set_ylabel("mean max undesired rotation [deg]")
    fig.suptitle(title)
    fig.savefig(path, dpi=120)
    plt.close(fig)


def main(out_dir):
    out = pathlib.Path(out_dir)
    out.mkdir(parents=True, exist_ok=True)
    spec = unit_spec()
    results = {}
    for figure, (joint, factors) in STUDIES.items():
        s = vjsynth.sweep(spec, factors, types=[joint])
        effects = main_effects(s, factors)
        results[figure] = {"type": joint, "levels": factors, "mean_rotation_deg": effects}
        draw(out / f"{figure}.png", f"{joint}: main effects on the maximum undesired rotation\n"
             f"(thesis {figure.replace('_', ' ', 1).replace('_', '.')}; dashed: the mean of all runs)",
             factors, effects)
    (out / "main_effects.json").write_text(json.dumps(results, indent=2) + "\n")
    print(f"wrote {out / 'figure_6_5.png'}, {out / 'figure_6_8.png'} and {out / 'main_effects.json'}")


if __name__ == "__main__":
    main(sys.argv[1] if len(sys.argv) > 1 else "out/python_doe")
