"""``--priors calibrated`` (the default) takes the wrap or the forward prior by the projection
type, the one the result reports: the height rule at the inputs' medians, h against b."""

import json

import pytest

from pedthrow.cli import main

ONEBOX = [
    *("speed", "--vehicle", "OneBox", "--pedestrian", "child6", "--throw-distance", "15"),
    *("--samples", "5", "--json"),
]  # b = 1.021 m (the OneBox preset); e, μ and f_p from the prior
PRIOR = "(data/priors/calibrated_priors.csv, Wood et al. 2005)"


@pytest.mark.parametrize(
    ("launch_height", "projection"),
    [
        (None, "forward"),  # child6: h = 0.666 m
        ("tri:0.9:0.95:1.2", "forward"),  # median 1.006 m (its range's middle, 1.05 m, is above b)
        ("normal:1.05:0.05", "wrap"),  # its mean, not its sd
        ("0.9:1.1", "forward"),  # median 1.0 m
    ],
)
def test_the_calibrated_prior_is_the_one_of_the_projection_reported(
    capsys, launch_height, projection
):
    extra = [] if launch_height is None else ["--launch-height", launch_height]
    assert main([*ONEBOX, *extra]) == 0
    d = json.loads(capsys.readouterr().out)
    assert d["projection"] == projection
    label = f"prior calibrated-{projection} {PRIOR}"
    sources = d["input_sources"]
    assert sources["restitution"] == sources["ground_drag"] == label
    if projection == "wrap":  # the wrap prior gives μ as a fraction k of μ_c
        assert sources["impulse_ratio_fraction"] == label
        assert sources["impulse_ratio"] == (
            "from the prior's fraction of the critical ratio: μ = k μ_c"
        )
    else:
        assert sources["impulse_ratio"] == label and "impulse_ratio_fraction" not in sources
