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
# # 06 · Explorer: move the sliders, watch the impulse and the throw
#
# **Paper section.** Brach (EVU 2016), *Notation and Impulse-Momentum Equations* and
# *Vehicle-Pedestrian Throw Model* (Figure 1): the quantities of the enhanced Han–Brach model,
# to be explored rather than fitted.
#
# **Question.** How do the vehicle and the pedestrian (their masses), the impact speed, the
# coefficient of restitution $e$, the impulse ratio $\mu$, the bonnet angle $\gamma$, the launch
# height $h$, the ground drag $f_p$, braking during contact and the road grade $\varphi$ shape
# the impulse on the pedestrian, its launch, its trajectory, the vehicle's path to rest, and
# where the energy goes?
#
# **Model.** `pedthrow.model.throw.throw` for one case at a time. The figure
# (`pedthrow.present.diagrams.explorer_figure`) shows the pedestrian's path and both bodies against
# time with a reference case overlaid (dashed), the impulse diagram (the contact surface, $P_n$,
# $P_t = \mu P_n$, their resultant and the launch angle $\theta = \gamma - \arctan\mu$), the
# velocities before and after, and the energy panel (`pedthrow.present.plotting.plot_energy_split`).
# Beside the $\mu$ slider, a scale marks the critical ratio $\mu_c$ (Eq 5's peak: sliding ends
# exactly at separation) and $\mu_{max}$ (Eq 5's zero: beyond it the contact would create
# energy), updated as the other sliders move.
#
# **Presets.** Vehicles and pedestrians with every value the model needs printed in the paper:
# the SUV of Appendix A (a car) and the OneBox of Appendix B (a van-like one-box); the
# 50th-percentile male and the six-year-old child. (The paper prints no mass for its van,
# sedan or compact car, and no deceleration or contact distance for the average vehicle; see
# `data/vehicles.csv`.) Choosing a preset sets $\gamma$ and $h$ to its values.
#
# **Produces.** In JupyterLab, widgets that redraw the figure. Run headless (`make all`,
# nbval), the default case as a static figure: `figures/ext_explorer_default.{png,pdf,csv}`.
# Runs in a few seconds.

# %% tags=["parameters"]
vehicle: str = "SUV"  # vehicle preset from data/vehicles.csv (SUV or OneBox)
pedestrian: str = "male50"  # pedestrian preset from data/pedestrians.csv (male50 or child6)
speed_kmh: float = 40.0  # initial slider value: vehicle speed, km/h
restitution: float = 1.0  # initial slider value: e (Table 1 fit)
impulse_ratio: float = 1.67  # initial slider value: mu (Table 1 fit)
bonnet_angle_deg: float = 76.6  # initial slider value: gamma from vertical, deg
launch_height_m: float = 0.959  # initial slider value: h, m
ground_drag: float = 0.49  # initial slider value: f_p (Table 1 fit)
road_grade_deg: float = 0.0  # initial slider value: road grade φ, deg, positive uphill
braking_during_contact: bool = True  # the vehicle brakes at its a_2 over the contact distance
reference: str = "appendix_b"  # case drawn dashed: appendix_a, appendix_b or none
figures_dir: str = ""  # output folder for the static figure; empty means the project's figures/

# %%
import ipywidgets as widgets
import matplotlib.pyplot as plt
import numpy as np
import pandas as pd
from IPython.display import Markdown, display
from IPython.utils.capture import capture_output

from pedthrow import data
from pedthrow.model._validate import ParameterError
from pedthrow.model.impact import braking_impulse, critical_impulse_ratio, max_energy_impulse_ratio
from pedthrow.model.throw import throw
from pedthrow.notebook import params
from pedthrow.paper.sheet import inputs_from_sheet
from pedthrow.present import diagrams, plotting

VEHICLES = {"SUV": "SUV (car, Appendix A)", "OneBox": "OneBox (van-like, Appendix B)"}
PEDESTRIANS = {"male50": "50th-percentile male", "child6": "6-year-old child"}
REFERENCES = {
    "appendix_a": "Appendix A (SUV, male, 40 km/h)",
    "appendix_b": "Appendix B (OneBox, child, 50 km/h)",
    "none": "none",
}
# the model's argument names, as the sliders name them
SLIDER_NAMES = {
    "impulse_ratio": "μ (impulse_ratio)",
    "restitution": "e (restitution)",
    "ground_drag": "f_p (ground_drag)",
    "impact_angle": "γ (impact_angle, rad)",
    "launch_height": "h (launch_height, m)",
    "road_grade": "φ (road_grade, rad)",
}
presets = {name: data.vehicle(name) for name in VEHICLES}
people = {name: data.pedestrian(name) for name in PEDESTRIANS}
references = {
    key: throw(**inputs_from_sheet(data.sheet(key))) for key in REFERENCES if key != "none"
}
out_dir = plotting.figures_dir(figures_dir)
run_case = params.case_of("06_explorer", globals())  # checks every parameter's range
# presets by their canonical names ("suv" is "SUV"), the keys of the drop-downs
vehicle, pedestrian = run_case.resolved("vehicle", "pedestrian")
for name, value, offered in (
    ("vehicle", vehicle, VEHICLES),
    ("pedestrian", pedestrian, PEDESTRIANS),
):
    if value not in offered:
        raise params.NotebookParameterError(
            f"{name}={value!r}: the explorer offers {', '.join(offered)}, the presets with "
            "every value the model needs"
        )
# as the drop-downs do, a preset sets γ and h to its own values, unless they are given too
from_presets = []
if "vehicle" in run_case.changed and "bonnet_angle_deg" not in run_case.changed:
    bonnet_angle_deg = presets[vehicle].get("impact_angle_deg")
    from_presets.append(f"γ = {bonnet_angle_deg:g}° ({vehicle})")
if "pedestrian" in run_case.changed and "launch_height_m" not in run_case.changed:
    launch_height_m = people[pedestrian].get("cg_height_m")
    from_presets.append(f"h = {launch_height_m:g} m ({pedestrian})")


def case_inputs(vehicle, pedestrian, speed_kmh, bonnet_angle_deg, restitution, braking):
    """The model's fixed inputs for a preset pair (no physics: look-ups and unit changes)."""
    veh, ped = presets[vehicle], people[pedestrian]
    return dict(
        vehicle_speed=speed_kmh / 3.6,
        vehicle_mass=veh.get("mass_kg"),
        pedestrian_mass=ped.get("mass_kg"),
        impact_angle=np.radians(bonnet_angle_deg),
        restitution=restitution,
        vehicle_decel=veh.get("decel_g"),
        contact_distance=veh.get("contact_distance_m"),
        uniform_distance=veh.get("uniform_distance_m"),
        contact_decel=None if braking else 0.0,
    )


def ratios(inputs):
    """μ_c (braking included) and μ_max for the current inputs, from the package."""
    f_c = inputs["vehicle_decel"] if inputs["contact_decel"] is None else inputs["contact_decel"]
    p_b = braking_impulse(
        inputs["vehicle_mass"], f_c, inputs["contact_distance"] / inputs["vehicle_speed"]
    )
    mu_c = critical_impulse_ratio(
        inputs["vehicle_speed"],
        inputs["vehicle_mass"],
        inputs["impact_angle"],
        inputs["restitution"],
        p_b,
    )
    return float(mu_c), float(
        max_energy_impulse_ratio(inputs["impact_angle"], inputs["restitution"])
    )


def mu_state(mu, mu_c, mu_max):
    """Where μ lies against μ_c and μ_max, in words (the slider's scale and the text below)."""
    if abs(mu - mu_c) < 1e-9:
        return "at μ_c: the sliding ends exactly at separation"
    if mu < mu_c:
        return "below μ_c: still sliding at separation"
    if mu <= mu_max:
        return "above μ_c: the sliding reverses"
    return "above μ_max: the contact would create energy"


def mu_scale(mu, mu_c, mu_max, low, high):
    """HTML for the marks beside the μ slider: μ_c, μ_max and the slider's μ on its range."""

    def at(x):
        return 100.0 * min(max((x - low) / (high - low), 0.0), 1.0)

    def mark(x, colour, label):
        return (
            f'<div style="position:absolute;left:{at(x):.1f}%;top:0;height:16px;'
            f'border-left:3px solid {colour}" title="{label}"></div>'
        )

    state = mu_state(mu, mu_c, mu_max)
    return (
        '<div style="width:330px;font-size:12px;line-height:1.3">'
        '<div style="position:relative;height:16px;background:#eee;border-radius:2px">'
        + mark(mu_c, "#e67e22", "mu_c")
        + mark(mu_max, "#c0392b", "mu_max")
        + mark(mu, "#222", "mu")
        + "</div>"
        f'<span style="color:#e67e22">▌ μ_c = {mu_c:.3f}</span> (Eq 5 peaks) &nbsp; '
        f'<span style="color:#c0392b">▌ μ_max = {mu_max:.3f}</span> (Eq 5 is zero)<br>'
        f"▌ μ = {mu:.2f}: {state}</div>"
    )


def refusal(exc):
    """The model's refusal in words, its numbers to the sliders' precision (a slider's 2.07
    may arrive as 2.0700000000000003)."""
    if isinstance(exc, ParameterError):
        name = SLIDER_NAMES.get(exc.parameter, exc.parameter)
        text = f"{name} = {exc.value:.3g} is outside the allowed range {exc.allowed}"
        return text + (f" ({exc.reason})" if exc.reason else "")
    return str(exc)


def draw(
    vehicle,
    pedestrian,
    speed_kmh,
    restitution,
    impulse_ratio,
    bonnet_angle_deg,
    launch_height_m,
    ground_drag,
    road_grade_deg,
    braking,
    reference,
):
    """Run the model for the widget values and draw the case (no physics here)."""
    inputs = case_inputs(vehicle, pedestrian, speed_kmh, bonnet_angle_deg, restitution, braking)
    try:
        result = throw(
            **inputs,
            impulse_ratio=impulse_ratio,
            ground_drag=ground_drag,
            launch_height=launch_height_m,
            road_grade=np.radians(road_grade_deg),
        )
    except ValueError as exc:  # e.g. an impulse ratio that would create energy
        display(Markdown(f"**The model cannot represent this case:** {refusal(exc)}"))
        return None
    with plotting.style():
        fig, frames = diagrams.explorer_figure(
            result,
            inputs["vehicle_speed"],
            inputs["vehicle_mass"],
            inputs["pedestrian_mass"],
            reference=references.get(reference),
            reference_label=f"reference: {REFERENCES[reference]}",
            title=f"{VEHICLES[vehicle]}, {PEDESTRIANS[pedestrian]}, {speed_kmh:g} km/h, "
            f"braking during contact {'on' if braking else 'off'}"
            + (f", road grade {road_grade_deg:+g}°" if road_grade_deg else "")
            + ": "
            f"$s_p$ = {float(result.throw_distance):.2f} m, "
            f"θ = {float(result.launch_angle_deg):.1f}°, d = {float(result.rest_gap):.2f} m",
        )
    return fig, frames


# %% [markdown]
# ## The default case (what a headless run shows)
#
# The SUV and the 50th-percentile male at Table 1's fit, with Appendix B's OneBox and child
# dashed for comparison. A run with other parameters (papermill's `-p`) draws its own case and
# says, above the figure, which parameters differ from Table 1's.

# %%
defaults = dict(
    vehicle=vehicle,
    pedestrian=pedestrian,
    speed_kmh=speed_kmh,
    restitution=restitution,
    impulse_ratio=impulse_ratio,
    bonnet_angle_deg=bonnet_angle_deg,
    launch_height_m=launch_height_m,
    ground_drag=ground_drag,
    road_grade_deg=road_grade_deg,
    braking=braking_during_contact,
    reference=reference,
)
if not run_case.paper:  # the default case is Table 1's fit, the paper's
    display(Markdown(f"**Not the paper's case**: {run_case.changes}. The figure is this case."))
if from_presets:
    display(
        Markdown("From the presets, as the drop-downs set them: " + ", ".join(from_presets) + ".")
    )
drawn = draw(**defaults)  # None where the model refuses the case (draw says why)
if drawn is not None:
    fig, (path_data, diagram_data, energy) = drawn
    plotting.save_figure(
        fig,
        "ext_explorer_default",
        pd.concat([path_data.assign(panel="path"), diagram_data], ignore_index=True),
        out_dir,
    )
    plt.show()
mu_c0, mu_max0 = ratios(
    case_inputs(
        vehicle, pedestrian, speed_kmh, bonnet_angle_deg, restitution, braking_during_contact
    )
)
display(
    Markdown(
        f"μ = {impulse_ratio:g} against μ_c = {mu_c0:.3f} and μ_max = {mu_max0:.3f} "
        f"(braking during contact {'on' if braking_during_contact else 'off'}): "
        f"{mu_state(impulse_ratio, mu_c0, mu_max0)}."
    )
)
energy.round(3) if drawn is not None else None

# %% [markdown]
# ## The widgets
#
# In JupyterLab each change redraws the figure below. (Headless, the widgets are created but
# nothing is drawn into them; the figure above is the default case.)

# %%
# Steps as fine as the presets' printed values (γ 0.1°, h 1 mm, e 0.001), so that the browser's
# slider does not round the starting case.
sliders = dict(
    speed_kmh=widgets.FloatSlider(value=speed_kmh, min=10, max=80, step=1, description="km/h"),
    restitution=widgets.FloatSlider(
        value=restitution, min=0, max=1, step=0.001, description="e", readout_format=".3f"
    ),
    impulse_ratio=widgets.FloatSlider(
        value=impulse_ratio, min=0, max=5, step=0.01, description="μ"
    ),
    bonnet_angle_deg=widgets.FloatSlider(
        value=bonnet_angle_deg,
        min=0,
        max=85,
        step=0.1,
        description="γ, deg",
        readout_format=".1f",
    ),
    launch_height_m=widgets.FloatSlider(
        value=launch_height_m,
        min=0.3,
        max=1.5,
        step=0.001,
        description="h, m",
        readout_format=".3f",
    ),
    ground_drag=widgets.FloatSlider(
        value=ground_drag, min=0.1, max=1.2, step=0.01, description="f_p"
    ),
    road_grade_deg=widgets.FloatSlider(
        value=road_grade_deg, min=-10, max=10, step=0.5, description="φ, deg"
    ),
)
choices = dict(
    vehicle=widgets.Dropdown(
        options=[(label, key) for key, label in VEHICLES.items()],
        value=vehicle,
        description="vehicle",
    ),
    pedestrian=widgets.Dropdown(
        options=[(label, key) for key, label in PEDESTRIANS.items()],
        value=pedestrian,
        description="pedestrian",
    ),
    braking=widgets.Checkbox(value=braking_during_contact, description="braking during contact"),
    reference=widgets.Dropdown(
        options=[(label, key) for key, label in REFERENCES.items()],
        value=reference,
        description="reference",
    ),
)
mu_marks = widgets.HTML()
canvas = widgets.Output()
hold = {"on": False}  # set while a preset moves several sliders: redraw once, at the end


def values():
    return {**{k: w.value for k, w in sliders.items()}, **{k: w.value for k, w in choices.items()}}


def update_marks():
    v = values()
    mu_c, mu_max = ratios(
        case_inputs(
            v["vehicle"],
            v["pedestrian"],
            v["speed_kmh"],
            v["bonnet_angle_deg"],
            v["restitution"],
            v["braking"],
        )
    )
    s = sliders["impulse_ratio"]
    mu_marks.value = mu_scale(s.value, mu_c, mu_max, s.min, s.max)


def redraw(_change=None):
    """Draw the case for the current values and put the figure and its note into ``canvas``.

    The outputs are captured in the kernel and set as the widget's outputs in one update
    (not captured with ``with canvas:``, whose front-end round trips can drop the figure
    when the sliders move quickly)."""
    if hold["on"]:
        return
    update_marks()
    with capture_output() as captured:
        shown = draw(**values())
        if shown is not None:
            plt.show()
    canvas.outputs = tuple(
        {"output_type": "display_data", "data": o.data, "metadata": o.metadata}
        for o in captured.outputs
    )


def apply_preset(_change=None):
    """A vehicle or pedestrian preset sets γ and h to its values, then redraws once."""
    hold["on"] = True
    try:
        sliders["bonnet_angle_deg"].value = presets[choices["vehicle"].value].get(
            "impact_angle_deg"
        )
        sliders["launch_height_m"].value = people[choices["pedestrian"].value].get("cg_height_m")
    finally:
        hold["on"] = False
    redraw()


for w in sliders.values():
    w.observe(redraw, names="value")
choices["braking"].observe(redraw, names="value")
choices["reference"].observe(redraw, names="value")
choices["vehicle"].observe(apply_preset, names="value")
choices["pedestrian"].observe(apply_preset, names="value")
update_marks()
panel = widgets.VBox(
    [
        widgets.HBox([choices["vehicle"], choices["pedestrian"], choices["reference"]]),
        widgets.HBox([choices["braking"], sliders["speed_kmh"], sliders["restitution"]]),
        widgets.HBox([sliders["impulse_ratio"], mu_marks, sliders["road_grade_deg"]]),
        widgets.HBox(
            [sliders["bonnet_angle_deg"], sliders["launch_height_m"], sliders["ground_drag"]]
        ),
        canvas,
    ]
)
display(panel)

# %% [markdown]
# Drag any slider, or change a preset, to draw the figure for the new values.
#
# ## Try it
#
# * Choose the OneBox and the child (the presets set γ to 0° and h to 0.666 m), set e to 0.5
#   and μ to 0: the impulse is horizontal and the child leaves at $(1+e)$ = 1.5 times the
#   vehicle's speed, nearly. Now raise μ to 0.05: the marks show $\mu_c = 0$, so any μ is
#   above it, and the launch angle goes negative (−2.9°, into the road). Set e back to 1: the
#   marks show $\mu_{max} = 0$ as well, and the explorer says why it cannot draw the case.
# * With the SUV, switch braking during contact off and move μ from 2.0 to the orange mark
#   ($\mu_c$ = 2.10), past it to 2.2, and up to 3.0: how do the impulse arrow and the launch
#   angle move, and which term of the energy panel is at its peak at $\mu_c$? (With braking
#   on, the mark moves to 2.02, the critical ratio with the braking impulse; the panel then
#   books the brake's work over the contact first, so its "own dissipation" need not peak
#   exactly at the mark.)
# * Switch braking during contact off with the SUV: the impulse diagram hardly changes, but the
#   vehicle's speed after contact and its rest position do. Why is the pedestrian's launch so
#   insensitive to braking? (Compare $P_B/(m_c + m_p)$ with $(\bar m/m_p)(1+e) v_c$.)
# * Halve $f_p$, from 0.49 to 0.25 (the slider's step is 0.01): which part of the throw
#   distance grows, the flight or the slide?
# * Tilt the road, `road_grade_deg = 5` (uphill in the direction of travel): the energy panel
#   gains four rows, each body's climb and the two places where the model holds a speed while
#   the bodies climb (the contact and the vehicle's uniform travel; the SUV has none, so that
#   row is 0). Which climb is the larger, and is the pedestrian's shorter slide all explained
#   by the climb?
