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
# # 04 · OneBox and a 6-year-old child against Toor–Araszewski (Figure 8, Appendix B)
#
# **Paper section.** Brach (EVU 2016), *Analysis of the Trend of Restitution Using
# Experimental Throw Data*, and Appendix B.
#
# **Question.** "For a range of speeds, what coefficients of restitution, $e$, are necessary
# for the collision of a OneBox vehicle and a 6 year-old child to attain the empirical throw
# distances given by Equation 8?" ($v_c = 2.29\,s_p^{0.6147}$, Toor & Araszewski.)
#
# **Model.** OneBox ($m_c$ = 2350 kg) and child ($m_p$ = 23.0 kg, cg 0.666 m), $f_p = 0.6$,
# $\mu = 0$, vehicle deceleration 0.70 g (Appendix B). The launch surface is the grille at
# $\gamma$ = 0° or 10° from the vertical. At each speed from 20 to 50 km/h, $e$ is solved so
# that the model's throw distance equals Eq 8's (`pedthrow.analysis.fit.restitution_series`, Brent's
# method).
#
# **The 10° case.** Appendix B (0°) has $x_L = 0$ and no braking during contact. Read that
# way, 0° reproduces the paper, but 10° does not. This notebook tests a reconstruction,
# **inferred** from the numbers (the paper does not state it): for 10°, the vehicle brakes
# during a contact of fixed duration $t_0$ ($x_L = v_c t_0$), as Appendix A's sheet does
# ($t_0 = x_L/v_c \approx 0.1$ s there), and the alternatives that fail.
#
# **Why.** The model's own exponent $d\ln v_c/d\ln s_p$ at constant $e$ against Eq 8's 0.6147;
# the KE loss in closed form at $\mu = 0$ and its cap.
#
# **Produces.** `figures/fig8_onebox_toor.{png,pdf,csv}`; Appendix B row by row; the checks
# table `figures/checks/04_onebox_toor.csv`. Runs in a few seconds.

# %% tags=["parameters"]
vehicle: str = "OneBox"  # vehicle preset from data/vehicles.csv (grille at 0 deg, Appendix B)
pedestrian: str = "child6"  # pedestrian preset from data/pedestrians.csv
speeds_kmh: list = [20.0, 25.0, 30.0, 35.0, 40.0, 45.0, 50.0]  # speeds of the series, km/h
grille_angles_deg: list = [0.0, 10.0]  # launch-surface slopes from the vertical, deg
ground_drag: float = 0.6  # f_p, pedestrian-ground drag (text and Appendix B)
impulse_ratio: float = 0.0  # impulse ratio mu (f_pc); the text: approximately zero for all results
reconstruction_contact_time_s: float = 0.1  # t_0 of the 10-degree reconstruction, s
scan_contact_times_s: list = [0.090, 0.105, 0.0001]  # start, stop, step of the t_0 scan, s
assert_against_paper: bool = True  # assert the checks when the parameters are the paper's own
figures_dir: str = ""  # output folder for figures and checks; empty means the project's figures/

# %%
import matplotlib.pyplot as plt
import numpy as np
import pandas as pd
from IPython.display import Markdown, display

from pedthrow import data, paths
from pedthrow.analysis.fit import restitution_series, solve_restitution
from pedthrow.analysis.trends import parameter_for_restitution, restitution_for
from pedthrow.model.formulas import TOOR_B, toor_araszewski_distance
from pedthrow.model.throw import throw
from pedthrow.notebook import params
from pedthrow.notebook.figure import saved_figure
from pedthrow.paper import checks, onebox
from pedthrow.paper.sheet import comparison, inputs_from_sheet, sheet_values
from pedthrow.present import plotting

run_case = params.notebook_case(
    "04_onebox_toor",
    vehicle=vehicle,
    pedestrian=pedestrian,
    speeds_kmh=speeds_kmh,
    grille_angles_deg=grille_angles_deg,
    ground_drag=ground_drag,
    impulse_ratio=impulse_ratio,
    reconstruction_contact_time_s=reconstruction_contact_time_s,
    scan_contact_times_s=scan_contact_times_s,
)
paper_case = run_case.paper
# The paper printed this section's values for its vehicle, pedestrian, f_p and μ only: for
# another case there are none to compare with ("" when they are this run's case).
printed_case_of = onebox.printed_for(run_case.changed, params.defaults("04_onebox_toor"))
has_printed = not printed_case_of
no_printed = f"not the paper's case (its printed values are for {printed_case_of})"
# presets by their canonical names ("onebox" is "OneBox"), as the titles and checks name them
vehicle, pedestrian = run_case.resolved("vehicle", "pedestrian")
veh, ped = data.vehicle(vehicle), data.pedestrian(pedestrian)
params.require(veh, ("mass_kg", "decel_g"), "vehicle", "04")
params.require(ped, ("mass_kg", "cg_height_m"), "pedestrian", "04")
display(Markdown(run_case.note or "The paper's case: the checks at the end are asserted."))
out_dir = plotting.figures_dir(figures_dir)
speeds = np.asarray(speeds_kmh, dtype=float) / 3.6  # m/s
toor = toor_araszewski_distance(speeds)  # Eq 8 throw distance at each speed, m
fixed = dict(
    vehicle_mass=veh.get("mass_kg"),
    pedestrian_mass=ped.get("mass_kg"),
    impulse_ratio=impulse_ratio,
    ground_drag=ground_drag,
    launch_height=ped.get("cg_height_m"),
    vehicle_decel=veh.get("decel_g"),
)
t0_grid = np.arange(*scan_contact_times_s)
paper_ground_drag = inputs_from_sheet(data.sheet("appendix_b"))["ground_drag"]  # printed f_p
text = pd.read_csv(paths.PUBLISHED / "text_values.csv", comment="#", dtype=str)
text = text[text.case == "OneBox + child Toor fit"]


def printed(quantity, speed, slope):
    """A value printed in the text for this section, as its string."""
    sel = text[
        (text.quantity == quantity)
        & (text.speed_kmh == f"{speed:g}")
        & (text.slope_deg == f"{slope:g}")
    ]
    return sel.printed.iloc[0]


pd.DataFrame({"speed, km/h": speeds_kmh, "Eq 8 throw distance, m": toor.round(3)})

# %% [markdown]
# ## The straightforward reading: no contact distance, no braking during contact
#
# For 10°, $e$ must fall below zero at the higher speeds, which is unphysical: the solver is
# allowed to extrapolate below 0 (`lower=-0.5`) only to show how far below.

# %%
series, series_angle = {}, {}  # name -> results, name -> the grille angle computed, deg
for angle in grille_angles_deg:
    series[f"{angle:g} deg, x_L = 0"] = restitution_series(
        speeds, toor, impact_angle=np.radians(angle), contact_distance=0.0, lower=-0.5, **fixed
    )
    series_angle[f"{angle:g} deg, x_L = 0"] = float(angle)
straight = pd.concat({k: v for k, v in series.items()}, names=["series"]).reset_index(level=0)
straight[
    ["series", "speed_kmh", "restitution", "physical", "ke_loss_percent", "launch_angle_deg"]
].round(4)

# %% [markdown]
# ## Why the matched $e$ must fall with speed, and why the loss levels off
#
# **The exponent.** Eq 8 is a power law, $v_c = 2.29\,s_p^{0.6147}$, so its local exponent
# $d\ln v_c / d\ln s_p$ is 0.6147 at every speed. The throw model's own exponent at a
# *constant* $e$ (`pedthrow.analysis.trends.local_speed_exponent`, the model's throw distance
# differentiated in $\ln v_c$) is computed below at the run's speeds. Where it is smaller
# than 0.6147 for every $e$, the model's throw distance grows faster with speed than Eq 8's,
# and a match to Eq 8 at every speed needs $e$ to fall as the speed rises: a falling $e$ is
# then a property of the two curves, not a finding about the collisions. The text below the
# cell says whether that holds for this run.

# %%
exponent_restitutions = [0.0, 0.069, 0.22, 0.5, 1.0]
exponent, skipped = onebox.exponent_table(  # at the run's speeds, each (angle, e) it allows
    speeds, exponent_restitutions, grille_angles_deg, contact_distance=0.0, **fixed
)
display(Markdown(onebox.exponent_text(exponent, skipped, impulse_ratio)))
if paper_case:
    assert (exponent.to_numpy() < TOOR_B).all()
exponent.round(4)

# %% [markdown]
# **The loss in closed form.** With $\mu = 0$ the bracket of Eq 5 is $1 - e$, so
# $KE_{loss} = \tfrac12 \bar m v_c^2 \cos^2\gamma\,(1+e)(1-e)$ and, divided by the vehicle's
# $\tfrac12 m_c v_c^2$,
#
# $$\frac{KE_{loss}}{KE_0} = \frac{\bar m}{m_c}\cos^2\gamma\,(1 - e^2)
#   = \frac{m_p}{m_c + m_p}\cos^2\gamma\,(1 - e^2),$$
#
# independent of the speed (`pedthrow.model.energy.ke_loss_percent_frictionless`). It can never
# exceed its value at $e = 0$, $100\,m_p\cos^2\gamma / (m_c + m_p)$ percent: as $e$ falls
# toward 0 with speed, the percentage rises toward that cap, which is why it "levels off".
# As a fraction of the energy available in the normal direction,
# $\tfrac12 \bar m v_n^2$ with $v_n = v_c\cos\gamma$ (`pedthrow.model.energy.normal_energy`), the
# loss is exactly $1 - e^2$: the tiny percentages of the vehicle's energy are almost all of
# what a frictionless impact could take.

# %%
# the closed form (and 1 - e²) holds for μ = 0 only: onebox.loss_table leaves it out otherwise
loss = onebox.loss_table(
    series, series_angle, fixed["vehicle_mass"], fixed["pedestrian_mass"], impulse_ratio
)
closed_form_asserted = impulse_ratio == 0.0
if closed_form_asserted:
    physical_rows = loss["e"] >= 0
    assert np.allclose(
        loss["KE loss % (model)"][physical_rows],
        loss["KE loss % (closed form)"][physical_rows],
        rtol=1e-12,
    )
    assert np.allclose(loss["loss / ½ m̄ v_n²"], loss["1 - e²"], rtol=1e-12)
display(Markdown(onebox.loss_text(loss, series_angle, impulse_ratio, closed_form_asserted)))
loss.round(4)

# %% [markdown]
# ## The 10° case: braking during a contact of fixed duration
#
# Appendix A's sheet brakes during contact: $P_B = -a_2 m_c g\,t_0$ with $t_0 = x_L/v_c$
# (its value, from the sheet's printed $P_B$, is printed below the scan). If the 10° runs used
# the same braking over a contact of about 0.1 s, the
# restitution needed at each speed rises (braking takes speed from the vehicle before launch).
# The scan below solves the 20 and 50 km/h endpoints for each $t_0$ and asks which $t_0$
# reproduces all four printed 10° values at their printed precision.

# %%
sheet_a = {r["key"]: float(r["printed"]) for r in data.sheet("appendix_a") if r["printed"]}
t0_appendix_a = -sheet_a["braking_impulse"] / (
    sheet_a["vehicle_decel"] * sheet_a["vehicle_mass"] * sheet_a["gravity"]
)  # Eq 7 solved for t_0
angle10 = np.radians(10.0)
ends = np.array([20.0, 50.0]) / 3.6  # the printed endpoints, m/s, whatever speeds_kmh is
scan = []
for t0 in t0_grid:
    r = restitution_series(
        ends,
        toor_araszewski_distance(ends),
        impact_angle=angle10,
        contact_time=t0,
        lower=-0.5,
        **fixed,
    )
    scan.append(
        {
            "t0_s": t0,
            "e_20": r.restitution.iloc[0],
            "e_50": r.restitution.iloc[1],
            "ke_20": r.ke_loss_percent.iloc[0],
            "ke_50": r.ke_loss_percent.iloc[1],
        }
    )
scan = pd.DataFrame(scan)
targets = {
    "e_20": printed("restitution", 20, 10),
    "e_50": printed("restitution", 50, 10),
    "ke_20": printed("ke_loss_percent", 20, 10),
    "ke_50": printed("ke_loss_percent", 50, 10),
}
if has_printed:  # the printed values are this run's case: compare
    for col, p in targets.items():
        scan[f"{col} ok"] = [data.round_printed(x, data.decimals_of(p)) == p for x in scan[col]]
    scan["all four"] = scan[[f"{c} ok" for c in targets]].all(axis=1)
window = scan[scan["all four"]] if has_printed else scan.iloc[:0]
t_lo = t_hi = np.nan
if not has_printed:
    display(
        Markdown(
            "**No printed 10° values for this case** (the paper printed them for "
            f"{printed_case_of}): the scan's e and KE loss are shown, not compared."
        )
    )
elif len(window):
    t_lo, t_hi = window.t0_s.min(), window.t0_s.max()
    display(
        Markdown(
            f"**Every t_0 from {t_lo:.4f} s to {t_hi:.4f} s** (scan step "
            f"{scan_contact_times_s[2]:g} s) reproduces all four printed 10° values "
            f"(e {targets['e_20']} → {targets['e_50']}, KE loss {targets['ke_20']} → "
            f"{targets['ke_50']} %). Appendix A's t_0 = {t0_appendix_a:.5f} s lies "
            + ("inside" if t_lo <= t0_appendix_a <= t_hi else "outside")
            + " this window."
        )
    )
else:
    display(Markdown("**No t_0 in the scan reproduces all four printed 10° values.**"))
scan.iloc[::10].round(4)

# %%
recon = restitution_series(
    speeds, toor, impact_angle=angle10, contact_time=reconstruction_contact_time_s, **fixed
)
recon_label = f"10 deg, braking over t_0 = {reconstruction_contact_time_s:g} s (inferred)"
series[recon_label] = recon
recon.round(4)

# %% [markdown]
# **Evidence and limits of the reconstruction.** Appendix B (0°) has $x_L = 0$. Which contact
# durations reproduce the printed 10° values read as rounded is the scan's window above; other
# readings of the printed values are tested below (the hypothesis test). The table below
# solves 0° with the same contact time, to see whether one convention gives both series.
# That Brach's 10° runs braked during a contact of about 0.1 s would be an inference from his
# numbers, not something the paper states.

# %%
same_t0_for_0deg = restitution_series(
    ends,
    toor_araszewski_distance(ends),
    impact_angle=0.0,
    contact_time=reconstruction_contact_time_s,
    **fixed,
)
same_t0 = same_t0_for_0deg.set_index("speed_kmh").restitution
if has_printed:
    printed_0 = {v: printed("restitution", v, 0) for v in (20, 50)}
    larger = [v for v in (20, 50) if same_t0[float(v)] > float(printed_0[v])]
    display(
        Markdown(
            f"With t_0 = {reconstruction_contact_time_s:g} s, 0° needs e = "
            + " and ".join(f"{same_t0[float(v)]:.4f} at {v} km/h" for v in (20, 50))
            + f" (printed, with x_L = 0: {printed_0[20]} and {printed_0[50]}): "
            + (
                "**larger than printed at both ends**: one contact time does not give both series."
                if len(larger) == 2
                else "larger than printed at "
                + (" and ".join(f"{v} km/h" for v in larger) if larger else "neither end")
                + "."
            )
        )
    )
else:
    display(Markdown(f"0° with the same contact time, not compared: {no_printed}."))
same_t0_for_0deg[["speed_kmh", "restitution", "ke_loss_percent"]].round(4)

# %% [markdown]
# ## The 10° case as a hypothesis test
#
# The four printed 10° values are only two constraints: with $\mu = 0$ the KE percentage is a
# function of $e$ alone (closed form above), so matching $e$ at 20 and 50 km/h matches the KE
# values too. Anything that shortens the model's throw raises the matched $e$ (the checks at
# the end compare the straightforward reading's $e$ with the printed one). Each alternative
# below changes one input; `pedthrow.analysis.trends.parameter_for_restitution` finds the value that
# gives the printed $e$ at 20 km/h and, separately, at 50 km/h (Brent's method, NaN where no
# value in the searched range does). A reading that is one convention must give both ends
# with **one** value: the last columns use the midpoint of the two values at both speeds.
# Without printed values for the case computed, the alternatives are listed, not tested.

# %%
printed_e = {20: printed("restitution", 20, 10), 50: printed("restitution", 50, 10)}
madymo_angle_min = float(
    pd.read_csv(paths.PUBLISHED / "text_values.csv", comment="#")
    .set_index("quantity")
    .loc["launch_angle_min", "printed"]
)
end_speeds = {20: 20.0 / 3.6, 50: 50.0 / 3.6}  # m/s
end_targets = {k: float(toor_araszewski_distance(v)) for k, v in end_speeds.items()}
# (alternative, parameter, unit, searched range, why else it is rejected or kept)
alternatives = [
    ("fixed x_L, braking during contact", "contact_distance", "m", (0.0, 3.0), ""),
    (
        "braking over a contact of fixed duration t_0 (x_L = v_c t_0)",
        "contact_time",
        "s",
        (0.0, 0.3),
        "close to Appendix A's t_0 = x_L / v_c",
    ),
    (
        "lower launch height h",
        "launch_height",
        "m",
        (0.0, fixed["launch_height"]),
        f"the cg height of {pedestrian} is {fixed['launch_height']:g} m (data/pedestrians.csv)",
    ),
    (
        "higher ground drag f_p",
        "ground_drag",
        "-",
        (ground_drag, 2.0),
        f"the text and Appendix B give f_p = {paper_ground_drag:g}",
    ),
    (
        "impulse ratio μ > 0",
        "impulse_ratio",
        "-",
        (0.0, 0.17),
        "the text: μ approximately zero; the launch angle 10° - atan μ falls below MADYMO's "
        f"{madymo_angle_min:g}° once μ > {np.tan(angle10 - np.radians(madymo_angle_min)):.4f}",
    ),
]
alt_rows = []
for label, parameter, unit, bracket, note in alternatives if has_printed else []:
    base = {**fixed, "impact_angle": angle10, "contact_distance": 0.0}
    if parameter in base:
        base.pop(parameter)
    if parameter == "contact_time":
        base.pop("contact_distance")
    needed = {
        k: parameter_for_restitution(
            parameter, float(printed_e[k]), end_targets[k], end_speeds[k], bracket, **base
        )
        for k in (20, 50)
    }
    one_value = (
        np.nanmean([needed[20], needed[50]]) if np.isfinite(list(needed.values())).any() else np.nan
    )
    e_one = {
        k: restitution_for(end_targets[k], end_speeds[k], parameter, one_value, **base)
        if np.isfinite(one_value)
        else np.nan
        for k in (20, 50)
    }
    both = all(
        np.isfinite(e_one[k]) and data.round_printed(e_one[k], 3) == printed_e[k] for k in (20, 50)
    )
    alt_rows.append(
        {
            "alternative": label,
            "parameter": f"{parameter}, {unit}",
            "searched": f"{bracket[0]:g} to {bracket[1]:g}",
            "needed for e_20 = " + printed_e[20]: needed[20],
            "needed for e_50 = " + printed_e[50]: needed[50],
            "one value (midpoint)": one_value,
            "e_20 with it": e_one[20],
            "e_50 with it": e_one[50],
            "one value gives both": both,
            "verdict": ("consistent" if both else "rejected") + (f"; {note}" if note else ""),
        }
    )
if not has_printed:
    display(Markdown(f"The alternatives are not tested: {no_printed}."))
    alt_rows = [
        {
            "alternative": label,
            "parameter": f"{parameter}, {unit}",
            "would search": f"{bracket[0]:g} to {bracket[1]:g}",
            "note": note,
        }
        for label, parameter, unit, bracket, note in alternatives
    ]
alternatives_table = pd.DataFrame(alt_rows)
alternatives_table.round(4)

# %%
if has_printed:
    one = alternatives_table[alternatives_table["one value gives both"]]
    others = alternatives_table[~alternatives_table["one value gives both"]]
    mu_row = alternatives_table[alternatives_table.parameter.str.startswith("impulse_ratio")]
    mu_20 = float(mu_row[f"needed for e_20 = {printed_e[20]}"].iloc[0]) if len(mu_row) else np.nan
    display(
        Markdown(
            "One value gives both printed e for: "
            + (
                "; ".join(
                    f"**{r.alternative}** ({r.parameter.split(',')[0]} = "
                    f"{r['one value (midpoint)']:.4g})"
                    for _, r in one.iterrows()
                )
                or "**none**"
            )
            + ". "
            + (
                f"Each of the other {len(others)} single changes needs a different value at each "
                "end, or none in its searched range (table above)."
                if len(others)
                else ""
            )
            + (
                f" μ > 0 *raises* the matched e here (μ = {mu_20:.4f} gives e = "
                f"{printed_e[20]} at 20 km/h), because it tilts the launch down, "
                "θ = γ − arctan μ."
                if np.isfinite(mu_20)
                else ""
            )
            + " That the 10° runs braked during a contact is, in any case, an inference from "
            "the numbers."
        )
    )

# %% [markdown]
# **Rounding or truncation?** With $t_0 = 0.1$ s exactly, are the eight printed endpoints
# (0° and 10°, $e$ and KE loss, 20 and 50 km/h) the model's values rounded, truncated, or
# truncated to three decimals and then rounded to the printed precision?

# %%
at_01 = restitution_series(
    ends, toor_araszewski_distance(ends), impact_angle=angle10, contact_time=0.1, **fixed
).set_index("speed_kmh")
zero_ends = restitution_series(  # 0°, x_L = 0 at the printed endpoints
    ends,
    toor_araszewski_distance(ends),
    impact_angle=0.0,
    contact_distance=0.0,
    lower=-0.5,
    **fixed,
).set_index("speed_kmh")
reading_rows = []
for slope, frame in ((0, zero_ends), (10, at_01)) if has_printed else ():
    for quantity in ("restitution", "ke_loss_percent"):
        for speed in (20, 50):
            p = printed(quantity, speed, slope)
            dec = data.decimals_of(p)
            value = float(frame[quantity][float(speed)])
            reading_rows.append(
                {
                    "series": f"{slope}°" + (", t_0 = 0.1 s" if slope else ", x_L = 0"),
                    "quantity": quantity,
                    "speed_kmh": speed,
                    "model": value,
                    "printed": p,
                    "rounded": data.round_printed(value, dec),
                    "truncated": data.truncate_printed(value, dec),
                    "truncated to 3, then rounded": data.round_printed(
                        float(data.truncate_printed(value, 3)), dec
                    ),
                }
            )
readings = pd.DataFrame(reading_rows)
reading_names = ("rounded", "truncated", "truncated to 3, then rounded")
if has_printed:
    matches = {name: int((readings[name] == readings["printed"]).sum()) for name in reading_names}
    display(
        Markdown(
            "Printed endpoints reproduced with t_0 = 0.1 s: "
            + "; ".join(f"**{name}: {n} of {len(readings)}**" for name, n in matches.items())
            + "."
        )
    )
else:
    matches = {}
    display(Markdown(f"The readings are not tested: {no_printed}."))
readings if has_printed else None

# %%
if has_printed:
    missed = {
        name: ", ".join(
            f"{r.series} {r.quantity} at {r.speed_kmh} km/h ({r.model:.5f} → {r[name]}, printed "
            f"{r.printed})"
            for _, r in readings[readings[name] != readings["printed"]].iterrows()
        )
        or "none"
        for name in reading_names
    }
    scan["all four, truncated to 3 then rounded"] = [
        all(
            data.round_printed(float(data.truncate_printed(x, 3)), data.decimals_of(p)) == p
            for x, p in ((row[c], targets[c]) for c in targets)
        )
        for _, row in scan.iterrows()
    ]
    window_t3 = scan[scan["all four, truncated to 3 then rounded"]]
    display(
        Markdown(
            "Missed: "
            + "; ".join(f"*{name}*: {m}" for name, m in missed.items())
            + ". Window of t_0 in the scan that reproduces all four 10° values: rounded "
            + (f"{t_lo:.4f}–{t_hi:.4f} s" if len(window) else "none")
            + "; truncated to 3 then rounded "
            + (
                f"{window_t3.t0_s.min():.4f}–{window_t3.t0_s.max():.4f} s"
                if len(window_t3)
                else "none"
            )
            + f" (scan {scan.t0_s.min():.4f}–{scan.t0_s.max():.4f} s)."
        )
    )
    third = reading_names[2]
    spans = {
        "read as rounded": (t_lo, t_hi) if len(window) else None,
        "under the third reading": (window_t3.t0_s.min(), window_t3.t0_s.max())
        if len(window_t3)
        else None,
    }
    display(
        Markdown(
            f"Under the third reading t_0 = 0.1 s reproduces {matches[third]} of "
            f"{len(readings)} endpoints. The scan's window is "
            + ", against ".join(
                (f"{lo:.4f}–{hi:.4f} s" if span else "empty")
                + f" {name}"
                + (" (it holds 0.1 s)" if span and lo <= 0.1 <= hi else "")
                for name, span in list(spans.items())[::-1]
                for lo, hi in [span or (np.nan, np.nan)]
            )
            + (
                ": the window depends on how the printed values are read"
                if spans["read as rounded"] != spans["under the third reading"]
                else ""
            )
            + ". Which reading the paper used is not stated; this, too, is an inference from "
            "the numbers."
        )
    )

# %% [markdown]
# ## Figure 8

# %%
# the vehicle and pedestrian the paper printed its values for, and whether they are this run's
paper_pair = params.case_label(
    *(params.defaults("04_onebox_toor")[k] for k in ("vehicle", "pedestrian"))
)
same_pair = {"vehicle", "pedestrian"}.isdisjoint(run_case.changed)
# one style a series, in order (the paper's three series: 0°, 10° with x_L = 0, 10° braking)
cycle = [("C0", "-", "o"), ("C1", "--", "s"), ("C2", "-", "^"), ("C3", "--", "v"), ("C4", "-", "P")]
styles = {key: cycle[i % len(cycle)] for i, key in enumerate(series)}
with plotting.style():
    fig, (ax_s, ax_k, ax_e) = plt.subplots(
        1, 3, figsize=(13.0, 5.0 if paper_case else 6.5), constrained_layout=True
    )
    fine = np.linspace(speeds.min(), speeds.max(), 100)
    ax_s.plot(
        fine * 3.6, toor_araszewski_distance(fine), color="k", lw=1, label="Toor–Araszewski, Eq 8"
    )
    for key, s in series.items():
        colour, ls, marker = styles[key]
        name = key  # the braking series' name already says "(inferred)" (recon_label)
        ok = s.physical.to_numpy(bool)
        ax_s.plot(s.speed_kmh[ok], s.throw_distance[ok], marker, color=colour, label=name, ms=4)
        ax_k.plot(
            s.speed_kmh[ok], s.ke_loss_percent[ok], marker=marker, ls=ls, color=colour, label=name
        )
        ax_e.plot(s.speed_kmh, s.restitution, ls=ls, color=colour, lw=1)
        ax_e.plot(s.speed_kmh[ok], s.restitution[ok], marker, color=colour, label=name)
        below_zero = ~ok & np.isfinite(s.restitution.to_numpy(float))  # NaN: no e found
        if below_zero.any():
            ax_e.plot(
                s.speed_kmh[below_zero],
                s.restitution[below_zero],
                marker,
                mfc="white",
                color=colour,
                label=f"{name}: e < 0, unphysical",
            )
    # The paper's printed endpoints (text_values.csv), drawn beside the reproduced curves.
    # each printed series in the colour of the series computed for it (0°: x_L = 0; 10°: braking)
    printed_colour = {0.0: styles.get("0 deg, x_L = 0", cycle[0])[0], 10.0: styles[recon_label][0]}
    for slope in [a for a in grille_angles_deg if float(a) in printed_colour]:
        for ax, quantity in ((ax_e, "restitution"), (ax_k, "ke_loss_percent")):
            plotting.mark_printed(
                ax,
                [20, 50],
                [float(printed(quantity, v, slope)) for v in (20, 50)],
                label=f"printed in the paper, {slope:g}°"
                + ("" if has_printed else f" (for {printed_case_of})"),
                color=printed_colour[float(slope)],
            )
    ax_e.axhline(0.0, color="0.4", lw=0.8)
    ax_s.set(
        xlabel="vehicle speed, km/h",
        ylabel="throw distance $s_p$, m",
        title="matches Eq 8 by construction\n(e is solved for it at each speed)",
    )
    what = "reproduced and printed" if has_printed else "computed; printed: the paper's case"
    ax_k.set_title(f"impact KE loss: {what}")
    ax_e.set_title(f"restitution: {what}")
    ax_k.set(xlabel="vehicle speed, km/h", ylabel="impact KE loss, % of vehicle KE")
    ax_e.set(xlabel="vehicle speed, km/h", ylabel="coefficient of restitution e")
    ax_s.legend(loc="upper left", fontsize=7)
    if paper_case:  # legends where the paper's curves leave room
        ax_k.legend(loc="upper left", fontsize=7)
        ax_e.legend(loc="upper right", fontsize=7)
    else:  # any other case: below the axes, covering neither the curves nor printed values
        for ax in (ax_k, ax_e):
            ax.legend(loc="upper center", bbox_to_anchor=(0.5, -0.13), fontsize=7)
    fig.suptitle(
        f"Figure 8: {params.case_label(vehicle, pedestrian)} collision matched to the "
        "Toor–Araszewski throw distance" + ("" if same_pair else f" (the paper's: {paper_pair})")
    )
    fig_data = pd.concat(series, names=["series"]).reset_index(level=0)
    png = plotting.save_figure(fig, "fig8_onebox_toor", fig_data, out_dir)
    display(saved_figure(fig, png))

# %% [markdown]
# ## Appendix B, row by row
#
# The sheet's printed inputs (e = 0.069), and the model at the unrounded $e$ solved for 50 km/h
# at 0°. The documented difference is in `data/published/appendix_b.csv`.

# %%
sheet_b = data.sheet("appendix_b")
b_inputs = inputs_from_sheet(sheet_b)
solved_50 = solve_restitution(
    float(toor_araszewski_distance(b_inputs["vehicle_speed"])),
    vehicle_speed=b_inputs["vehicle_speed"],
    impact_angle=b_inputs["impact_angle"],
    contact_distance=b_inputs["contact_distance"],
    **fixed,
)
runs = {"printed inputs": sheet_values(throw(**b_inputs))}
if solved_50.result is not None:
    runs[run_case.tag(f"e solved ({solved_50.restitution:.5f})", "vehicle", "pedestrian")] = (
        sheet_values(solved_50.result)
    )
    if not has_printed:
        display(
            Markdown(
                f"The e solved column is this run's case ({run_case.changes}), shown beside the "
                f"sheet, not compared with it: {no_printed}."
            )
        )
else:
    display(
        Markdown(
            f"With f_p = {ground_drag:g} and μ = {impulse_ratio:g}, no e in [0, 1] gives the "
            f"Eq 8 throw distance {solved_50.target:.2f} m at 50 km/h (the model reaches "
            f"{solved_50.lowest_distance:.2f} to {solved_50.highest_distance:.2f} m): only the "
            "sheet's printed inputs are run."
        )
    )
comparison(sheet_b, runs)

# %% [markdown]
# ## Checks against the paper

# %%
by = {name: s.set_index("speed_kmh") for name, s in series.items()}
zero, ten = by.get("0 deg, x_L = 0"), by.get("10 deg, x_L = 0")
rec = by[recon_label]
# The printed endpoints are at 20 and 50 km/h, 0° and 10°: without them there is nothing to compare.
has_endpoints = zero is not None and ten is not None and {20, 50} <= set(speeds_kmh)
t0_label = f"10°, t_0 = {reconstruction_contact_time_s:g} s"
# (label, series, grille slope, quantity, speed, documented difference or None)
endpoint_checks = [
    ("0°", zero, 0, "restitution", 20, None),
    ("0°", zero, 0, "ke_loss_percent", 20, None),
    ("0°", zero, 0, "restitution", 50, None),
    ("0°", zero, 0, "ke_loss_percent", 50, None),
    (
        "10°, x_L = 0",
        ten,
        10,
        "restitution",
        20,
        ("0.138", "without braking during contact 10° needs a smaller e"),
    ),
    (
        "10°, x_L = 0",
        ten,
        10,
        "restitution",
        50,
        ("-0.003", "without braking during contact 10° would need e < 0 (unphysical)"),
    ),
    (
        t0_label,
        rec,
        10,
        "restitution",
        20,
        (
            "0.176",
            "reconstruction inferred from the numbers; t_0 = 0.1 s gives "
            f"{at_01.restitution[20.0]:.5f}, which rounds to 0.176 and truncated to three "
            "decimals is 0.175 (that reading reproduces all eight endpoints at t_0 = 0.1 s; "
            f"the rounding window is {t_lo:.4f}-{t_hi:.4f} s)",
        ),
    ),
    (t0_label, rec, 10, "restitution", 50, None),
    (t0_label, rec, 10, "ke_loss_percent", 20, None),
    (t0_label, rec, 10, "ke_loss_percent", 50, None),
]
rows = []
if has_endpoints:  # the trends over the speeds where e is physical (found, and >= 0)
    trend_frames = {"0°": zero, "10° reconstruction": rec}
    e_falls, gaps = onebox.trend(trend_frames, "restitution", -1)
    for label, frame, slope, quantity, speed, documented in endpoint_checks:
        kw = (
            {"expect": "differs", "pinned": documented[0], "why": documented[1]}
            if documented
            else {}
        )
        name = "e" if quantity == "restitution" else "KE loss"
        quantity_label = run_case.tag(f"{name} at {speed} km/h, {label}", "vehicle", "pedestrian")
        unit = "%" if quantity == "ke_loss_percent" else ""
        rows.append(
            checks.check(
                quantity_label,
                printed(quantity, speed, slope),
                frame[quantity][speed],
                unit=unit,
                **kw,
            )
            if has_printed
            else checks.no_data(quantity_label, "-", no_printed, unit=unit)
        )
    some_t0 = run_case.tag(
        "some t_0 reproduces all four printed 10° values", "vehicle", "pedestrian"
    )
    rows += [
        checks.claim(some_t0, bool(len(window)), "")
        if has_printed
        else checks.no_data(some_t0, "-", no_printed),
        checks.claim(
            run_case.tag(
                onebox.trend_label("e decreases with speed (0° and 10° reconstruction)", gaps),
                "vehicle",
                "pedestrian",
            ),
            e_falls,
            "fewer than two speeds with a physical e",
        ),
        checks.claim(
            run_case.tag(
                onebox.trend_label(
                    "KE loss % increases with speed (0° and 10° reconstruction)", gaps
                ),
                "vehicle",
                "pedestrian",
            ),
            onebox.trend(trend_frames, "ke_loss_percent", 1)[0],
            "fewer than two speeds with a physical e",
        ),
        checks.check_within(
            run_case.tag(
                f"launch angle at 10° (μ = {impulse_ratio:g}) vs MADYMO's 9.7°–10.4°",
                "vehicle",
                "pedestrian",
            ),
            "9.7",
            "10.4",
            rec.launch_angle_deg.iloc[0],
            unit="deg",
        ),
    ]
else:
    rows.append(
        checks.no_data(
            "Figure 8 endpoints (20 and 50 km/h, 0° and 10°)",
            "-",
            "these parameters do not include the printed series",
        )
    )
rows += checks.sheet_checks(sheet_b, runs["printed inputs"], "Appendix B", "printed inputs")
sheet_b_values = sheet_values(throw(**b_inputs, vehicle_convention="sheet"))
rows.append(
    checks.agreement(
        "Appendix B under the sheet's vehicle convention equals the momentum run (P_B = 0)",
        sheet_b_values == runs["printed inputs"],
    )
)
eight = run_case.tag(
    "t_0 = 0.1 s reproduces all eight endpoints, truncated to 3 decimals then rounded",
    "vehicle",
    "pedestrian",
)
rows.append(
    checks.claim(eight, matches["truncated to 3, then rounded"] == len(readings), "")
    if has_printed
    else checks.no_data(eight, "-", no_printed)
)
solved_label = run_case.tag("Appendix B e (solved at 50 km/h, 0°)", "vehicle", "pedestrian")
if not has_printed:
    rows.append(checks.no_data(solved_label, "-", no_printed))
elif solved_50.result is not None:
    rows.append(checks.check(solved_label, "0.069", solved_50.restitution))
else:
    rows.append(checks.no_data(solved_label, "0.069", "no e in [0, 1]"))
check_table = checks.table(rows)
checks.save_checks(check_table, "04_onebox_toor", out_dir)
summary = check_table["status"].value_counts().to_dict()
display(
    Markdown(f"**{len(check_table)} checks**: " + ", ".join(f"{v} {k}" for k, v in summary.items()))
)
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
# (Any change makes this "not the paper's case": the checks are then shown, not asserted;
# with another vehicle, pedestrian, f_p or μ the paper printed no values for the case, and
# its printed values are not compared (no data). E.g.
# `make run NB=04 PARAMS='-p impulse_ratio 0.1'`.)
#
# * Raise `impulse_ratio` to 0.1: the launch angle at 10° drops to $10° - \arctan 0.1 = 4.3°$,
#   outside MADYMO's 9.7°–10.4°. Which $e$ does Toor–Araszewski then need?
# * Set `ground_drag` to 0.45: less drag lengthens the slide, so matching Eq 8 needs a smaller
#   $e$. At which speeds can $e \ge 0$ still match it?
# * Change `scan_contact_times_s` to `[0.0, 0.2, 0.005]`: how quickly do the 20 and 50 km/h
#   restitutions move with the contact time, and which printed value pins $t_0$ most tightly?
