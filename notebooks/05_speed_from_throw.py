# ---
# jupyter:
#   jupytext:
#     formats: ipynb,py:percent
#     text_representation:
#       extension: .py
#       format_name: percent
#   kernelspec:
#     display_name: pedthrow (Python 3.11)
#     language: python
#     name: pedthrow
# ---

# %% [markdown]
# # 05 · Impact speed from a measured throw distance, with an honest uncertainty range
#
# **Paper section.** Brach (EVU 2016), *Introduction*: "reconstruction uncertainty is a matter
# of how closely the model's parameters match the specific accident being reconstructed". This
# notebook goes beyond the paper: it uses the Type II model the other way round.
#
# **Question.** A child was thrown 18.76 m by a OneBox vehicle (the throw of Appendix B). How
# fast was the vehicle going, given what we do and do not know about the impact and the road?
#
# **Model.** The enhanced Han–Brach model solved for the impact speed
# (`pedthrow.reconstruct.reconstruct`): every input may be a fixed value or a range; a seeded
# Monte Carlo draws the inputs and solves every sample at once; samples with no physical
# solution are counted by reason. The Type I formulas (Toor–Araszewski Eq 8; Searle's minimum and
# maximum speeds) are shown on the same axis. The ranges below are this notebook's
# illustration, not the paper's: a reconstructionist replaces them with what fits the accident.
#
# **Produces.** `figures/ext_speed_from_throw.{png,pdf,csv}` (speed histogram with the
# percentile band and the Type I marks) and `figures/ext_speed_sensitivity.{png,pdf,csv}`
# (tornado chart); the checks table `figures/checks/05_speed_from_throw.csv`. Runs in a few
# seconds.

# %% tags=["parameters"]
vehicle: str = "OneBox"  # vehicle preset from data/vehicles.csv
pedestrian: str = "child6"  # pedestrian preset from data/pedestrians.csv
throw_distance_m: str = "18.76"  # measured throw distance, m (or a range, e.g. normal:18.76:0.2)
restitution: str = "0:0.3"  # e: V, LOW:HIGH, tri:LOW:MODE:HIGH or normal:MEAN:SD
impulse_ratio: str = "0:0.1"  # mu (f_pc)
ground_drag: str = "0.45:0.75"  # f_p, pedestrian-ground drag
grille_angle_deg: str = "0:10"  # launch-surface slope from vertical, deg
launch_height_m: str = "0.6:0.7"  # launch height h, m
samples: int = 200000  # Monte Carlo samples
seed: int = 1  # seed of the random generator
assert_against_paper: bool = True  # assert the checks when the parameters are the paper's own
figures_dir: str = ""  # output folder for figures and checks; empty means the project's figures/

# %%
import matplotlib.pyplot as plt
import numpy as np
import pandas as pd
from IPython.display import Markdown, display

from pedthrow import checks, data, params, plotting
from pedthrow.reconstruct import parse_distribution, reconstruct, sensitivity

run_case = params.notebook_case(
    "05_speed_from_throw",
    vehicle=vehicle,
    pedestrian=pedestrian,
    throw_distance_m=str(throw_distance_m),
    restitution=str(restitution),
    impulse_ratio=str(impulse_ratio),
    ground_drag=str(ground_drag),
    grille_angle_deg=str(grille_angle_deg),
    launch_height_m=str(launch_height_m),
    samples=samples,
    seed=seed,
)
paper_case = run_case.paper
veh, ped = data.vehicle(vehicle), data.pedestrian(pedestrian)
params.require(veh, ("mass_kg", "decel_g", "contact_distance_m"), "vehicle", "05")
params.require(ped, ("mass_kg",), "pedestrian", "05")
display(Markdown(run_case.note or "The paper's case: the checks at the end are asserted."))
out_dir = plotting.figures_dir(figures_dir)
inputs = dict(
    vehicle_mass=veh.get("mass_kg"),
    pedestrian_mass=ped.get("mass_kg"),
    impact_angle=parse_distribution(grille_angle_deg).scaled(np.pi / 180),
    restitution=parse_distribution(restitution),
    impulse_ratio=parse_distribution(impulse_ratio),
    ground_drag=parse_distribution(ground_drag),
    launch_height=parse_distribution(launch_height_m),
    vehicle_decel=veh.get("decel_g"),
    contact_distance=veh.get("contact_distance_m"),
)
measured = parse_distribution(throw_distance_m)
result = reconstruct(measured, **inputs, samples=samples, seed=seed, progress=False)
p = result.percentiles
display(
    Markdown(
        f"**Impact speed: {p[50]:.1f} km/h (median), {p[5]:.1f} to {p[95]:.1f} km/h (5th to 95th "
        f"percentile)** from {result.samples} samples, seed {result.seed}; "
        f"{result.samples_without_solution} without a physical solution"
        + (
            ""
            if not result.reasons
            else ": " + "; ".join(f"{n} {k}" for k, n in result.reasons.items())
        )
        + "."
    )
)
pd.DataFrame(
    {"input": list(result.inputs), "as given": [d.describe() for d in result.inputs.values()]}
)

# %% [markdown]
# ## The speed distribution, with the Type I formulas on the same axis

# %%
f = result.formulas
with plotting.style():
    fig, ax = plt.subplots()
    speeds = result.speed_kmh[result.valid]
    counts, edges, _ = ax.hist(speeds, bins=80, color="C0", alpha=0.6, label="Type II, Monte Carlo")
    ax.axvspan(
        p[5], p[95], color="C0", alpha=0.12, label=f"5th–95th percentile, {p[5]:.1f}–{p[95]:.1f}"
    )
    ax.axvline(p[50], color="C0", lw=2, label=f"median {p[50]:.1f} km/h")
    ax.axvline(
        f["toor_araszewski_kmh"],
        color="k",
        ls="--",
        label=f"Toor–Araszewski {f['toor_araszewski_kmh']:.1f} km/h",
    )
    ax.axvline(
        f["searle_min_kmh"], color="C3", ls=":", label=f"Searle min {f['searle_min_kmh']:.1f}"
    )
    ax.axvline(
        f["searle_max_kmh"], color="C3", ls="-.", label=f"Searle max {f['searle_max_kmh']:.1f}"
    )
    ax.set(
        xlabel="impact speed, km/h",
        ylabel="samples",
        title=f"{vehicle}, {pedestrian}: throw distance {measured.describe('m')}",
    )
    ax.legend(loc="upper right", fontsize=8)
    hist = pd.DataFrame({"bin_low_kmh": edges[:-1], "bin_high_kmh": edges[1:], "samples": counts})
    marks = pd.DataFrame(
        {
            "bin_low_kmh": [np.nan] * 6,
            "bin_high_kmh": np.nan,
            "samples": np.nan,
            "mark": ["p05", "p50", "p95", "toor_araszewski", "searle_min", "searle_max"],
            "speed_kmh": [
                p[5],
                p[50],
                p[95],
                f["toor_araszewski_kmh"],
                f["searle_min_kmh"],
                f["searle_max_kmh"],
            ],
        }
    )
    plotting.save_figure(fig, "ext_speed_from_throw", pd.concat([hist, marks]), out_dir)
    plt.show()
lo, hi = f["searle_friction"]
display(Markdown(f"Searle's friction: {lo:.3f} (minimum speed) to {hi:.3f} (maximum speed)."))

# %% [markdown]
# Searle's bounds use the pedestrian–ground friction's 5th and 95th percentiles (printed below
# the figure); Toor–Araszewski needs only the distance. Neither says anything about
# the vehicle's front, the impact, or the child, which is what the Type II interval adds.
#
# ## Which input moves the speed most
#
# Each bar: the speed with one input at its 5th and 95th percentile and all others at their
# medians. Spearman's rank correlation over the Monte Carlo samples gives the same order.

# %%
sens = sensitivity(result)
with plotting.style():
    fig, ax = plt.subplots(figsize=(7.0, 3.6))
    mid = p[50]
    for i, r in enumerate(sens.itertuples()):
        ax.barh(i, r.speed_kmh_at_low - mid, left=mid, color="C1", alpha=0.8)
        ax.barh(i, r.speed_kmh_at_high - mid, left=mid, color="C0", alpha=0.8)
    ax.set_yticks(
        range(len(sens)),
        [f"{n} (ρ = {r:+.2f})" for n, r in zip(sens.input, sens.spearman, strict=True)],
    )
    ax.invert_yaxis()
    ax.axvline(mid, color="k", lw=0.8)
    ax.set(
        xlabel="impact speed, km/h (orange: input at its 5th percentile, blue: at its 95th)",
        title="Sensitivity of the impact speed",
    )
    plotting.save_figure(fig, "ext_speed_sensitivity", sens, out_dir)
    plt.show()
sens.round(3)

# %% [markdown]
# ## Checks
#
# Run with the paper's own point values (Appendix B: e = 0.069, μ = 0, f_p = 0.60, γ = 0,
# h = 0.666 m), the reconstruction must return Appendix B's speed, 50 km/h, for its 18.76 m
# throw; and the ranges above must contain it.

# %%
sheet_b = {r["key"]: r["printed"] for r in data.sheet("appendix_b")}
point = reconstruct(
    float(sheet_b["throw_distance"]),
    vehicle_mass=float(sheet_b["vehicle_mass"]),
    pedestrian_mass=float(sheet_b["pedestrian_mass"]),
    impact_angle=np.radians(float(sheet_b["impact_angle_deg"])),
    restitution=float(sheet_b["restitution"]),
    impulse_ratio=float(sheet_b["impulse_ratio"]),
    ground_drag=float(sheet_b["ground_drag"]),
    launch_height=float(sheet_b["launch_height"]),
    vehicle_decel=float(sheet_b["vehicle_decel"]),
    samples=1,
    seed=0,
)
rows = [
    checks.check_within(
        "Appendix B speed from its throw distance (point values), ±0.1 km/h",
        "49.9",
        "50.1",
        point.percentiles[50],
        unit="km/h",
    ),
    checks.claim(
        "Appendix B speed (50 km/h) inside the 5th–95th percentile interval",
        bool(p[5] <= float(sheet_b["speed_kmh"]) <= p[95]),
        "",
    ),
    checks.claim(
        "every sample without a solution is counted",
        result.samples_without_solution == int(np.isnan(result.speed_kmh).sum())
        and sum(result.reasons.values()) == result.samples_without_solution,
        "",
    ),
]
check_table = checks.table(rows)
checks.save_checks(check_table, "05_speed_from_throw", out_dir)
check_table.drop(columns="expected")

# %%
if assert_against_paper and paper_case:
    checks.assert_expected(check_table)
else:
    display(
        Markdown(run_case.note or "`assert_against_paper` is off: the checks are not asserted.")
    )

# %% [markdown]
# ## Try it
#
# (Any change makes this "not the paper's case": the checks are then shown, not asserted.)
#
# * Narrow `ground_drag` to `"0.55:0.65"` (a well-characterised road surface): how much does
#   the interval shrink, and which input now tops the tornado chart?
# * Give the measurement its own uncertainty, `throw_distance_m = "normal:18.76:0.3"`: does a
#   ±0.3 m tape measurement matter next to the restitution's range?
# * Widen `restitution` to `"0:1"`: a more elastic impact throws the child farther, so the same
#   18.76 m needs less speed and the interval reaches far lower. Compare it with Searle's bounds.
