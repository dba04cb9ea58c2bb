"""``pedthrow speed --contact-distance``: a fixed value or a range that can exceed zero asks for
the vehicle deceleration (braking during contact, f_c = a_2) when no preset gives it; with
``--vehicle-decel`` given, the value reaches the reconstruction. The reconstruction is a
stand-in that records its keywords and stops the command."""

import pytest

from pedthrow.cli import main
from tests.cli.conftest import ReconstructionStopped

SUV_TEXT = [
    *("speed", "--vehicle", "SUV-text", "--pedestrian", "male50", "--throw-distance", "15"),
]  # SUV-text's preset has no vehicle deceleration
NEEDS_DECEL = (
    "pedthrow: error: missing --vehicle-decel (braking during contact, f_c = a_2, since "
    "--contact-distance > 0); vehicle preset 'SUV-text' has no --vehicle-decel "
    "(pedthrow presets lists what each preset provides)\n"
)


def test_a_fixed_contact_distance_with_the_vehicle_decel_reaches_the_reconstruction(
    reconstruct_calls,
):
    with pytest.raises(ReconstructionStopped):
        main([*SUV_TEXT, "--contact-distance", "0.5", "--vehicle-decel", "0.7"])
    [(_, kw)] = reconstruct_calls
    d = kw["contact_distance"]
    assert (d.kind, d.params) == ("fixed", (0.5,))
    assert kw["vehicle_decel"].params == (0.7,)


@pytest.mark.parametrize("spec", ["0.5", "0:0.5", "tri:0:0:0.5"])
def test_a_contact_distance_that_can_exceed_zero_asks_for_the_vehicle_decel(
    capsys, reconstruct_calls, spec
):
    assert main([*SUV_TEXT, "--contact-distance", spec]) == 2
    out, err = capsys.readouterr()
    assert (out, err) == ("", NEEDS_DECEL)
    assert reconstruct_calls == []
