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
# # 01 · Single case: SUV, 50th-percentile male, 40 km/h (Table 1, Appendix A)
#
# **Paper section.** Brach (EVU 2016), *Comparison of Pedestrian Throw Model with Multibody
# Results*: the sample match of one MADYMO run (Table 1) and its full spreadsheet (Appendix A).
#
# **Question.** Which coefficient of restitution $e$, impulse ratio $\mu = f_{pc}$ and
# pedestrian–ground drag $f_p$ make the enhanced Han–Brach model give the MADYMO launch speed,
# launch angle and throw distance? Run with them, does the model reproduce every row of
# Appendix A?
#
# **Model.** Point-mass impact on the bonnet ($\gamma = 76.6°$ from the vertical) with the
# braking impulse $P_B = -f_c m_c g\,t_0$ during contact ($t_0 = x_L / v_c$); ballistic flight
# from the cg height; ground impact that removes $f_p$ times the vertical landing speed; slide
# to rest at $f_p g$; the vehicle to rest at $a_2 g$. The fit is bounded least squares
# ($0 \le e \le 1$, $\mu \ge 0$, $f_p > 0$) on residuals in m/s, degrees and metres, as in the
# paper (`pedthrow.analysis.fit.fit_throw`).
#
# **Produces.** Table 1 reproduced; Appendix A row by row, three ways, and under the sheet's
# vehicle convention (inferred from its numbers); the trajectory figure
# `figures/fig1_suv_trajectory.{png,pdf,csv}` (the quantities of the paper's Figure 1); the
# energy account `figures/ext_suv_energy_account.{png,pdf,csv}`; the checks table
# `figures/checks/01_single_suv_case.csv`. Runs in a few seconds.

# %% tags=["parameters"]
vehicle: str = "SUV"  # vehicle preset from data/vehicles.csv
pedestrian: str = "male50"  # pedestrian preset from data/pedestrians.csv (cg 0.959 m, Appendix A)
speed_kmh: float = 40.0  # vehicle speed at first contact, km/h
figures_dir: str = ""  # output folder for figures and checks; empty means the project's figures/

# %%
import matplotlib.pyplot as plt
import numpy as np
import pandas as pd
from IPython.display import Markdown, display

from pedthrow import data, paths
from pedthrow.analysis.fit import closed_form, fit_throw
from pedthrow.model.energy import energy_account
from pedthrow.model.impact import max_energy_impulse_ratio, vehicle_speed_from_momentum
from pedthrow.model.throw import (
    contact_distance_from_braking_impulse,
    throw,
    trajectory,
    vehicle_path,
    vehicle_speed_after,
)
from pedthrow.notebook import params
from pedthrow.notebook.figure import saved_figure
from pedthrow.paper import checks
from pedthrow.paper.sheet import comparison, inputs_from_sheet, sheet_values
from pedthrow.present import plotting

run_case = params.notebook_case(
    "01_single_suv_case", vehicle=vehicle, pedestrian=pedestrian, speed_kmh=speed_kmh
)
# presets by their canonical names ("suv" is "SUV"): the MADYMO row is looked up by them
vehicle, pedestrian = run_case.resolved("vehicle", "pedestrian")
veh, ped = data.vehicle(vehicle), data.pedestrian(pedestrian)
params.require(
    veh,
    ("mass_kg", "impact_angle_deg", "decel_g", "contact_distance_m", "uniform_distance_m"),
    "vehicle",
    "01",
)
params.require(ped, ("mass_kg", "cg_height_m"), "pedestrian", "01")
vehicle_speed = speed_kmh / 3.6  # m/s
out_dir = plotting.figures_dir(figures_dir)
paper_case = run_case.paper
madymo = pd.read_csv(paths.DATA / "madymo_hamacher2012.csv", comment="#")
row = madymo[
    (madymo.vehicle == vehicle)
    & (madymo.pedestrian == pedestrian)
    & (madymo.speed_kmh == speed_kmh)
]
have_madymo = len(row) == 1 and row.iloc[0][["launch_speed_m_per_s"]].notna().all()
fixed = dict(
    vehicle_speed=vehicle_speed,
    vehicle_mass=veh.get("mass_kg"),
    pedestrian_mass=ped.get("mass_kg"),
    impact_angle=np.radians(veh.get("impact_angle_deg")),
    launch_height=ped.get("cg_height_m"),
    vehicle_decel=veh.get("decel_g"),
    contact_distance=veh.get("contact_distance_m"),
    uniform_distance=veh.get("uniform_distance_m"),
)
display(Markdown(run_case.note or "The paper's case: the checks at the end are asserted."))
pd.Series({k: v for k, v in fixed.items()}, name="fixed inputs (SI)").to_frame()

# %% [markdown]
# ## Table 1: the least-squares match
#
# The MADYMO triple is the one row of `data/madymo_hamacher2012.csv` that has values (quoted in
# Brach's Table 1). The fit starts from the analytic match and from a grid of points and keeps
# the best (`FitResult.starts`).

# %%
if have_madymo:
    target = row.iloc[0]
    fit = fit_throw(
        target.launch_speed_m_per_s,
        target.launch_angle_deg,
        target.throw_distance_m,
        **fixed,
    )
    table1 = pd.DataFrame(
        {
            "launch speed, m/s": [target.launch_speed_m_per_s, fit.launch_speed],
            "launch angle, deg": [target.launch_angle_deg, fit.launch_angle_deg],
            "throw distance, m": [target.throw_distance_m, fit.throw_distance],
        },
        index=["MADYMO (Hamacher et al. 2012)", "impact model (pedthrow fit)"],
    ).round(2)
    display(table1)
    display(
        Markdown(
            f"Fitted: **e = {fit.restitution:.3f}**, **f_pc = μ = {fit.impulse_ratio:.4f}**, "
            f"**f_p = {fit.ground_drag:.4f}**; residual sum of squares {fit.residual_ssq:.4f}; "
            f"active bounds: {', '.join(fit.active_bounds) or 'none'}; critical impulse ratio "
            f"μ_c = {fit.critical_impulse_ratio:.3f} "
            f"({'μ ≤ μ_c' if fit.below_critical else 'μ > μ_c'}); {fit.starts} starting points."
        )
    )
else:
    fit = None
    # Without a MADYMO triple to fit, the run is the forward model with Table 1's coefficients.
    table1_coefficients = {
        k: inputs_from_sheet(data.sheet("appendix_a"))[k]
        for k in ("restitution", "impulse_ratio", "ground_drag")
    }
    # Table 1's μ is the SUV's; at another vehicle's impact angle it may exceed Eq 5's limit
    # (a contact that creates energy): the run then takes the largest μ that does not
    mu_limit = float(
        max_energy_impulse_ratio(fixed["impact_angle"], table1_coefficients["restitution"])
    )
    mu_table1 = table1_coefficients["impulse_ratio"]
    forward_how = "forward model, Table 1's e, μ, f_p"
    if mu_table1 > mu_limit:
        table1_coefficients["impulse_ratio"] = mu_limit
        forward_how = "forward model, Table 1's e and f_p, μ at Eq 5's limit"
    forward = throw(**fixed, **table1_coefficients)
    display(
        Markdown(
            f"**No MADYMO values for {vehicle} / {pedestrian} / {speed_kmh:g} km/h** in "
            "`data/madymo_hamacher2012.csv`: nothing to fit. **This run is the forward model** "
            f"for {vehicle}, {pedestrian} at {speed_kmh:g} km/h with Table 1's fitted "
            f"coefficients (e = {table1_coefficients['restitution']:.2f}, "
            + (
                f"μ = {table1_coefficients['impulse_ratio']:.2f}, "
                if mu_table1 <= mu_limit
                else f"μ = {mu_limit:.2f} instead of Table 1's {mu_table1:.2f}, which at this "
                f"vehicle's impact angle of {veh.get('impact_angle_deg'):g}° exceeds Eq 5's limit "
                f"{mu_limit:.2f} for e = {table1_coefficients['restitution']:.2f}, a contact that "
                "would create energy; "
            )
            + f"f_p = {table1_coefficients['ground_drag']:.2f}): launch speed "
            f"{float(forward.launch_speed):.2f} m/s at {float(forward.launch_angle_deg):.2f}°, "
            f"throw distance {float(forward.throw_distance):.2f} m. Appendix A below is the "
            "paper's own case (SUV, male50, 40 km/h), whatever the parameters."
        )
    )

# %% [markdown]
# In the paper's case, $e$ ends on its upper bound 1: no $e \le 1$ gives the MADYMO launch
# speed of 9.4 m/s, so the fit trades launch speed against launch angle (both move with $\mu$, since
# $\theta = \gamma - \arctan\mu$ in this model) and matches the throw distance exactly with $f_p$.
# That is why the paper's Table 1 prints 9.3 m/s for the model against MADYMO's 9.4 m/s, and why
# Appendix A prints θ = 17.47° rather than 17.50°.
#
# ## Exact by construction, and what the weights do
#
# Three targets and three parameters give an exact match whenever the solution is inside the
# bounds: the system is triangular. $\theta = \gamma - \arctan\mu$ fixes $\mu$ whatever $e$;
# the launch speed, linear in $1 + e$, then fixes $e$; the throw distance then fixes $f_p$
# (`pedthrow.analysis.fit.closed_form`). A zero residual therefore says nothing about the model's
# adequacy. Table 1 is the informative case: the closed form needs $e > 1$, so the fit ends on
# the bound and the result depends on how the three residuals are weighed against each other.
# The paper's residuals are in m/s, degrees and m, unweighted; `fit_throw(..., sd=...)` divides
# each by a standard deviation, and $\sigma_\theta = 180/\pi$ ° is the angle in radians. The
# sensitivity is $\partial(e, \mu, f_p)/\partial(V, \theta, s)$ at the fit (zero row for $e$ on
# its bound).

# %%
if have_madymo:
    targets = (target.launch_speed_m_per_s, target.launch_angle_deg, target.throw_distance_m)
    cf = closed_form(*targets, **fixed)
    weightings = {
        "degrees (the paper: σ = 1 m/s, 1°, 1 m)": None,
        "radians (σ = 1 m/s, 57.3°, 1 m)": (1.0, np.degrees(1.0), 1.0),
        "launch speed precise (σ_V = 0.05 m/s)": (0.05, 1.0, 1.0),
    }
    fits = {name: fit_throw(*targets, **fixed, sd=sd) for name, sd in weightings.items()}
    weighting = pd.DataFrame(
        [
            {
                "fit": "closed form (exact, bounds ignored)",
                "e": cf.restitution,
                "μ": cf.impulse_ratio,
                "f_p": cf.ground_drag,
                "launch speed, m/s": targets[0],
                "launch angle, deg": targets[1],
                "throw distance, m": targets[2],
            }
        ]
        + [
            {
                "fit": f"least squares, {name}",
                "e": f.restitution,
                "μ": f.impulse_ratio,
                "f_p": f.ground_drag,
                "launch speed, m/s": f.launch_speed,
                "launch angle, deg": f.launch_angle_deg,
                "throw distance, m": f.throw_distance,
            }
            for name, f in fits.items()
        ]
    ).set_index("fit")
    display(Markdown("Why the closed form is not a fit here: " + "; ".join(cf.reasons) + "."))
    display(weighting.round(4))
    sensitivity = pd.DataFrame(
        fit.sensitivity,
        index=["e", "μ", "f_p"],
        columns=["per m/s of V", "per deg of θ", "per m of s"],
    )
    display(Markdown("Sensitivity of the paper's (degree-weighted) fit to the targets:"))
    display(sensitivity.round(5))
    deg, rad = (
        fits["degrees (the paper: σ = 1 m/s, 1°, 1 m)"],
        fits["radians (σ = 1 m/s, 57.3°, 1 m)"],
    )
    # Issue 10: radians gives mu ~ 1.705, 9.40 m/s, 17.0 deg; degrees 1.673, 9.27 m/s, 17.47 deg
    assert abs(rad.impulse_ratio - 1.705) < 1e-3 and round(rad.launch_speed, 2) == 9.40
    assert round(rad.launch_angle_deg, 1) == 17.0
    assert round(deg.impulse_ratio, 3) == 1.673 and round(deg.launch_speed, 2) == 9.27
    assert round(deg.launch_angle_deg, 2) == 17.47

# %% [markdown]
# In the paper's case (its MADYMO triple; a run without one fits nothing, and the cell above is
# empty), weighted in radians, the angle residual counts 57 times less, so the fit gives up the
# angle (17.0° against MADYMO's 17.5°) to get the launch speed right (9.40 m/s); μ rises from
# 1.673 to about 1.70. Table 1's μ = 1.67 is a consequence of the paper's choice of units, not
# of the data alone.
#
# ## Appendix A, row by row
#
# Three runs of the same model:
#
# * **printed inputs**: the sheet's inputs as printed (μ = 1.67, f_p = 0.49, x_L = 1.11 m);
# * **refit**: the fit above (the unrounded μ and f_p the sheet was computed with);
# * **refit, x_L from P_B**: the sheet's printed P_B = −1333.70 N·s implies
#   $x_L = -P_B v_c / (a_2 m_c g)$, slightly more than the printed 1.11 m; the fit repeated with it.

# %%
sheet_a = data.sheet("appendix_a")
printed_inputs = inputs_from_sheet(sheet_a)
runs = {"printed inputs": sheet_values(throw(**printed_inputs))}
printed_pb = next(float(r["printed"]) for r in sheet_a if r["key"] == "braking_impulse")
x_l_from_pb = float(
    contact_distance_from_braking_impulse(
        printed_pb,
        printed_inputs["vehicle_speed"],
        printed_inputs["vehicle_mass"],
        printed_inputs["vehicle_decel"],
        printed_inputs["gravity"],
    )
)
if paper_case and fit is not None:
    runs["refit"] = sheet_values(fit.result)
    fit_pb = fit_throw(
        target.launch_speed_m_per_s,
        target.launch_angle_deg,
        target.throw_distance_m,
        **{**fixed, "contact_distance": x_l_from_pb},
    )
    runs["refit, x_L from P_B"] = sheet_values(fit_pb.result)
compare = comparison(sheet_a, runs)
display(
    Markdown(
        f"x_L implied by the printed P_B: **{x_l_from_pb:.4f} m** "
        f"(printed {printed_inputs['contact_distance']:.2f} m)."
    )
)
compare

# %% [markdown]
# **Reading the table.** With the refit and the contact distance implied by the printed
# $P_B$, every pedestrian row and $P_B$ match the sheet. The four rows that still differ,
# $v'_{c0}$, $s_2$, $s_{veh}$ and $d$, all follow from the vehicle's speed after contact
# ($s_2 = v'^2/(2 a_2 g)$, $s_{veh} = x_L + s_1 + s_2$, $d = s_{veh} - s_p$). The $x$-momentum
# balance $m_c v'_c = m_c v_c + P_B - m_p V_{px}$, evaluated below with the sheet's own $P_B$
# and launch velocity, does not give the sheet's $v'_{c0}$, so that row does not come from
# these equations. The next section identifies a formula that does.

# %%
printed_a = {r["key"]: float(r["printed"]) for r in sheet_a if r["printed"]}
momentum_vehicle_speed = vehicle_speed_from_momentum(
    printed_inputs["vehicle_speed"],
    printed_inputs["vehicle_mass"],
    printed_inputs["pedestrian_mass"],
    printed_a["launch_speed"],
    np.radians(printed_a["launch_angle_deg"]),
    printed_a["braking_impulse"],
)
display(
    Markdown(
        "Vehicle speed after contact from the x-momentum balance with the sheet's own P_B and "
        f"launch: **{float(momentum_vehicle_speed):.3f} m/s**; the sheet prints "
        f"{printed_a['vehicle_speed_after']:.2f} m/s."
    )
)

# %% [markdown]
# ## Appendix A under the sheet's vehicle convention (an inference from the numbers)
#
# The paper does not print how its sheet computes $v'_{c0}$. One formula reproduces every
# vehicle row: the **braking-free** impact result with the braking impulse then shared over
# the combined mass,
#
# $$v'_{c0} = V_{cx}(P_B = 0) + \frac{P_B}{m_c + m_p}.$$
#
# pedthrow runs it with `vehicle_convention="sheet"` (`pedthrow.model.throw.vehicle_speed_after`;
# `pedthrow case --vehicle-convention sheet`); the pedestrian rows do not change. It is an
# inference, not the paper's statement, and it is not momentum-consistent: compared with the
# momentum balance it leaves the vehicle faster by
# $-P_B\,m_p [1 - \cos\gamma(\cos\gamma + \mu\sin\gamma)] / [m_c (m_c + m_p)]$.
# Without braking ($P_B = 0$, Appendix B) the two conventions coincide. pedthrow's default
# stays `"momentum"`.

# %%
sheet_runs = {
    "printed inputs, sheet convention": sheet_values(
        throw(**printed_inputs, vehicle_convention="sheet")
    )
}
if paper_case and fit is not None:
    refit_pb_inputs = {
        **fixed,
        "contact_distance": x_l_from_pb,
        "restitution": fit_pb.restitution,
        "impulse_ratio": fit_pb.impulse_ratio,
        "ground_drag": fit_pb.ground_drag,
    }
    sheet_runs["refit, x_L from P_B, momentum"] = runs["refit, x_L from P_B"]
    sheet_runs["refit, x_L from P_B, sheet convention"] = sheet_values(
        throw(**refit_pb_inputs, vehicle_convention="sheet")
    )
compare_sheet = comparison(sheet_a, sheet_runs).drop(
    columns="documented difference (printed inputs)"
)
compare_sheet

# %%
speed_after = {
    convention: float(
        vehicle_speed_after(
            printed_inputs["vehicle_speed"],
            printed_inputs["vehicle_mass"],
            printed_inputs["pedestrian_mass"],
            printed_inputs["impact_angle"],
            printed_inputs["restitution"],
            printed_inputs["impulse_ratio"],
            printed_a["braking_impulse"],
            vehicle_convention=convention,
        )
    )
    for convention in ("momentum", "sheet")
}
momentum_error = speed_after["sheet"] - speed_after["momentum"]
surplus = printed_inputs["vehicle_mass"] * momentum_error  # N·s
display(
    Markdown(
        f"With the sheet's printed inputs and its printed P_B = {printed_a['braking_impulse']:.2f}"
        f" N·s, the sheet's convention gives **v'c0 = {speed_after['sheet']:.3f} m/s** (printed "
        f"{printed_a['vehicle_speed_after']:.2f}) and the momentum-consistent impact "
        f"{speed_after['momentum']:.3f} m/s. The sheet's convention leaves the vehicle "
        f"**{momentum_error:+.3f} m/s** too fast: a momentum surplus of "
        f"{surplus:+.1f} N·s, {100 * surplus / -printed_a['braking_impulse']:.1f} % of |P_B|, "
        "that no force supplies."
    )
)

# %% [markdown]
# **Reading the table.** Under the sheet's convention the refit with $x_L$ from $P_B$
# reproduces every row of Appendix A, $v'_{c0}$ 9.95, $s_2$ 6.31, $s_{veh}$ 7.42, $t_c$ 1.38 and
# $d = -4.98$ included. From the printed (rounded) inputs, $d$ still differs because $s_p$ does
# (12.39: the rounded $f_{pc}$ and $f_p$). The checks below give these rows their own status,
# "reproduced under the sheet's convention (inferred)".

# %% [markdown]
# ## The trajectory (the quantities of the paper's Figure 1)
#
# The pedestrian's path from first contact to rest and the vehicle's front, from the fitted case
# (the forward model where there is nothing to fit; the title says which)
# (`pedthrow.model.throw.trajectory`, `pedthrow.model.throw.vehicle_path`). The contact phase is
# drawn as
# the pedestrian carried at launch height over $x_L$: the point-mass model does not resolve it.

# %%
case = fit.result if fit is not None else forward
how = "fit to MADYMO" if fit is not None else forward_how
computed = params.case_label(vehicle, pedestrian, speed_kmh)  # e.g. "SUV, male50, 40 km/h"
with plotting.style():
    fig, (ax1, ax2) = plt.subplots(2, 1, figsize=(7.0, 6.0), constrained_layout=True)
    fig_data = plotting.plot_case(
        ax1,
        ax2,
        case,
        title=f"{computed} ({how})\n"
        f"$s_p$ = {float(case.throw_distance):.2f} m, d = {float(case.rest_gap):.2f} m",
    )
    png = plotting.save_figure(fig, "fig1_suv_trajectory", fig_data, out_dir)
    display(saved_figure(fig, png))
ped_path, veh_path = trajectory(case), vehicle_path(case)
ahead = veh_path["x"] > np.interp(veh_path["t"], ped_path["t"], ped_path["x"]) + 1e-9
if ahead.any():
    display(
        Markdown(
            f"The pedestrian leaves with a horizontal speed of "
            f"{float(case.impact.pedestrian_vx):.2f} m/s, less than the vehicle's "
            f"{float(case.vehicle_speed_after):.2f} m/s: the vehicle's front passes under the "
            f"airborne pedestrian from t = {veh_path['t'][ahead].min():.2f} s to "
            f"{veh_path['t'][ahead].max():.2f} s. The model, like the paper, assumes no further "
            "contact after launch."
        )
    )

# %% [markdown]
# ## Where the energy goes (the paper's kinetic-energy accounting)
#
# `pedthrow.model.energy.energy_account` books the case of the trajectory above (fitted, or the
# forward model) from first contact to rest: the
# vehicle's initial kinetic energy and the potential energy of the pedestrian's cg falling
# from $h$, against the contact (the brake's work over the vehicle's speed during contact,
# which falls from $v_c$ to $V_{cx}$: between $-P_B V_{cx}$ and $-P_B v_c$, booked at the mean
# speed; and the contact's own dissipation, the rest of the contact's drop, as a range beside
# Eq 5's braking-free impact loss), the vehicle's small vertical velocity taken by the road,
# the pedestrian's ground impact and slide, and the vehicle's braking to rest. Every term
# comes from the model's own impulses, velocities and distances; the account closes by
# construction (its terms telescope; sources minus sinks below). The terms span four decades,
# so the panel draws one dot per term on a logarithmic axis of percent of the vehicle's
# initial energy, each value written beside it; the impact-loss terms also give their share
# of $\tfrac12 \bar m v_c^2$, the most a plastic head-on impact of the two masses could
# dissipate. A term that comes out negative is booked on the other side under a name that
# says so, so that every term reads as a positive amount of energy. Under the sheet's vehicle
# convention a third source appears: the kinetic energy its too-fast vehicle gains. (On a
# road grade, `throw(..., road_grade=φ)`, the account adds each body's climb and the two
# places where the model holds a speed while the bodies climb, the contact and the vehicle's
# uniform travel; the explorer, notebook 06, has a grade slider. The sheets' road is level,
# so here those four terms are zero and not drawn.)

# %%
with plotting.style():
    fig, ax = plt.subplots(figsize=(8.0, 4.4), constrained_layout=True)
    account_table = plotting.plot_energy_split(ax, case, veh.get("mass_kg"), ped.get("mass_kg"))
    fig.suptitle(f"{computed} ({how}): energy from first contact to rest")
    png = plotting.save_figure(fig, "ext_suv_energy_account", account_table, out_dir)
    display(saved_figure(fig, png))
accounts = {
    ("fitted case (momentum)" if fit is not None else how): (
        energy_account(case, veh.get("mass_kg"), ped.get("mass_kg"))
    )
}
if paper_case and fit is not None:
    accounts["refit, x_L from P_B, sheet convention"] = energy_account(
        throw(**refit_pb_inputs, vehicle_convention="sheet"), veh.get("mass_kg"), ped.get("mass_kg")
    )
energy_table = pd.concat(
    {name: a.table().set_index("description")["energy_J"] for name, a in accounts.items()}, axis=1
)
energy_table.loc["sources - sinks"] = [a.residual for a in accounts.values()]
for a in accounts.values():
    assert abs(a.residual) < 1e-9 * a.vehicle_ke
energy_table.round(1)

# %% [markdown]
# ## Checks against the paper
#
# Each printed number is compared at its printed precision. "differs" rows state why and are
# pinned to the reproduced value (`pedthrow.paper.checks`): the assertion below fails if a check's
# outcome changes. For any other case than the paper's, there is nothing to check.

# %%
rows = []
if paper_case and fit is not None:
    t1 = pd.read_csv(paths.PUBLISHED / "table1.csv", comment="#").set_index("model")
    model = t1.loc["Impact model"]
    rows += [
        checks.check("Table 1: e", "1.00", fit.restitution),
        checks.check("Table 1: f_pc", "1.67", fit.impulse_ratio),
        checks.check("Table 1: f_p", "0.49", fit.ground_drag),
        checks.check(
            "Table 1: model launch speed",
            f"{model.launch_speed_m_per_s}",
            fit.launch_speed,
            unit="m/s",
        ),
        checks.check(
            "Table 1: model launch angle",
            f"{model.launch_angle_deg}",
            fit.launch_angle_deg,
            unit="deg",
        ),
        checks.check(
            "Table 1: model throw distance",
            f"{model.throw_distance_m}",
            fit.throw_distance,
            unit="m",
        ),
        checks.claim("fitted μ at or below the critical impulse ratio", fit.below_critical, ""),
    ]
    why_sheet = (
        "momentum balance gives v'c0 = 9.93 m/s; the sheet's convention V_cx(P_B = 0) + "
        "P_B/(m_c + m_p), inferred from the numbers (not printed), gives 9.95 and this row; it "
        f"is not momentum-consistent ({momentum_error:+.3f} m/s)"
    )
    vehicle_rows = ("vehicle_speed_after", "vehicle_braking_distance", "vehicle_travel")
    by_key = {r["key"]: r for r in sheet_a if r["section"] == "output"}
    printed_sheet = sheet_runs["printed inputs, sheet convention"]
    rows += checks.sheet_checks(
        sheet_a, runs["printed inputs"], "Appendix A", "printed inputs", skip=vehicle_rows
    )
    rows += [
        checks.check_conventions(
            f"Appendix A {by_key[k]['symbol']} (printed inputs)",
            by_key[k]["printed"],
            runs["printed inputs"][k],
            printed_sheet[k],
            unit=by_key[k]["unit"],
            pinned=by_key[k]["reproduced"],
            why=why_sheet,
        )
        for k in vehicle_rows
    ]
    refit_momentum = runs["refit, x_L from P_B"]
    refit_sheet = sheet_runs["refit, x_L from P_B, sheet convention"]
    pinned_momentum = {
        "vehicle_speed_after": "9.93",
        "vehicle_braking_distance": "6.29",
        "vehicle_travel": "7.40",
        "rest_gap": "-5.00",
    }
    rows += checks.sheet_checks(
        sheet_a,
        refit_momentum,
        "Appendix A",
        "refit, x_L from P_B",
        documented={},  # every other row must reproduce
        skip=("braking_impulse", *pinned_momentum),  # P_B matches by construction
    )
    rows += [
        checks.check_conventions(
            f"Appendix A {by_key[k]['symbol']} (refit, x_L from P_B)",
            by_key[k]["printed"],
            refit_momentum[k],
            refit_sheet[k],
            unit=by_key[k]["unit"],
            pinned=pinned,
            why=why_sheet,
        )
        for k, pinned in pinned_momentum.items()
    ]
    text = {
        r["quantity"]: r
        for r in data.read_csv(paths.PUBLISHED / "text_values.csv")
        if r["case"] == "SUV + 50th male"
    }
    rows += [
        checks.check("text: range R", text["range"]["printed"], fit_pb.result.range, unit="m"),
        checks.check(
            "text: slide distance s",
            text["slide_distance"]["printed"],
            fit_pb.result.slide_distance,
            unit="m",
            expect="differs",
            pinned="4.1",
            why="the text's 4.2 m disagrees with the sheet's own 4.13 m, which rounds to 4.1",
        ),
        checks.check_conventions(
            "text: rest gap d",
            text["rest_gap"]["printed"],
            refit_momentum["rest_gap"],
            refit_sheet["rest_gap"],
            unit="m",
            pinned="-5.00",
            why=why_sheet,
        ),
    ]
else:
    rows.append(checks.no_data("checks against the paper", "-", "not the paper's case"))
check_table = checks.table(rows)
checks.save_checks(check_table, "01_single_suv_case", out_dir)
summary = check_table["status"].value_counts().to_dict()
display(
    Markdown(f"**{len(check_table)} checks**: " + ", ".join(f"{v} {k}" for k, v in summary.items()))
)
check_table.drop(columns="expected")

# %%
if paper_case:
    checks.assert_expected(check_table)
else:
    display(Markdown(run_case.note))

# %% [markdown]
# ## Try it
#
# * Set `speed_kmh = 30.0` (e.g. `make run NB=01 PARAMS='-p speed_kmh 30'`): there is no MADYMO
#   value for 30 km/h, so the notebook has nothing to fit or check: it runs the forward model
#   with Table 1's coefficients at 30 km/h and says so.
# * Set `pedestrian = "male50-text"` (the text's cg height 0.8438 m instead of Appendix A's
#   0.959 m): no MADYMO row matches, so the forward model runs with the text's height; compare
#   its throw distance with the 12.4 m of Table 1.
# * In `pedthrow case --sheet A --impulse-ratio 2.1`, push μ past the critical ratio μ_c = 2.02
#   and watch the launch angle fall below 16°.
