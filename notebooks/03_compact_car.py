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
# # 03 · Compact car, 50th- and 95th-percentile males (Figure 7)
#
# **Paper section.** Brach (EVU 2016), end of *Average Vehicle, 50th Percentile and 95th
# Percentile Males*: the same matching for one specific vehicle, the MADYMO Compact Car.
#
# **Question.** Is the downward trend of the percentage energy loss with speed (Figure 6) an
# artefact of averaging the vehicles? Brach fits the compact car's runs alone and finds the same
# trend (Figure 7).
#
# **Model.** As in notebook 02 (`pedthrow.fit.fit_cases`).
#
# **Data.** Neither the MADYMO values nor the compact car's mass, bonnet leading-edge height
# and bonnet angle are printed in Brach's paper (the compact row of `data/vehicles.csv` is
# empty), nor the 95th-percentile male's mass and cg height. The notebook runs the pipeline on
# whatever rows have values, names what is missing, and demonstrates the method on a round trip
# (a self-check, not a reproduction).
#
# **Produces.** `figures/fig7_compact_percent_energy_loss` (PNG, PDF, CSV); the checks table
# `figures/checks/03_compact_car.csv`. Runs in a few seconds.

# %% tags=["parameters"]
vehicle: str = "compact"  # vehicle preset from data/vehicles.csv
pedestrians: list = ["male50", "male95"]  # pedestrian presets from data/pedestrians.csv
speeds_kmh: list = [20.0, 30.0, 35.0, 40.0]  # vehicle speeds of the MADYMO runs, km/h
assumed_vehicle_decel_g: float = 0.8  # a_2 (f_c) in g: not printed for these fits (SUV sheet value)
assumed_contact_distance_m: float = 0.0  # x_L in m: not printed for these fits
selfcheck_vehicle: str = "average"  # complete preset for the self-check if `vehicle` lacks values
selfcheck_restitution: float = 0.3  # e used for the round-trip self-check
selfcheck_impulse_ratio: float = 0.6  # mu used for the round-trip self-check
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
unprinted = [k for k in ("mass_kg", "ble_height_m", "impact_angle_deg") if veh.get(k) is None]
display(
    Markdown(
        f"**{n_fitted} of {len(results)} cases fitted.** Vehicle preset `{vehicle}`: "
        + (
            f"not printed in the paper: {', '.join(unprinted)} ({veh.source})."
            if unprinted
            else f"m_c = {veh.get('mass_kg')} kg, γ = {veh.get('impact_angle_deg')}°."
        )
    )
)
results

# %% [markdown]
# ## Figure 7

# %%
with plotting.style():
    fig7, ax = plt.subplots()
    plotting.plot_vs_speed(ax, results, "ke_loss_percent")
    ax.set(
        xlabel="vehicle speed, km/h",
        ylabel="impact KE loss, % of vehicle's initial KE",
        title=f"Figure 7: percentage kinetic-energy loss, {vehicle} car",
        xlim=(15, 45),
    )
    plotting.save_figure(
        fig7,
        "fig7_compact_percent_energy_loss",
        results[
            [
                "pedestrian",
                "speed_kmh",
                "status",
                "ke_loss_percent",
                "restitution",
                "impulse_ratio",
                "ground_drag",
            ]
        ],
        out_dir,
    )
    plt.show()

# %% [markdown]
# ## Self-check: the method on a round trip (not a reproduction)

# %%
trip_vehicle = vehicle if not unprinted else selfcheck_vehicle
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
assert (trip.max_abs_error < 1e-6).all(), trip
trip.round(6)

# %% [markdown]
# ## Constant $e$ and $\mu$ give a speed-independent percentage loss
#
# The paper's reason for looking at the percentage loss at all: if the MADYMO runs had constant
# impact coefficients, Figure 7 would be flat. The self-check's forward runs show it.

# %%
flat = impact(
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
            f"{v:g} km/h: {p:.6f} %" for v, p in zip(speeds_kmh, flat.ke_loss_percent, strict=True)
        )
    )
)
assert np.ptp(flat.ke_loss_percent) < 1e-12 * flat.ke_loss_percent.max()

# %% [markdown]
# ## Checks against the paper

# %%
rows = [
    r
    for r in checks.madymo_claims(results, f"the {vehicle} car")
    if r.quantity.startswith(("percentage KE loss", "μ"))
]
rows.append(checks.round_trip_check(trip))
check_table = checks.table(rows)
checks.save_checks(check_table, "03_compact_car", out_dir)
display(Markdown(checks.waiting_for_data(results)))
check_table.drop(columns="expected")

# %%
run_case = params.case_of("03_compact_car", globals())
if run_case.paper:
    checks.assert_expected(check_table)
else:
    display(Markdown(run_case.note))

# %% [markdown]
# ## Try it
#
# * Set `vehicle = "SUV"` and `speeds_kmh = [40.0]`: the one MADYMO case that has data is fitted,
#   and Figure 7 shows its point.
