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
# paper (`pedthrow.fit.fit_throw`).
#
# **Produces.** Table 1 reproduced; Appendix A row by row, three ways; the trajectory figure
# `figures/fig1_suv_trajectory.{png,pdf,csv}` (the quantities of the paper's Figure 1); the
# checks table `figures/checks/01_single_suv_case.csv`. Runs in a few seconds.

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

from pedthrow import checks, data, params, paths, plotting
from pedthrow.fit import fit_throw
from pedthrow.impact import vehicle_speed_from_momentum
from pedthrow.sheet import comparison, inputs_from_sheet, sheet_values
from pedthrow.throw import contact_distance_from_braking_impulse, throw, trajectory, vehicle_path

run_case = params.notebook_case(
    "01_single_suv_case", vehicle=vehicle, pedestrian=pedestrian, speed_kmh=speed_kmh
)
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
    forward = throw(**fixed, **table1_coefficients)
    display(
        Markdown(
            f"**No MADYMO values for {vehicle} / {pedestrian} / {speed_kmh:g} km/h** in "
            "`data/madymo_hamacher2012.csv`: nothing to fit. **This run is the forward model** "
            f"for {vehicle}, {pedestrian} at {speed_kmh:g} km/h with Table 1's fitted "
            f"coefficients (e = {table1_coefficients['restitution']:.2f}, "
            f"μ = {table1_coefficients['impulse_ratio']:.2f}, "
            f"f_p = {table1_coefficients['ground_drag']:.2f}): launch speed "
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
# and launch velocity, does not give the sheet's $v'_{c0}$, so that row cannot come from these
# equations; the sheet's formula for it is not printed. Appendix B, which has no braking,
# reproduces its $v'_{c0}$.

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
# ## The trajectory (the quantities of the paper's Figure 1)
#
# The pedestrian's path from first contact to rest and the vehicle's front, from the fitted case
# (`pedthrow.throw.trajectory`, `pedthrow.throw.vehicle_path`). The contact phase is drawn as
# the pedestrian carried at launch height over $x_L$: the point-mass model does not resolve it.

# %%
case = fit.result if fit is not None else forward
how = "fit to MADYMO" if fit is not None else "forward model, Table 1's e, μ, f_p"
with plotting.style():
    fig, (ax1, ax2) = plt.subplots(2, 1, figsize=(7.0, 6.0), constrained_layout=True)
    fig_data = plotting.plot_case(
        ax1,
        ax2,
        case,
        title=f"{vehicle}, {pedestrian}, {speed_kmh:g} km/h ({how}): "
        f"$s_p$ = {float(case.throw_distance):.2f} m, d = {float(case.rest_gap):.2f} m",
    )
    plotting.save_figure(fig, "fig1_suv_trajectory", fig_data, out_dir)
    plt.show()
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
# ## Checks against the paper
#
# Each printed number is compared at its printed precision. "differs" rows state why and are
# pinned to the reproduced value (`pedthrow.checks`): the assertion below fails if a check's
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
    rows += checks.sheet_checks(sheet_a, runs["printed inputs"], "Appendix A", "printed inputs")
    why_vehicle = "the vehicle's speed after contact: 9.93 m/s from momentum balance, 9.95 printed"
    rows += checks.sheet_checks(
        sheet_a,
        runs["refit, x_L from P_B"],
        "Appendix A",
        "refit, x_L from P_B",
        documented={
            "vehicle_speed_after": ("9.93", why_vehicle),
            "vehicle_braking_distance": ("6.29", why_vehicle),
            "vehicle_travel": ("7.40", why_vehicle),
            "rest_gap": ("-5.00", why_vehicle),
        },
        skip=("braking_impulse",),  # P_B matches by construction once x_L comes from it
    )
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
        checks.check(
            "text: rest gap d",
            text["rest_gap"]["printed"],
            fit_pb.result.rest_gap,
            unit="m",
            expect="differs",
            pinned="-5.00",
            why="follows from the vehicle's speed after contact (see v'c0)",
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
