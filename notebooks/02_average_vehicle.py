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
# # 02 · Average vehicle, 50th- and 95th-percentile males (Figures 4, 5, 6)
#
# **Paper section.** Brach (EVU 2016), *Average Vehicle, 50th Percentile and 95th Percentile
# Males*.
#
# **Question.** For a vehicle with the average mass, bonnet leading-edge height and bonnet
# angle of the six MADYMO vehicles ($m_c$ = 1642 kg, $b$ = 0.804 m, $\gamma$ = 71.3°), which
# $e$, $f_{pc}$ and $f_p$ reproduce each MADYMO run of Hamacher et al. (2012) at 20, 30, 35 and
# 40 km/h, and how do they, and the energy lost in the impact, change with speed?
#
# **Model.** The fit of notebook 01 for every run (`pedthrow.paper.section.analyse`, which calls
# `pedthrow.analysis.fit.fit_table`). Notebooks 02 and 03 share this pipeline and differ only in
# their
# parameters. The paper prints neither the vehicle's deceleration nor its contact distance
# for these fits: they are the two `assumed_*` parameters below, used where a run does not
# give them (the `assumed` column says where).
#
# **What an exact fit means.** Three targets (launch speed, launch angle, throw distance) and
# three parameters give an exact match whenever the solution is inside the bounds, because the
# system is triangular: $\theta = \gamma - \arctan\mu$ fixes $\mu$ whatever $e$; the launch
# speed, linear in $1 + e$, then fixes $e$; the throw distance then fixes $f_p$
# (`pedthrow.analysis.fit.closed_form`). A zero residual therefore says nothing about the model's
# adequacy, and "f_pc falls with speed" is the same statement as "the multibody launch angle
# rises with speed". Only a fit on a bound, a flag, or a coefficient outside its physical range
# carries information.
#
# **Data.** `results_csv` names the runs: by default the paper's MADYMO file,
# `data/madymo_hamacher2012.csv`, whose rows for this section are listed but **empty** (the
# Hamacher et al. values are not available to this project, nor the 95th-percentile male's mass
# and cg height). Any table in the run-table schema (`data/README.md`) can be given instead:
# `make run NB=02 PARAMS='-p results_csv examples/multibody_runs.csv'` draws the figures and
# evaluates the paper's claims on those runs, saying that they are not the paper's. Such a table
# is fitted whole: `vehicle`, `pedestrians` and `speeds_kmh` select rows of the paper's file
# only (with a table of one's own they set only the self-check).
#
# **Produces.** `figures/fig4_impact_energy_loss`, `fig5_impact_coefficients`,
# `fig6_percent_energy_loss` (PNG, PDF and the plotted data as CSV); the checks table
# `figures/checks/02_average_vehicle.csv`. Runs in a few seconds.

# %% tags=["parameters"]
results_csv: str = "data/madymo_hamacher2012.csv"  # run table (data/README.md), from the root
vehicle: str = "average"  # the section's vehicle preset (data/vehicles.csv)
pedestrians: list = ["male50", "male95"]  # the section's pedestrian presets
speeds_kmh: list = [20.0, 30.0, 35.0, 40.0]  # vehicle speeds of the paper's runs, km/h
subject: str = "the average vehicle"  # the paper's name for its vehicle, in titles
figures: list = ["fig4", "fig5", "fig6"]  # figures drawn (pedthrow.paper.section.FIGURES)
claims: list = ["all"]  # the paper's checks run (starts of their names; "all")
notebook: str = "02_average_vehicle"  # name of the checks table
assumed_vehicle_decel_g: float = 0.8  # a_2 (f_c) in g: not printed for these fits (SUV sheet value)
assumed_contact_distance_m: float = 0.0  # x_L in m: not printed for these fits
selfcheck_vehicle: str = "average"  # complete preset for the self-check if `vehicle` lacks values
selfcheck_restitution: float = 0.4  # e used for the round-trip self-check
selfcheck_impulse_ratio: float = 0.8  # mu used for the round-trip self-check
selfcheck_ground_drag: float = 0.42  # f_p used for the round-trip self-check
figures_dir: str = ""  # output folder for figures and checks; empty means the project's figures/

# %%
import numpy as np
from IPython.display import Markdown, display

from pedthrow import data
from pedthrow.analysis.fit import round_trip
from pedthrow.model.impact import impact
from pedthrow.notebook import params
from pedthrow.notebook.figure import saved_figure
from pedthrow.paper import checks, section
from pedthrow.present import plotting

run_case = params.case_of(notebook, globals())  # checks every parameter's range
# presets by their canonical names ("suv" is "SUV"): the MADYMO rows are looked up by them
vehicle, pedestrians, selfcheck_vehicle = run_case.resolved(
    "vehicle", "pedestrians", "selfcheck_vehicle"
)
what = run_case.subject(subject)  # the paper's words, or the preset computed
out_dir = plotting.figures_dir(figures_dir)
sec = section.analyse(
    results_csv,
    vehicle=vehicle,
    pedestrians=pedestrians,
    speeds_kmh=speeds_kmh,
    vehicle_decel_g=assumed_vehicle_decel_g,
    contact_distance_m=assumed_contact_distance_m,
    what=what,
)
results = sec.results
n_fitted = int((results.status == "fitted").sum())
veh = data.vehicle(vehicle)
unprinted = [k for k in ("mass_kg", "impact_angle_deg") if veh.get(k) is None]
if sec.paper_cases:
    about = (
        f"The paper's own runs for {what} (vehicle preset `{vehicle}`: "
        if "vehicle" not in run_case.changed
        else f"Runs of the paper's MADYMO file for {what} (`{vehicle}`: "
    ) + (
        f"not printed in the paper: {', '.join(unprinted)}; {veh.source})."
        if unprinted
        else f"m_c = {veh.get('mass_kg')} kg, γ = {veh.get('impact_angle_deg')}°; {veh.source})."
    )
else:
    *others, last = (f"`{n}`" for n in params.SELECTS_FROM["results_csv"])
    selecting = f"{', '.join(others)} and {last}"
    about = (
        "**These are not the paper's runs:** the paper's claims are evaluated on them below, "
        f"but nothing is compared with the paper's values. All {len(results)} runs of "
        f"`{sec.file}` are fitted: {selecting} select rows of the paper's file only, and here "
        "set only the self-check and the constant-loss example below."
    )
display(Markdown(f"**{n_fitted} of {len(results)} runs fitted.** Data: {sec.source}. {about}"))
results[
    [
        "run_id",
        "vehicle",
        "pedestrian",
        "speed_kmh",
        "status",
        "restitution",
        "impulse_ratio",
        "ground_drag",
        "mu_over_mu_c",
        "ke_loss_percent",
        "projection",
        "assumed",
        "flags",
    ]
]

# %% [markdown]
# ## The figures
#
# Only fitted runs are plotted, one line per pedestrian; the runs that wait for data are named
# on each figure, and every title names the data's source. The CSV beside each figure lists
# every run with its status.

# %%
figs = section.draw(sec, figures, out_dir)
for fig, png in zip(figs, section.figure_files(figures, out_dir), strict=True):
    display(saved_figure(fig, png))

# %% [markdown]
# ## Self-check: the method on a round trip (not a reproduction)
#
# The forward model is run from known $e$, $\mu$, $f_p$ at each speed; the fit is given only the
# resulting launch speed, launch angle and throw distance and must find the three parameters
# again. It always does, whenever they are inside the bounds: three targets fix three
# parameters through the triangular system above, but for one case. Where the pedestrian does
# not slide (at low speed), every $f_p$ from $V_{px}/v_y$ up gives the same throw: the fit
# reports that smallest one as not determined (`ground_drag_determined`), and the check asks
# only that it not lie above the $f_p$ the model was run with. This tests the fitting method,
# not the paper.

# %%
trip_vehicle = selfcheck_vehicle if unprinted else vehicle
tv = data.vehicle(trip_vehicle)
# male50 if no pedestrian asked for has values (the self-check names the one it uses)
sp = data.pedestrian(
    next((p for p in pedestrians if data.pedestrian(p).get("mass_kg") is not None), "male50")
)
trip = round_trip(
    np.asarray(speeds_kmh) / 3.6,
    restitution=selfcheck_restitution,
    impulse_ratio=selfcheck_impulse_ratio,
    ground_drag=selfcheck_ground_drag,
    vehicle_mass=tv.get("mass_kg"),
    pedestrian_mass=sp.get("mass_kg"),
    impact_angle=np.radians(tv.get("impact_angle_deg")),
    launch_height=sp.get("cg_height_m"),
    vehicle_decel=assumed_vehicle_decel_g,
    contact_distance=assumed_contact_distance_m,
)
display(
    Markdown(
        f"Self-check on the `{trip_vehicle}` vehicle"
        + (f" (the `{vehicle}` preset has no {', '.join(unprinted)})" if unprinted else "")
        + f" with `{sp.name}`: e = {selfcheck_restitution}, μ = {selfcheck_impulse_ratio}, "
        f"f_p = {selfcheck_ground_drag}."
    )
)
assert (trip.max_abs_error < 1e-6).all(), trip  # the fit recovers what the model was run with
trip.round(6)

# %% [markdown]
# ## Constant $e$ and $\mu$ give a speed-independent percentage loss
#
# The paper: "If the impact parameters $e$ and $\mu$ are constant for a range of initial vehicle
# speeds, the percentage energy loss remains constant over that speed range." Eq 5 is
# proportional to $v_c^2$, as is the vehicle's initial kinetic energy.

# %%
constant = impact(
    np.asarray(speeds_kmh) / 3.6,
    tv.get("mass_kg"),
    sp.get("mass_kg"),
    np.radians(tv.get("impact_angle_deg")),
    selfcheck_restitution,
    selfcheck_impulse_ratio,
)
display(
    Markdown(
        "KE loss at "
        + ", ".join(
            f"{v:g} km/h: {p:.6f} %"
            for v, p in zip(speeds_kmh, constant.ke_loss_percent, strict=True)
        )
    )
)
assert np.ptp(constant.ke_loss_percent) < 1e-12 * constant.ke_loss_percent.max()

# %% [markdown]
# ## The paper's claims
#
# For the paper's case (its vehicle, pedestrians and speeds, on its MADYMO file), each claim
# asked for (`claims`) is a check against the paper ("no data" until the MADYMO values are
# filled in). For any other case (another vehicle, pedestrians or speeds, or a run table of
# one's own), each of those checks is "no data: not the paper's case"; on a table of one's own
# the same claims are then evaluated on its runs and reported, not compared with the paper.
# The self-check of the method is a check in every case.

# %%
same_case = sec.paper_cases and run_case.same_case  # every parameter of the case the paper's
asked = section.claims(sec, claims)  # the paper's checks asked for
rows = asked if same_case else checks.not_compared(asked, sec.what)
rows.append(checks.round_trip_check(trip))
check_table = checks.table(rows)
checks.save_checks(check_table, notebook, out_dir)
display(Markdown(checks.waiting_for_data(results)))
shown = check_table.drop(columns="expected")
if not sec.paper_data:  # the checks, then the same claims evaluated on a table of one's own
    display(
        shown,
        Markdown(f"The paper's claims evaluated on {sec.what}, not compared with the paper:"),
    )
    shown = section.user_claims(sec, claims)
shown

# %%
if run_case.paper:
    checks.assert_expected(check_table)
else:
    display(Markdown(run_case.note))

# %% [markdown]
# ## Try it
#
# * `make run NB=02 PARAMS='-p results_csv examples/multibody_runs.csv'`: the template's runs
#   (one MADYMO, the rest synthetic) fitted, drawn and judged, with their flags.
# * Change `selfcheck_restitution` to 0.9 and `selfcheck_impulse_ratio` to 1.5: does the fit
#   still find them? Where does μ stand against the critical ratio $\tan\gamma/(1+e)$?
# * Once the MADYMO values are in `data/madymo_hamacher2012.csv`, change
#   `assumed_contact_distance_m` to 1.0: how much do the fitted $e$ and $f_{pc}$ depend on it?
