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
# # 06 · Explorer: move the sliders, watch the throw
#
# **Paper section.** Brach (EVU 2016), *Vehicle-Pedestrian Throw Model* and Figure 1: the
# quantities of the enhanced Han–Brach model, to be explored rather than fitted.
#
# **Question.** How do the impact speed, the coefficient of restitution $e$, the impulse ratio
# $\mu$, the bonnet angle $\gamma$, the launch height $h$ and the ground drag $f_p$ shape the
# pedestrian's trajectory, the vehicle's path to rest, and where the kinetic energy goes?
#
# **Model.** `pedthrow.throw.throw` for one case at a time; the energy split from
# `ImpactResult.energy_split`: kept by the vehicle, given to the pedestrian, lost in the impact
# (Eq 5), taken by braking during contact.
#
# **Produces.** In JupyterLab, sliders that redraw the figure. Run headless (`make all`,
# nbval), the default case as a static figure: `figures/ext_explorer_default.{png,pdf,csv}`.
# Runs in a few seconds.

# %% tags=["parameters"]
vehicle: str = "SUV"  # vehicle preset from data/vehicles.csv
pedestrian: str = "male50"  # pedestrian preset from data/pedestrians.csv
speed_kmh: float = 40.0  # initial slider value: vehicle speed, km/h
restitution: float = 1.0  # initial slider value: e (Table 1 fit)
impulse_ratio: float = 1.67  # initial slider value: mu (Table 1 fit)
bonnet_angle_deg: float = 76.6  # initial slider value: gamma from vertical, deg
launch_height_m: float = 0.959  # initial slider value: h, m
ground_drag: float = 0.49  # initial slider value: f_p (Table 1 fit)
figures_dir: str = ""  # output folder for the static figure; empty means the project's figures/

# %%
import ipywidgets as widgets
import matplotlib.pyplot as plt
import numpy as np
from IPython.display import Markdown, display
from IPython.utils.capture import capture_output

from pedthrow import data, plotting
from pedthrow.throw import throw

veh, ped = data.vehicle(vehicle), data.pedestrian(pedestrian)
fixed = dict(
    vehicle_mass=veh.get("mass_kg"),
    pedestrian_mass=ped.get("mass_kg"),
    vehicle_decel=veh.get("decel_g"),
    contact_distance=veh.get("contact_distance_m"),
    uniform_distance=veh.get("uniform_distance_m"),
)
out_dir = plotting.figures_dir(figures_dir)


def draw(speed_kmh, restitution, impulse_ratio, bonnet_angle_deg, launch_height_m, ground_drag):
    """Run the model for the slider values and draw the case (no physics here)."""
    try:
        result = throw(
            speed_kmh / 3.6,
            fixed["vehicle_mass"],
            fixed["pedestrian_mass"],
            np.radians(bonnet_angle_deg),
            restitution,
            impulse_ratio,
            ground_drag,
            launch_height_m,
            fixed["vehicle_decel"],
            fixed["contact_distance"],
            fixed["uniform_distance"],
        )
    except ValueError as exc:  # e.g. an impulse ratio that would create energy
        display(Markdown(f"**The model cannot represent this case:** {exc}"))
        return None
    with plotting.style():
        fig, frames = plotting.case_figure(
            result,
            fixed["vehicle_mass"],
            fixed["pedestrian_mass"],
            title=f"{speed_kmh:g} km/h: $s_p$ = {float(result.throw_distance):.2f} m, "
            f"θ = {float(result.launch_angle_deg):.1f}°, d = {float(result.rest_gap):.2f} m",
        )
    mu_c = float(result.critical_impulse_ratio)
    display(
        Markdown(
            f"Critical impulse ratio μ_c = {mu_c:.3f}: "
            + (
                "μ is at or below it."
                if impulse_ratio <= mu_c
                else "**μ is above it, so sliding reverses before separation.**"
            )
        )
    )
    return fig, frames


# %% [markdown]
# ## The default case (what a headless run shows)

# %%
fig, (path_data, split) = draw(
    speed_kmh, restitution, impulse_ratio, bonnet_angle_deg, launch_height_m, ground_drag
)
plotting.save_figure(fig, "ext_explorer_default", path_data, out_dir)
plt.show()
split.round(3)

# %% [markdown]
# ## The sliders
#
# In JupyterLab each change redraws the figure below. (Headless, the sliders are created but
# nothing is drawn into them; the figure above is the default case.)

# %%
sliders = dict(
    speed_kmh=widgets.FloatSlider(value=speed_kmh, min=10, max=80, step=1, description="km/h"),
    restitution=widgets.FloatSlider(value=restitution, min=0, max=1, step=0.01, description="e"),
    impulse_ratio=widgets.FloatSlider(
        value=impulse_ratio, min=0, max=3, step=0.01, description="μ"
    ),
    bonnet_angle_deg=widgets.FloatSlider(
        value=bonnet_angle_deg, min=0, max=85, step=0.5, description="γ, deg"
    ),
    launch_height_m=widgets.FloatSlider(
        value=launch_height_m, min=0.3, max=1.5, step=0.01, description="h, m"
    ),
    ground_drag=widgets.FloatSlider(
        value=ground_drag, min=0.1, max=1.2, step=0.01, description="f_p"
    ),
)
canvas = widgets.Output()


def redraw(_change=None):
    """Draw the case for the slider values and put the figure and its note into ``canvas``.

    The outputs are captured in the kernel and set as the widget's outputs in one update
    (not captured with ``with canvas:``, whose front-end round trips can drop the figure
    when the sliders move quickly)."""
    with capture_output() as captured:
        shown = draw(**{k: s.value for k, s in sliders.items()})
        if shown is not None:
            plt.show()
    canvas.outputs = tuple(
        {"output_type": "display_data", "data": o.data, "metadata": o.metadata}
        for o in captured.outputs
    )


for s in sliders.values():
    s.observe(redraw, names="value")
panel = widgets.VBox(
    [widgets.HBox(list(sliders.values())[:3]), widgets.HBox(list(sliders.values())[3:]), canvas]
)
display(panel)

# %% [markdown]
# Drag any slider to draw the figure for the new values.
#
# ## Try it
#
# * Set γ to 0 and μ to 0 (a vertical front): the launch is horizontal, and the throw distance
#   depends on the launch height and $f_p$ only through the flight time and slide.
# * Raise μ past the critical ratio printed under the figure: what happens to the launch angle
#   and to the energy lost in the impact?
# * Halve $f_p$: which part of the throw distance grows, the flight or the slide?
