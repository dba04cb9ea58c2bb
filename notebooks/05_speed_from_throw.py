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
# # 05 · Impact speed from a measured throw distance: admissible samples, percentiles, bounds
#
# **Paper section.** Brach (EVU 2016), *Introduction*: "reconstruction uncertainty is a matter
# of how closely the model's parameters match the specific accident being reconstructed". This
# notebook goes beyond the paper: it uses the Type II model the other way round.
#
# **Question** (the default parameters, the paper's case). A child was thrown 18.76 m by a
# OneBox vehicle (the throw of Appendix B). How fast was the vehicle going, given what we do and
# do not know about the impact and the road? The case a run computes is stated under the next
# cell; every number and sentence in the outputs is that case's.
#
# **Model.** The enhanced Han–Brach model solved for the impact speed
# (`pedthrow.analysis.reconstruct.reconstruct`): every input may be a fixed value or a range; a
# seeded
# Monte Carlo draws the inputs and solves every sample at once. Samples with no admissible
# solution are counted by reason. For a forward projection (the paper's case is one) or an
# unknown one, where μ is a friction, pedthrow's default rejects every sample whose impulse
# ratio μ exceeds the critical ratio μ_c (tangential sliding would reverse; the paper's own
# regime is μ ≤ μ_c); for a wrap, where μ is an effective value, pedthrow's default keeps
# them and reports the share the rule would reject (pedthrow's rule, stated in
# `pedthrow.analysis.plausibility.RULES`). This notebook chooses with its parameter
# `allow_sliding_reversal`: `False` (the notebook's default) rejects them whatever the
# projection, a wrap included, `True` keeps them; the run says which it did.
# The 5th–95th percentiles are the stated input ranges propagated through the model (inputs
# drawn independently, model assumed exact), conditional on admissibility: once samples are
# rejected, the accepted inputs are neither independent nor distributed as stated. They are
# **not a confidence interval**; the deterministic
# bounds over the input box come from constrained optimisation
# (`pedthrow.analysis.reconstruct.speed_bounds`). Searle's formula bounds the pedestrian's
# *projection* speed; for a forward projection (not for a wrap) it converts to an impact speed.
# The model covers wrap and forward projection only (not fender vault, roof vault, somersault or
# carry).
#
# **Produces.** `figures/ext_speed_from_throw.{png,pdf,csv}` (speed histogram with the
# percentile band, the bounds and the Type I marks) and
# `figures/ext_speed_sensitivity.{png,pdf,csv}` (tornado chart); the checks table
# `figures/checks/05_speed_from_throw.csv`. Runs in a few seconds.

# %% tags=["parameters"]
vehicle: str = "OneBox"  # vehicle preset from data/vehicles.csv
pedestrian: str = "child6"  # pedestrian preset from data/pedestrians.csv
throw_distance_m: str = "18.76"  # measured throw distance, m (or a range, e.g. normal:18.76:0.2)
restitution: str = "0:0.3"  # e: V, LOW:HIGH, tri:LOW:MODE:HIGH or normal:MEAN:SD
impulse_ratio: str = "0:0.1"  # mu (f_pc)
ground_drag: str = "0.40:0.75"  # f_p, pedestrian-ground drag
grille_angle_deg: str = "0:10"  # launch-surface slope from vertical, deg
launch_height_m: str = "0.6:0.7"  # launch height h, m
allow_sliding_reversal: bool = False  # keep samples with mu above the critical ratio mu_c
samples: int = 200000  # Monte Carlo samples
seed: int = 1  # seed of the random generator
assert_against_paper: bool = True  # assert the checks when the parameters are the paper's own
figures_dir: str = ""  # output folder for figures and checks; empty means the project's figures/

# %%
import matplotlib.pyplot as plt
import numpy as np
import pandas as pd
from IPython.display import Markdown, display

from pedthrow import data
from pedthrow.analysis.reconstruct import (
    INTERVAL_MEANING,
    REASON_REVERSAL,
    XATOL,
    parse_distribution,
    reconstruct,
    sensitivity,
    sensitivity_in_units,
    speed_at_medians,
    speed_bounds,
)
from pedthrow.model import formulas
from pedthrow.notebook import params
from pedthrow.notebook.figure import saved_figure
from pedthrow.notebook.geometry import default_range_conflicts
from pedthrow.paper import checks
from pedthrow.present import plotting
from pedthrow.present.casereport import bounds_input_rows, labels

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
    allow_sliding_reversal=allow_sliding_reversal,
    samples=samples,
    seed=seed,
)
paper_case = run_case.paper
# presets by their canonical names ("onebox" is "OneBox"), as the titles name them
vehicle, pedestrian = run_case.resolved("vehicle", "pedestrian")
veh, ped = data.vehicle(vehicle), data.pedestrian(pedestrian)
params.require(veh, ("mass_kg", "decel_g", "contact_distance_m"), "vehicle", "05")
params.require(ped, ("mass_kg",), "pedestrian", "05")
display(Markdown(run_case.note or "The paper's case: the checks at the end are asserted."))
# a geometry range left at its default (the paper's OneBox and child6) that the run's own
# vehicle or pedestrian contradicts: said first, in bold (the run summary quotes it)
conflicts = default_range_conflicts(run_case, {"vehicle": veh, "pedestrian": ped})
range_note = "\n".join(f"Warning: {c.short()} (see notebook 05)." for c in conflicts)
if conflicts:
    display(Markdown("\n\n".join(c.warning() for c in conflicts)))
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
result = reconstruct(
    measured,
    **inputs,
    allow_sliding_reversal=allow_sliding_reversal,
    bonnet_edge_height=veh.get("ble_height_m"),
    samples=samples,
    seed=seed,
    progress=False,
)
bounds = speed_bounds(result)
p, se = result.percentiles, result.percentile_se
display(
    Markdown(
        f"**Impact speed: median {p[50]:.1f} km/h, 5th to 95th percentile {p[5]:.1f} to "
        f"{p[95]:.1f} km/h** (Monte Carlo standard errors {se[5]:.2f}, {se[50]:.2f}, "
        f"{se[95]:.2f} km/h); **bounds over the input box {bounds.speed_kmh_min:.1f} to "
        f"{bounds.speed_kmh_max:.1f} km/h** ({params.case_label(vehicle, pedestrian)}, throw "
        f"distance {measured.describe('m')}). Projection: **{result.projection.kind}** "
        f"({result.projection.reason}). {result.samples} samples, seed {result.seed}.\n\n"
        f"*What the percentiles mean:* {INTERVAL_MEANING}."
    )
)
display(
    Markdown(
        "**Warnings for this case:**\n\n" + "\n".join(f"* {w}" for w in result.warnings)
        if result.warnings
        else "No warnings for this case."
    )
)

# %% [markdown]
# ## The priors, and where each comes from
#
# Each range either cites the paper or is marked illustrative: a reconstructionist replaces
# the illustrative ones with what the scene and the vehicle say.

# %%
priors = pd.DataFrame(
    [
        ("throw_distance", throw_distance_m, "Appendix B row s_p (18.76 m at 50 km/h)"),
        (
            "restitution",
            restitution,
            "Brach's e for this pair to match Eq 8: 0.220 to 0.069 (0° grille), 0.175 to 0.008 "
            "(10°), text of the OneBox section; the upper end 0.3 is an illustrative margin",
        ),
        (
            "impulse_ratio",
            impulse_ratio,
            "text: μ 'approximately zero for all results'; the upper end 0.1 is illustrative",
        ),
        (
            "ground_drag",
            ground_drag,
            "Brach's fitted mean f_p = 0.42 (text) and the 0.6 used for this pair (text, Appendix "
            "B); the upper end 0.75 is illustrative",
        ),
        (
            "grille_angle_deg",
            grille_angle_deg,
            "text: 0° and 10° 'bracket the vehicle's frontal slope at the contact area'",
        ),
        (
            "launch_height_m",
            launch_height_m,
            "around the child's cg 0.666 m (text, Appendix B); the ±5 cm is illustrative",
        ),
    ],
    columns=["input", "range", "source"],
)
# a range set for this run is this run's, not the source's; a default range was chosen for the
# paper's vehicle and pedestrian, not for another pair
parameter_of = {"throw_distance": "throw_distance_m"}  # input -> parameter name
pair = ("vehicle", "pedestrian")
paper_pair = params.case_label(
    *(run_case.changed.get(n, (v, v))[1] for n, v in zip(pair, (vehicle, pedestrian), strict=True))
)
other_pair = (
    ""
    if paper_pair == params.case_label(vehicle, pedestrian)
    else (
        f"the default, chosen for the paper's {paper_pair}, not for this run's "
        f"{params.case_label(vehicle, pedestrian)}: "
    )
)
priors["source"] = [
    f"set for this run; the default {run_case.changed[n][1]}: {src}"
    if (n := parameter_of.get(i, i)) in run_case.changed
    else other_pair + src
    for i, src in zip(priors.input, priors.source, strict=True)
]
priors

# %% [markdown]
# ## Which samples are rejected, and why
#
# A sample is rejected when no admissible speed gives its throw distance (the reasons are
# counted below). One rule is a choice: with μ above the critical ratio
# μ_c = tan γ (v_c + P_B/m_c) / [(1 + e) v_c + P_B/m_c] (tan γ / (1 + e) without braking during
# contact) the contact would reverse the tangential sliding, and with μ > tan γ the pedestrian
# would be launched below the horizontal (θ = γ − atan μ < 0). The run is repeated with the
# other choice of `allow_sliding_reversal`, to show how much the rule moves the result; the
# counts, shares and launch angles below are this case's.

# %%
other = reconstruct(  # the same samples, with the other choice of the rule
    measured,
    **inputs,
    allow_sliding_reversal=not allow_sliding_reversal,
    bonnet_edge_height=veh.get("ble_height_m"),
    samples=samples,
    seed=seed,
    progress=False,
)
strict, loose = (result, other) if result.options["sliding_rule"] else (other, result)
rejected = pd.DataFrame(
    {
        "reason": list(result.reasons) or ["none"],
        "samples": list(result.reasons.values()) or [0],
    }
)
rejected["share, %"] = (100 * rejected.samples / result.samples).round(1)
runs = [result, other]


def rule_used(r):
    return "μ > μ_c rejected" if r.options["sliding_rule"] else "μ > μ_c kept"


def downward(r):  # share of the accepted samples launched below the horizontal, %
    return float(np.mean(np.degrees(r.launch_angle[r.valid]) < 0) * 100) if r.valid.any() else 0.0


def lowest(r):  # lowest launch angle of the accepted samples, deg
    return float(np.nanmin(np.degrees(r.launch_angle))) if r.valid.any() else np.nan


display(rejected)
display(
    pd.DataFrame(
        {
            "run": [f"this run: {rule_used(result)}", f"comparison: {rule_used(other)}"],
            "allow_sliding_reversal": [not r.options["sliding_rule"] for r in runs],
            "p05_kmh": [r.percentiles[5] for r in runs],
            "p50_kmh": [r.percentiles[50] for r in runs],
            "p95_kmh": [r.percentiles[95] for r in runs],
            "accepted": [int(r.valid.sum()) for r in runs],
            "launched downwards, %": [downward(r) for r in runs],
            "lowest launch angle, °": [lowest(r) for r in runs],
        }
    ).round(2)
)
above = loose.sliding_rule["would_reject"]  # accepted samples of the keeping run with μ > μ_c
solved = loose.sliding_rule["accepted"]
which = "rejects" if result.options["sliding_rule"] else "keeps"
wrap_note = (
    " (a wrap: μ is an effective value, and pedthrow's own default would not apply the rule; "
    "allow_sliding_reversal = False applies it)"
    if result.options["sliding_rule"] and result.projection.kind == "wrap"
    else ""
)
display(
    Markdown(
        f"{above} of the {solved} samples accepted without the rule "
        f"({100 * above / max(solved, 1):.1f} %) have μ above μ_c; this run {which} them"
        f"{wrap_note}. Of the run that keeps them, {downward(loose):.1f} % of the samples "
        f"launch the pedestrian ({pedestrian}) downwards (lowest launch angle "
        f"{lowest(loose):.2f}°); of the run that rejects them, {downward(strict):.1f} % (lowest "
        f"{lowest(strict):.2f}°)."
    )
)

# %% [markdown]
# ## The speed distribution, with the bounds and the Type I formulas on the same axis

# %%
f = result.formulas
with plotting.style():
    fig, ax = plt.subplots()
    speeds = result.speed_kmh[result.valid]
    counts, edges, _ = ax.hist(
        speeds, bins=80, color="C0", alpha=0.6, label="Type II, accepted samples"
    )
    ax.axvspan(
        p[5], p[95], color="C0", alpha=0.12, label=f"5th–95th percentile, {p[5]:.1f}–{p[95]:.1f}"
    )
    ax.axvline(p[50], color="C0", lw=2, label=f"median {p[50]:.1f} km/h")
    ax.axvline(bounds.speed_kmh_min, color="k", lw=1.2)
    ax.axvline(
        bounds.speed_kmh_max,
        color="k",
        lw=1.2,
        label=f"bounds {bounds.speed_kmh_min:.1f}–{bounds.speed_kmh_max:.1f}",
    )
    if f["toor_araszewski_kmh"] is not None:  # None: not for a wrap (Eq 8 is forward only)
        ax.axvline(
            f["toor_araszewski_kmh"],
            color="k",
            ls="--",
            label=f"Toor–Araszewski {f['toor_araszewski_kmh']:.1f} km/h",
        )
    s_lo, s_hi = f["searle_impact_kmh"] or (None, None)  # None: forward projection only
    if s_lo is not None:
        ax.axvline(s_lo, color="C3", ls=":", label=f"Searle as impact speed {s_lo:.1f}–{s_hi:.1f}")
        ax.axvline(s_hi, color="C3", ls=":")
    ax.set(
        xlabel="impact speed, km/h",
        ylabel="samples",
        title=f"{params.case_label(vehicle, pedestrian)}: throw distance {measured.describe('m')}",
    )
    ax.legend(loc="upper right", fontsize=7)
    n_out = result.samples_without_solution
    fig.text(
        0.01,
        -0.04,
        "Ranges: e, μ, f_p and h partly illustrative (see the priors table); "
        + (
            f"{n_out} of {result.samples} samples rejected ({100 * n_out / result.samples:.1f} %; "
            "by reason in notebook 05)."
            if n_out
            else f"none of the {result.samples} samples rejected."
        ),
        fontsize=7,
    )
    if conflicts:  # below the note, in red: a default range this case's presets contradict
        fig.text(0.01, -0.06, range_note, fontsize=7, color="C3", va="top")
    hist = pd.DataFrame({"bin_low_kmh": edges[:-1], "bin_high_kmh": edges[1:], "samples": counts})
    marks = pd.DataFrame(
        {
            "bin_low_kmh": [np.nan] * 8,
            "bin_high_kmh": np.nan,
            "samples": np.nan,
            "mark": [
                "p05",
                "p50",
                "p95",
                "bound_min",
                "bound_max",
                "toor_araszewski",
                "searle_impact_min",
                "searle_impact_max",
            ],
            "speed_kmh": [
                p[5],
                p[50],
                p[95],
                bounds.speed_kmh_min,
                bounds.speed_kmh_max,
                f["toor_araszewski_kmh"],
                s_lo,
                s_hi,
            ],
        }
    )
    png = plotting.save_figure(fig, "ext_speed_from_throw", pd.concat([hist, marks]), out_dir)
    display(saved_figure(fig, png))
lo, hi = f["searle_friction"]
display(
    Markdown(
        f"Searle's projection-speed bounds {f['searle_min_kmh']:.1f} to {f['searle_max_kmh']:.1f} "
        f"km/h ({f['searle_is']}), with friction {lo:.3f} to {hi:.3f} and launch height "
        f"{f['searle_launch_height_m'][0]:.3f} to {f['searle_launch_height_m'][1]:.3f} m; as "
        + (
            f"impact speed {s_lo:.1f} to {s_hi:.1f} km/h ({f['searle_impact_note']})."
            if s_lo is not None
            else f"impact speed: not given ({f['searle_impact_note']})."
        )
    )
)

# %% [markdown]
# ### The Type I relations side by side, each with where it applies
#
# At the median throw distance: Toor–Araszewski (Eq 8, staged forward-projection tests),
# Wood, Simms & Walsh (2005, Table 1) for wrap and for forward projection, each with its
# 0.1–99.9 percentile band from models validated on real accidents, and Searle's bounds on
# the projection speed. Only the relations whose projection type matches the case apply.

# %%
kind = result.projection.kind


def kmh(x):
    return "—" if x is None else f"{x:.1f}"


rows = [
    {
        "relation": "Toor–Araszewski (Eq 8)",
        "speed of": "impact",
        "km/h": "—" if f["toor_araszewski_kmh"] is None else f"{f['toor_araszewski_kmh']:.1f}",
        "applies": f["toor_araszewski_applies"],
    }
]
for model, rel in formulas.wood_relations(f["throw_distance"], kind).items():
    rows.append(
        {
            "relation": f"Wood et al. (2005), {model.replace('_', ' ')}",
            "speed of": "impact",
            "km/h": f"{kmh(rel['mean_kmh'])} (0.1–99.9 %: {kmh(rel['p0_1_kmh'])}–"
            f"{kmh(rel['p99_9_kmh'])})",
            "applies": {True: "yes", False: "no"}.get(rel["applies"], "projection unknown"),
        }
    )
rows.append(
    {
        "relation": "Searle, minimum to maximum",
        "speed of": "projection (launch)",
        "km/h": f"{f['searle_min_kmh']:.1f}–{f['searle_max_kmh']:.1f}",
        "applies": formulas.SEARLE_AS_IMPACT.get(kind, "projection unknown"),
    }
)
display(pd.DataFrame(rows))
display(
    Markdown(
        "Toor–Araszewski needs only the distance: "
        + (
            f"it applies here, this case being a {kind} projection."
            if kind == "forward"
            else f"not for this case ({f['toor_araszewski_applies']})."
        )
    )
)

# %% [markdown]
# Neither Type I formula says anything about the vehicle's front, the impact, or the
# pedestrian, which is what the Type II model adds. The bounds are the least and greatest speed any
# combination of inputs in the box gives (at the inputs below); every accepted sample must lie
# inside them (a check at the end).
# An input marked "not unique (ridge)" is one the bound does not fix: optimiser runs from
# different starts reached the same speed with it at different values (for example the grille
# slope and μ where the throw depends on their difference γ − atan μ only).

# %%
pd.DataFrame(
    bounds_input_rows(bounds, labels(result.projection)),
    columns=["input", "unit", "at the minimum", "at the maximum"],
).set_index("input")

# %% [markdown]
# ## Which input moves the speed most
#
# Each bar: the speed with one input at the 5th and 95th percentile of the accepted samples
# and all others at their medians, drawn from the speed with *every* input at its median
# (`pedthrow.analysis.reconstruct.speed_at_medians`, the vertical line), which is what the bars
# are a sensitivity of. It is not the Monte Carlo median of the speed: the model is not linear,
# so the two differ, the more so the wider the ranges (both are stated under the chart).
# Spearman's rank correlation over the Monte Carlo samples gives the order over the whole
# admissible region. A missing bar end has no admissible solution there (under the run's rule).
# The table under the chart (and `figures/ext_speed_sensitivity.csv`) gives each input's 5th and
# 95th percentile values (`low_value`, `high_value`) in the unit its label names: angles in
# degrees ("impact_angle, °" is γ, which `grille_angle_deg` sets), heights and distances in m.

# %%
by_input = sensitivity(result)  # the model's units (angles in radians)
sens = sensitivity_in_units(by_input)  # as shown: angles in degrees, each unit in its label
mid = speed_at_medians(result)  # the centre the bars swing about
missing = [
    f"{r.input} at its {end}"
    for r in by_input.itertuples()
    for end, v in (("5th", r.speed_kmh_at_low), ("95th", r.speed_kmh_at_high))
    if not np.isfinite(v)
]
with plotting.style():
    fig, ax = plt.subplots(figsize=(7.0, 3.6))
    for i, r in enumerate(sens.itertuples()):
        if np.isfinite(r.speed_kmh_at_low):
            ax.barh(i, r.speed_kmh_at_low - mid, left=mid, color="C1", alpha=0.8)
        if np.isfinite(r.speed_kmh_at_high):
            ax.barh(i, r.speed_kmh_at_high - mid, left=mid, color="C0", alpha=0.8)
    ax.set_yticks(
        range(len(sens)),
        [
            f"{n} (ρ = {data.signed_printed(r, 2)})"
            for n, r in zip(by_input.input, by_input.spearman, strict=True)
        ],
    )
    ax.invert_yaxis()
    ax.axvline(mid, color="k", lw=0.8)
    ax.set(
        xlabel="impact speed, km/h (orange: input at its 5th percentile, blue: at its 95th)",
        title="Sensitivity of the impact speed (ranges partly illustrative)",
    )
    fig.text(
        0.01,
        -0.1,
        f"Bars from {mid:.1f} km/h (line), the speed with every input at its median; the Monte "
        f"Carlo median of the speed is {p[50]:.1f} km/h.\n"
        f"{params.case_label(vehicle, pedestrian)}, throw distance {measured.describe('m')}.",
        fontsize=7,
    )
    if conflicts:
        fig.text(0.01, -0.12, range_note, fontsize=7, color="C3", va="top")
    png = plotting.save_figure(
        fig, "ext_speed_sensitivity", sens.assign(speed_kmh_at_medians=mid), out_dir
    )
    display(saved_figure(fig, png))
display(
    Markdown(
        f"The bars swing about {mid:.1f} km/h, the speed with every input at its median (the Monte "
        f"Carlo median is {p[50]:.1f} km/h); "
        + (
            "no bar end is missing."
            if not missing
            else f"no admissible solution at: {', '.join(missing)}."
        )
    )
)
sens.set_index("input").round(3)  # each row labelled with its values' unit

# %% [markdown]
# ## A demo, whatever the parameters: a wrap case and what the output warns
#
# This section does not use the parameters above (only their `seed`): it is a fixed
# demonstration. The SUV of Table 1 with the 50th-percentile male, thrown 12.4 m (MADYMO:
# 40 km/h). The launch surface is the bonnet (γ = 76.6°), so it is a wrap: e and μ are
# effective values that re-express the launch angle and speed ratio. (Its cg, 0.959 m, is 6 mm
# below the leading edge: the paper's height rule alone would say forward projection, so the
# output flags the two rules as inconsistent.) It is run with a "plausible" restitution 0.2–0.6
# and μ 0–2, then with MADYMO's own launch angle, 17.5°, and the paper's e = 1, fitted to this
# same MADYMO run (Table 1): that second run is a *round trip*, a check that the inversion
# undoes the forward model on its own multibody run, not a recovery of an unknown speed and not
# evidence of accuracy on a case the coefficients were not fitted to. What each gives is
# stated under the cell.

# %%
suv, male = data.vehicle("SUV"), data.pedestrian("male50")
suv_case = dict(
    vehicle_mass=suv.get("mass_kg"),
    pedestrian_mass=male.get("mass_kg"),
    impact_angle=np.radians(suv.get("impact_angle_deg")),
    ground_drag=0.491,
    launch_height=male.get("cg_height_m"),
    vehicle_decel=suv.get("decel_g"),
    contact_distance=suv.get("contact_distance_m"),
    bonnet_edge_height=suv.get("ble_height_m"),
    samples=20000,
    seed=seed,
)
wrap = reconstruct(
    12.4,
    restitution=parse_distribution("0.2:0.6"),
    impulse_ratio=parse_distribution("0:2"),
    **suv_case,
)
measured_angle = reconstruct(  # MADYMO's launch angle (Table 1)
    12.4, restitution=1.0, impulse_ratio=0.0, launch_angle=np.radians(17.5), **suv_case
)
madymo_kmh, madymo_deg = 40.0, 17.5  # the MADYMO run of Table 1 (SUV, male50, 12.4 m)
wrap_theta = np.degrees(wrap.launch_angle[wrap.valid])
inside_40 = wrap.percentiles[5] <= madymo_kmh <= wrap.percentiles[95]
# no bold here: the run summary (make run) quotes the bold sentences, which are this run's case
display(
    Markdown(
        f"*Demo, fixed inputs (SUV, male50, 12.4 m), not this run's case.* Projection: "
        f"{wrap.projection.kind}. e 0.2–0.6, μ 0–2: {wrap.percentiles[5]:.1f} to "
        f"{wrap.percentiles[95]:.1f} km/h, which {'contains' if inside_40 else 'misses'} "
        f"MADYMO's {madymo_kmh:.0f} km/h; the accepted samples imply launch angles "
        f"{np.percentile(wrap_theta, 5):.1f}° to {np.percentile(wrap_theta, 95):.1f}° (5th to "
        f"95th percentile), MADYMO's is {madymo_deg}°. Round trip with MADYMO's launch angle and "
        f"the e = 1 fitted to it: {measured_angle.percentiles[50]:.1f} km/h. Toor–Araszewski: "
        f"{wrap.formulas['toor_araszewski_applies']}.\n\n*The demo's warnings:*\n\n"
        + "\n".join(f"* {w}" for w in wrap.warnings)
    )
)

# %% [markdown]
# ## Checks
#
# Run with the paper's own point values (Appendix B: e = 0.069, μ = 0, f_p = 0.60, γ = 0,
# h = 0.666 m), whatever the parameters, the reconstruction must return Appendix B's speed,
# 50 km/h, for its 18.76 m throw. For the paper's case only (the default parameters), the
# percentile interval must contain it; for any other case that comparison means nothing and is
# "no data". For every case: each sample without a solution must be counted; in the run that
# applies μ ≤ μ_c (this one or its comparison), the samples above μ_c must be rejected and
# counted; the bounds must contain every accepted sample (to the root finder's tolerance).
# The demo's wrap case must be flagged and get no forward-projection formula.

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
tol_kmh = XATOL * 3.6
inside_label = run_case.tag(
    "Appendix B speed (50 km/h) inside the 5th–95th percentile interval", "vehicle", "pedestrian"
)
reversal_label = "samples above the critical impulse ratio are rejected and counted" + (
    ""
    if strict is result
    else " (in the comparison run, which applies μ ≤ μ_c; this run keeps them)"
)
rows = [
    checks.check_within(
        "Appendix B speed from its throw distance (point values), ±0.1 km/h",
        "49.9",
        "50.1",
        point.percentiles[50],
        unit="km/h",
    ),
    checks.claim(inside_label, bool(p[5] <= float(sheet_b["speed_kmh"]) <= p[95]), "")
    if paper_case
    else checks.no_data(inside_label, "stated", "not the paper's case"),
    checks.claim(
        "every sample without a solution is counted",
        result.samples_without_solution == int(np.isnan(result.speed_kmh).sum())
        and sum(result.reasons.values()) == result.samples_without_solution,
        "",
    ),
    checks.claim(
        reversal_label,
        strict.reasons.get(REASON_REVERSAL, 0) == above if above else None,
        "no sample of this case has μ above μ_c",
    ),
    checks.claim(
        "the bounds contain every accepted sample",
        bool(
            bounds.speed_kmh_min - tol_kmh <= speeds.min()
            and speeds.max() <= bounds.speed_kmh_max + tol_kmh
        ),
        "",
    ),
    checks.claim(
        "the demo's SUV case (fixed inputs) is a wrap, warned, without Toor–Araszewski",
        wrap.projection.kind == "wrap"
        and wrap.formulas["toor_araszewski_kmh"] is None
        and any("effective values" in w for w in wrap.warnings),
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
#   ±0.3 m tape measurement matter next to the restitution's range? (A normal input is cut at
#   mean ± 3 sd, so the bounds stay finite.)
# * Set `allow_sliding_reversal = True`: the samples above μ_c come back; how far does the
#   median move, and how many launch the child downwards?
# * Widen `restitution` to `"0:1"`: a more elastic impact throws the child farther, so the same
#   18.76 m needs less speed and the interval reaches far lower. Compare it with the bounds.
