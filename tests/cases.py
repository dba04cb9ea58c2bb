"""Cases shared by the tests: Table 1's SUV and a forward run of the model from it (the fit
tests); Appendix B's OneBox and child with ranges (the reconstruction tests)."""

import numpy as np

from pedthrow.analysis.reconstruct import uniform
from pedthrow.model.throw import throw

#: Table 1's SUV and 50th-percentile male (Appendix A): the fixed inputs of ``fit_throw``.
SUV = dict(
    vehicle_speed=40 / 3.6,
    vehicle_mass=1700.0,
    pedestrian_mass=75.7,
    impact_angle=np.radians(76.6),
    launch_height=0.959,
    vehicle_decel=0.8,
    contact_distance=1.11,
)


def forward(e, mu, f_p, fixed=SUV, **kw):
    """The model run at ``(e, μ, f_p)`` with the fixed inputs ``fixed`` updated by ``kw``."""
    return throw(restitution=e, impulse_ratio=mu, ground_drag=f_p, **{**fixed, **kw})


def targets(r):
    """A run's ``(launch speed, launch angle in degrees, throw distance)``: fit targets."""
    return float(r.launch_speed), float(r.launch_angle_deg), float(r.throw_distance)


#: Appendix B (OneBox, 6-year-old child) with ranges, for ``reconstruct`` at its 18.76 m:
#: about a third of the samples have μ > μ_c.
APPENDIX_B_RANGES = dict(
    vehicle_mass=2350.0,
    pedestrian_mass=23.0,
    impact_angle=uniform(0.0, np.radians(10.0)),
    restitution=uniform(0.0, 0.3),
    impulse_ratio=uniform(0.0, 0.1),
    ground_drag=uniform(0.45, 0.75),
    launch_height=uniform(0.6, 0.7),
    vehicle_decel=0.7,
)


# The columns of pedthrow.analysis.fit.round_trip's table, in order
ROUND_TRIP_COLUMNS = [
    "speed_kmh",
    "launch_speed",
    "launch_angle_deg",
    "throw_distance",
    "restitution_fitted",
    "impulse_ratio_fitted",
    "ground_drag_fitted",
    "ground_drag_determined",
    "max_abs_error",
    "residual_ssq",
]


def stand_in_run(**given):
    """An open-model ``RunResult`` with a distinct number in every numeric field, no simulation
    (the grid-table tests); ``given`` fields replace the defaults."""
    import dataclasses

    from pedthrow.multibody.run import RunResult

    text = {
        "vehicle": "low-sedan",
        "pedestrian": "female5",
        "model": "3d",
        "struck_side": "left",
        "separation": "primary",
        "head_impact_part": "bonnet",
        "mujoco_version": "9.9.9",
        "settings_digest": "digest0",
    }
    values = {}
    for i, f in enumerate(dataclasses.fields(RunResult)):
        if f.name in text:
            values[f.name] = text[f.name]
        elif f.name not in ("flags", "frames"):
            values[f.name] = 0.25 * (i + 1)
    values.update(speed_kmh=20.0, flags=("no_rest", "secondary_contact"))
    return RunResult(**{**values, **given})
