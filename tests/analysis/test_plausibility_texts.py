"""The exact sentences a reader is shown for a projection and each plausibility flag.

Every reason of :func:`classify_projection` (each branch), every flag of
:func:`plausibility_warnings` in its order, with its numbers and units, the tolerance edges
of the μ <= μ_c and e-on-a-bound flags, and :func:`sliding_rule_applies` for each choice.
"""

import math

import pytest

from pedthrow.analysis.plausibility import (
    BONNET_RULE_SOURCE,
    RULE_SOURCE,
    RULES,
    Projection,
    bonnet_angle_warning,
    classify_projection,
    plausibility_warnings,
    sliding_rule_applies,
)

BRACH = "Brach (2016), text after Figure 2: cg below the leading edge b, launch can be horizontal"
PEDTHROW = (
    "pedthrow (this project's rule, not the paper's): a launch surface at 45° or more from "
    "the vertical is a bonnet, and a pedestrian launched off it is wrapped"
)
INCONSISTENT = (
    "inconsistent: cg height h = {h} m <= leading edge b = 0.965 m says forward projection by "
    "the height rule (Brach 2016), but the launch surface γ = 76.6° from the vertical is a "
    "bonnet (γ >= 45°), a wrap by pedthrow's surface rule; treated as a wrap"
)
NO_EDGE = "no bonnet leading-edge height b given (--bonnet-edge-height or a vehicle preset)"
WRAP_FLAG = (
    "wrap projection: e and μ are effective values that re-express the launch angle and "
    "speed ratio, not a restitution and a friction"
)


def test_rule_sources_are_the_papers_and_pedthrows():
    assert (RULE_SOURCE, BONNET_RULE_SOURCE) == (BRACH, PEDTHROW)
    assert [src for _, src in RULES][:2] == [
        "Brach (2016), text after Figure 2",
        "pedthrow (this project's rule, not the paper's)",
    ]


@pytest.mark.parametrize(
    ("args", "expected"),
    [
        (
            (0.666, 1.021, 0.0),
            Projection(
                "forward",
                False,
                0.666,
                1.021,
                "cg height h = 0.666 m <= leading edge b = 1.021 m: forward projection by the "
                "height rule (Brach 2016)",
                False,
                BRACH,
            ),
        ),
        (
            (1.0, 0.8, None),
            Projection(
                "wrap",
                False,
                1.0,
                0.8,
                "cg height h = 1.000 m > leading edge b = 0.800 m: wrap by the height rule "
                "(Brach 2016)",
                False,
                BRACH,
            ),
        ),
        (
            (0.959, 0.965, math.radians(76.6)),
            Projection(
                "wrap",
                True,
                0.959,
                0.965,
                INCONSISTENT.format(h="0.959") + " (h is within 0.006 m of b)",
                True,
                PEDTHROW,
            ),
        ),
        (
            (0.5, 0.965, math.radians(76.6)),
            Projection("wrap", True, 0.5, 0.965, INCONSISTENT.format(h="0.500"), True, PEDTHROW),
        ),
        (
            (0.959, 0.965, 0.1),
            Projection(
                "forward",
                True,
                0.959,
                0.965,
                "cg height h = 0.959 m <= leading edge b = 0.965 m: forward projection by the "
                "height rule (Brach 2016) (uncertain: |h - b| = 0.006 m is within 0.05 m)",
                False,
                BRACH,
            ),
        ),
        (
            (0.99, 0.965, None),
            Projection(
                "wrap",
                True,
                0.99,
                0.965,
                "cg height h = 0.990 m > leading edge b = 0.965 m: wrap by the height rule "
                "(Brach 2016) (uncertain: |h - b| = 0.025 m is within 0.05 m)",
                False,
                BRACH,
            ),
        ),
        ((0.8, None, None), Projection("unknown", True, 0.8, None, NO_EDGE, False, BRACH)),
        ((0.8, float("nan"), 0.1), Projection("unknown", True, 0.8, None, NO_EDGE, False, BRACH)),
    ],
)
def test_each_projection_with_its_reason_and_source(args, expected):
    got = classify_projection(*args)
    assert got == expected
    assert got.as_dict() == {
        "kind": expected.kind,
        "uncertain": expected.uncertain,
        "inconsistent": expected.inconsistent,
        "launch_height_m": expected.launch_height,
        "bonnet_edge_height_m": expected.bonnet_edge_height,
        "reason": expected.reason,
        "rule_source": expected.rule_source,
        "rules": [{"rule": r, "source": s} for r, s in RULES],
    }


def test_a_wider_margin_marks_a_far_edge_uncertain():
    p = classify_projection(0.6, 0.8, margin=0.25)
    assert p.uncertain and p.reason.endswith("(uncertain: |h - b| = 0.200 m is within 0.25 m)")


def test_projection_flags_in_order_with_their_text():
    wrap = classify_projection(1.0, 0.8)
    assert plausibility_warnings(projection=wrap, launch_angle_advice="--launch-angle") == [
        WRAP_FLAG + "; give a measured or multibody launch angle (--launch-angle)"
    ]
    assert plausibility_warnings(projection=wrap, uses_forward_formula=True) == [
        WRAP_FLAG,
        "a forward-projection formula (Toor-Araszewski, Eq 8) is not applicable to a wrap case",
    ]
    assert plausibility_warnings(projection=classify_projection(0.8, None)) == [
        "projection unknown: no bonnet leading-edge height b; give --bonnet-edge-height"
    ]
    suv = classify_projection(0.959, 0.965, math.radians(76.6))
    assert plausibility_warnings(projection=suv) == [WRAP_FLAG, f"projection {suv.reason}"]
    near = classify_projection(0.959, 0.965, 0.1)
    assert plausibility_warnings(projection=near, uses_forward_formula=True) == [
        f"projection type uncertain: {near.reason}"
    ]


def test_every_range_flag_with_its_numbers():
    flags = plausibility_warnings(
        restitution=(0.2, 1.0),
        impulse_ratio=(0.1, 1.2),
        critical_impulse_ratio=1.2,
        ground_drag=(0.2, 0.6),
        impact_angle=(0.1, 0.5),
        target_launch_angle=(0.2, 0.6),
    )
    assert flags == [
        "e range reaches a bound: 1 (perfectly elastic)",
        "μ = 1.2 > 1: an effective value, not a friction coefficient",
        "f_p 0.2 to 0.6 outside 0.3 to 1.0 (the usual pedestrian-ground drag; Brach's fits "
        "average 0.42)",
        "target launch angle 34.4° above the surface angle γ = 28.6°: the model cannot reach it "
        "(θ = γ - atan μ with μ >= 0)",
    ]
    assert plausibility_warnings(restitution=(0.0, 0.5)) == [
        "e range reaches a bound: 0 (perfectly plastic)"
    ]
    assert plausibility_warnings(restitution=0.0) == ["e on a bound: 0 (perfectly plastic)"]
    assert plausibility_warnings(restitution=[1.0, 1.0]) == ["e on a bound: 1 (perfectly elastic)"]
    assert plausibility_warnings(ground_drag=1.2) == [
        "f_p 1.2 outside 0.3 to 1.0 (the usual pedestrian-ground drag; Brach's fits average 0.42)"
    ]
    assert plausibility_warnings(impulse_ratio=0.9, critical_impulse_ratio=0.5) == [
        "μ = 0.9 above the critical impulse ratio μ_c = 0.5 (tangential sliding reverses; "
        "outside the paper's regime μ <= μ_c)"
    ]


def test_flag_edges():
    # e strictly inside (0, 1), f_p on 0.3 and 1.0, θ equal to γ: no flag
    assert plausibility_warnings(restitution=(1e-9, 1 - 1e-9), ground_drag=(0.3, 1.0)) == []
    assert plausibility_warnings(impact_angle=0.5, target_launch_angle=0.5) == []
    assert plausibility_warnings(impact_angle=0.5, target_launch_angle=0.5 + 1e-9) != []
    # μ at μ_c's relative-and-absolute tolerance is not flagged; just above it is
    mu_c = 0.8
    edge = mu_c * (1 + 1e-9) + 1e-12
    assert plausibility_warnings(impulse_ratio=edge, critical_impulse_ratio=mu_c) == []
    assert plausibility_warnings(impulse_ratio=edge * (1 + 1e-12), critical_impulse_ratio=mu_c)
    # μ = 1 exactly is not "> 1"
    assert plausibility_warnings(impulse_ratio=1.0) == []
    # without μ_c the μ_c flag is not raised, whatever μ
    assert plausibility_warnings(impulse_ratio=0.9) == []


def test_bonnet_angle_flag_text_and_its_edge():
    wrap = classify_projection(1.0, 0.8)
    assert bonnet_angle_warning(wrap, 13.4) == (
        "bonnet angle 13.4° from the vertical with h > b: a near-vertical front on a wrap is "
        "usually an angle measured from the horizontal (use --bonnet-angle-from-horizontal)"
    )
    assert bonnet_angle_warning(wrap, 45.0) is None
    assert bonnet_angle_warning(classify_projection(0.6, 0.8), 13.4) is None
    assert bonnet_angle_warning(None, 13.4) is None and bonnet_angle_warning(wrap, None) is None
    assert plausibility_warnings(projection=wrap, bonnet_angle_deg_given=13.4)[-1] == (
        bonnet_angle_warning(wrap, 13.4)
    )


def test_sliding_rule_choice_overrides_the_projection():
    wrap, forward = classify_projection(1.0, 0.8), classify_projection(0.6, 0.8)
    unknown = classify_projection(0.6, None)
    assert sliding_rule_applies(wrap, True) is True
    assert sliding_rule_applies(forward, False) is False
    assert sliding_rule_applies(wrap) is False
    assert sliding_rule_applies(forward) is True and sliding_rule_applies(unknown) is True
    assert sliding_rule_applies(None) is True


def test_the_rules_every_command_states_in_full():
    from pedthrow.analysis.plausibility import NOT_COVERED

    assert RULES == (
        (
            "height rule: cg height h <= bonnet leading-edge height b can be a forward "
            "projection (launch horizontal); h > b is a wrap",
            "Brach (2016), text after Figure 2",
        ),
        (
            "surface rule: a launch surface at γ >= 45° from the vertical is a bonnet; a "
            "pedestrian launched off it is wrapped, whatever h and b say; h <= b with γ >= 45° "
            "is flagged as inconsistent and treated as a wrap",
            "pedthrow (this project's rule, not the paper's)",
        ),
        (
            "admissibility μ <= μ_c (tangential sliding does not reverse during contact): "
            "applied by default to a forward projection (and an unknown one), where μ is a "
            "friction; not applied by default to a wrap, where μ is an effective value "
            "(--require-no-sliding-reversal applies it, --allow-sliding-reversal lifts it)",
            "pedthrow (this project's rule); the paper's fits lie in μ <= μ_c (Brach 2016, "
            "Table 1 and text)",
        ),
    )
    assert NOT_COVERED == (
        "The model covers wrap and forward projection only (Brach 2016, Introduction); it does "
        "not cover fender vault, roof vault, somersault or carry."
    )


def test_the_surface_rule_starts_at_45_degrees():
    assert classify_projection(0.6, 0.8, math.radians(45.0)).kind == "wrap"
    assert classify_projection(0.6, 0.8, math.radians(44.9)).kind == "forward"
