"""fit_table with a row whose fixed inputs pass the model's checks but whose best fit the
checked model refuses (the vehicle would stop during contact at the fitted e and μ): that
row is reported unfittable with the refusal, the others are fitted."""

import numpy as np

from pedthrow.analysis import runs
from pedthrow.analysis.fit import fit_table

HEADER = (
    "run_id,source_tool,vehicle_mass_kg,bonnet_angle_deg,bonnet_angle_from,pedestrian,"
    "speed_kmh,contact_distance_m,vehicle_decel_g,launch_speed_m_per_s,launch_angle_deg,"
    "throw_distance_m"
)


def test_a_best_fit_the_model_refuses_is_unfittable_and_the_other_rows_are_fitted(tmp_path):
    path = tmp_path / "runs.csv"
    path.write_text(
        f"{HEADER}\n"
        "ok,X,1500,70,vertical,male50,40,0,0.8,9,20,15\n"
        "stops,X,300,70,vertical,male50,20,1.5,2.0,6,30,5\n",
        encoding="utf-8",
    )
    t = fit_table(runs.read_runs(path))
    assert t.status.tolist() == [
        "fitted",
        "unfittable: contact_distance=1.5 is outside the allowed range [0, the distance the "
        "vehicle covers before braking during contact stops it) (with this speed and "
        "contact_decel the vehicle would stop during contact)",
    ]
    assert np.isfinite(t.loc[0, ["restitution", "impulse_ratio", "ground_drag"]]).all()
    assert t.loc[1, ["restitution", "impulse_ratio", "ground_drag"]].isna().all()
