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
# **Model.** The fit of notebook 01 (`pedthrow.fit.fit_cases`) for every case that has data.
# The paper prints neither the vehicle's deceleration nor its contact distance for these fits:
# they are the two `assumed_*` parameters below.
#
# **Data.** The MADYMO values behind these fits are **not available** to this project: the
# rows of `data/madymo_hamacher2012.csv` for this section are listed but empty, and the
# 95th-percentile male's mass and cg height are not printed in Brach's paper. The notebook runs
# the whole pipeline on whatever rows have values and says which cases wait for data. It then
# demonstrates the method on a round trip (a self-check, not a reproduction) and shows the
# paper's statement that constant $e$ and $\mu$ give a speed-independent percentage loss.
#
# **Produces.** `figures/fig4_impact_energy_loss`, `fig5_impact_coefficients`,
# `fig6_percent_energy_loss` (PNG, PDF and the plotted data as CSV); the checks table
# `figures/checks/02_average_vehicle.csv`. Runs in a few seconds.

# %% tags=["parameters"]
vehicle: str = "average"  # vehicle preset from data/vehicles.csv
pedestrians: list = ["male50", "male95"]  # pedestrian presets from data/pedestrians.csv
speeds_kmh: list = [20.0, 30.0, 35.0, 40.0]  # vehicle speeds of the MADYMO runs, km/h
assumed_vehicle_decel_g: float = 0.8  # a_2 (f_c) in g: not printed for these fits (SUV sheet value)
assumed_contact_distance_m: float = 0.0  # x_L in m: not printed for these fits
selfcheck_restitution: float = 0.4  # e used for the round-trip self-check
selfcheck_impulse_ratio: float = 0.8  # mu used for the round-trip self-check
selfcheck_ground_drag: float = 0.42  # f_p used for the round-trip self-check
figures_dir: str = ""  # output folder for figures and checks; empty means the project's figures/

# %%
import matplotlib.pyplot as plt
import numpy as np
from IPython.display import Markdown, display

from pedthrow import checks, data, params, plotting
from pedthrow.fit import fit_cases, round_trip
from pedthrow.impact import impact

veh = data.vehicle(vehicle)
out_dir = plotting.figures_dir(figures_dir)
cases = data.madymo_cases(vehicle, pedestrians, speeds_kmh)
results = fit_cases(
    cases,
    vehicle_decel=assumed_vehicle_decel_g,
    contact_distance=assumed_contact_distance_m,
)
n_fitted = int((results.status == "fitted").sum())
display(
    Markdown(
        f"**{n_fitted} of {len(results)} cases fitted.** Vehicle preset `{vehicle}`: "
        f"m_c = {veh.get('mass_kg')} kg, γ = {veh.get('impact_angle_deg')}° "
        f"({veh.source})."
    )
)
results

# %% [markdown]
# ## Figures 4, 5 and 6
#
# Only fitted cases are plotted; the cases that wait for data are named on each figure. The CSV
# beside each figure lists every case with its status.

# %%
with plotting.style():
    fig4, ax = plt.subplots()
    plotting.plot_vs_speed(ax, results, "ke_loss")
    ax.set(
        xlabel="vehicle speed, km/h",
        ylabel="impact energy loss (Eq 5), J",
        title=f"Figure 4: impact energy loss, {vehicle} vehicle",
        xlim=(15, 45),
    )
    if n_fitted:
        ax.legend(loc="lower right")
    plotting.save_figure(
        fig4,
        "fig4_impact_energy_loss",
        results[["pedestrian", "speed_kmh", "status", "ke_loss"]],
        out_dir,
    )
    plt.show()

# %%
with plotting.style():
    fig5, (ax_e, ax_mu) = plt.subplots(1, 2, figsize=(9.0, 4.0), constrained_layout=True)
    plotting.plot_vs_speed(ax_e, results, "restitution")
    plotting.plot_vs_speed(ax_mu, results, "impulse_ratio", marker="s")
    ax_e.set(
        xlabel="vehicle speed, km/h",
        ylabel="coefficient of restitution e",
        ylim=(0, 1.05),
        xlim=(15, 45),
    )
    ax_mu.set(xlabel="vehicle speed, km/h", ylabel="impulse ratio f_pc", xlim=(15, 45))
    fig5.suptitle(f"Figure 5: impact coefficients, {vehicle} vehicle")
    plotting.save_figure(
        fig5,
        "fig5_impact_coefficients",
        results[
            [
                "pedestrian",
                "speed_kmh",
                "status",
                "restitution",
                "impulse_ratio",
                "critical_impulse_ratio",
                "ground_drag",
            ]
        ],
        out_dir,
    )
    plt.show()

# %%
with plotting.style():
    fig6, ax = plt.subplots()
    plotting.plot_vs_speed(ax, results, "ke_loss_percent")
    ax.set(
        xlabel="vehicle speed, km/h",
        ylabel="impact KE loss, % of vehicle's initial KE",
        title=f"Figure 6: percentage kinetic-energy loss, {vehicle} vehicle",
        xlim=(15, 45),
    )
    plotting.save_figure(
        fig6,
        "fig6_percent_energy_loss",
        results[["pedestrian", "speed_kmh", "status", "ke_loss_percent"]],
        out_dir,
    )
    plt.show()

# %% [markdown]
# ## Self-check: the method on a round trip (not a reproduction)
#
# The forward model is run from known $e$, $\mu$, $f_p$ at each speed; the fit is given only the
# resulting launch speed, launch angle and throw distance and must find the three parameters
# again. This tests the fitting method, not the paper.

# %%
# male50 if no pedestrian asked for has values (the self-check names the one it uses)
selfcheck_pedestrian = next(
    (p for p in pedestrians if data.pedestrian(p).get("mass_kg") is not None), "male50"
)
sp = data.pedestrian(selfcheck_pedestrian)
trip = round_trip(
    np.asarray(speeds_kmh) / 3.6,
    restitution=selfcheck_restitution,
    impulse_ratio=selfcheck_impulse_ratio,
    ground_drag=selfcheck_ground_drag,
    vehicle_mass=veh.get("mass_kg"),
    pedestrian_mass=sp.get("mass_kg"),
    impact_angle=np.radians(veh.get("impact_angle_deg")),
    launch_height=sp.get("cg_height_m"),
    vehicle_decel=assumed_vehicle_decel_g,
    contact_distance=assumed_contact_distance_m,
)
display(
    Markdown(
        f"Self-check with `{vehicle}` and `{selfcheck_pedestrian}`: e = "
        f"{selfcheck_restitution}, μ = {selfcheck_impulse_ratio}, "
        f"f_p = {selfcheck_ground_drag}."
    )
)
trip.round(6)

# %%
assert (trip.max_abs_error < 1e-6).all(), trip  # the fit recovers what the model was run with

# %% [markdown]
# ## Constant $e$ and $\mu$ give a speed-independent percentage loss
#
# The paper: "If the impact parameters $e$ and $\mu$ are constant for a range of initial vehicle
# speeds, the percentage energy loss remains constant over that speed range." Eq 5 is
# proportional to $v_c^2$, as is the vehicle's initial kinetic energy.

# %%
speeds = np.asarray(speeds_kmh) / 3.6
constant = impact(
    speeds,
    veh.get("mass_kg"),
    sp.get("mass_kg"),
    np.radians(veh.get("impact_angle_deg")),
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
# ## Checks against the paper
#
# The paper's statements about these fits. Each waits for data ("no data") until the MADYMO
# values are filled in; then rerunning checks them.

# %%
rows = checks.madymo_claims(results, f"the {vehicle} vehicle")
rows.append(checks.round_trip_check(trip))
check_table = checks.table(rows)
checks.save_checks(check_table, "02_average_vehicle", out_dir)
display(Markdown(checks.waiting_for_data(results)))
check_table.drop(columns="expected")

# %%
run_case = params.case_of("02_average_vehicle", globals())
if run_case.paper:
    checks.assert_expected(check_table)
else:
    display(Markdown(run_case.note))

# %% [markdown]
# ## Try it
#
# * Change `selfcheck_restitution` to 0.9 and `selfcheck_impulse_ratio` to 1.5: does the fit
#   still find them? Where does μ stand against the critical ratio $\tan\gamma/(1+e)$?
# * Once the MADYMO values are in `data/madymo_hamacher2012.csv`, change
#   `assumed_contact_distance_m` to 1.0: how much do the fitted $e$ and $f_{pc}$ depend on it?
