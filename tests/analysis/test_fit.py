"""pedthrow.analysis.fit: bounded least squares against Table 1, round trips, the restitution
solver."""

import json

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from pedthrow.analysis.fit import fit_throw, solve_restitution
from pedthrow.cli import main
from pedthrow.data import round_printed
from pedthrow.model.formulas import toor_araszewski_distance
from pedthrow.model.impact import critical_impulse_ratio
from pedthrow.model.throw import throw

from ..cases import SUV

# Table 1 case: SUV (Appendix A inputs), 50th male (cg 0.959 m), 40 km/h; MADYMO 9.4 / 17.5 / 12.4.


def test_table1_fit():
    """Brach 2016, Table 1: e = 1.00, f_pc = 1.67, f_p = 0.49; model 9.3 / 17.5 / 12.4."""
    fit = fit_throw(9.4, 17.5, 12.4, **SUV)
    assert round_printed(fit.restitution, 2) == "1.00"
    assert round_printed(fit.impulse_ratio, 2) == "1.67"
    assert round_printed(fit.ground_drag, 2) == "0.49"
    assert round_printed(fit.launch_speed, 1) == "9.3"
    assert round_printed(fit.launch_angle_deg, 1) == "17.5"
    assert round_printed(fit.throw_distance, 1) == "12.4"
    assert fit.active_bounds == ("restitution=1 (upper)",)
    assert not fit.exact and fit.below_critical
    assert fit.residual_ssq == pytest.approx(float(fit.residuals @ fit.residuals))
    # Appendix A's unrounded outputs, which the sheet prints: 9.27 m/s and 17.47 deg.
    assert round_printed(fit.launch_speed, 2) == "9.27"
    assert round_printed(fit.launch_angle_deg, 2) == "17.47"


@pytest.mark.parametrize("start", [(0, 0, 0.001), (1, 5, 5), (0.5, 0.1, 3.0), (0.9, 3.0, 0.05)])
def test_same_optimum_from_any_start(start):
    ref = fit_throw(9.4, 17.5, 12.4, **SUV)
    fit = fit_throw(9.4, 17.5, 12.4, **SUV, start=start)
    assert fit.residual_ssq == pytest.approx(ref.residual_ssq, rel=1e-9)
    assert (fit.restitution, fit.impulse_ratio, fit.ground_drag) == pytest.approx(
        (ref.restitution, ref.impulse_ratio, ref.ground_drag), abs=1e-7
    )


@settings(max_examples=25)
@given(st.floats(0.05, 0.95), st.floats(0.1, 0.9), st.floats(0.25, 1.0), st.floats(4.0, 20.0))
def test_round_trip_recovers_parameters(e, frac, f_p, v):
    fixed = dict(
        vehicle_mass=1642.0,
        pedestrian_mass=75.7,
        impact_angle=np.radians(71.3),
        launch_height=0.96,
        vehicle_decel=0.8,
        contact_distance=0.3,
    )
    mu = frac * float(critical_impulse_ratio(v, 1642.0, np.radians(71.3), e))
    fwd = throw(
        v,
        fixed["vehicle_mass"],
        fixed["pedestrian_mass"],
        fixed["impact_angle"],
        e,
        mu,
        f_p,
        fixed["launch_height"],
        fixed["vehicle_decel"],
        fixed["contact_distance"],
    )
    if float(fwd.slide_distance) == 0.0:
        return  # f_p is not identifiable when the ground impact stops the slide outright
    fit = fit_throw(
        float(fwd.launch_speed),
        float(fwd.launch_angle_deg),
        float(fwd.throw_distance),
        vehicle_speed=v,
        **fixed,
    )
    assert fit.exact
    assert (fit.restitution, fit.impulse_ratio, fit.ground_drag) == pytest.approx(
        (e, mu, f_p), abs=1e-6
    )


def test_no_unphysical_second_root():
    """A start deep in the region where the ground impact stops the pedestrian still finds
    the physical optimum: the clipped slide has no second root to fall into."""
    fwd = throw(
        SUV["vehicle_speed"], 1700.0, 75.7, SUV["impact_angle"], 0.8, 1.0, 0.5, 0.959, 0.8, 1.11
    )
    fit = fit_throw(
        float(fwd.launch_speed),
        float(fwd.launch_angle_deg),
        float(fwd.throw_distance),
        **SUV,
        start=(0.8, 1.0, 4.0),
    )
    assert fit.ground_drag == pytest.approx(0.5, abs=1e-6)
    assert float(fit.result.ground_speed_after_landing) > 0


def test_bad_fit_input():
    with pytest.raises(ValueError, match="launch_speed"):
        fit_throw(-1.0, 17.5, 12.4, **SUV)
    with pytest.raises(ValueError, match="launch_angle_deg"):
        fit_throw(9.4, 95.0, 12.4, **SUV)
    with pytest.raises(ValueError, match="throw_distance"):
        fit_throw(9.4, 17.5, np.nan, **SUV)


ONEBOX = dict(
    vehicle_mass=2350.0,
    pedestrian_mass=23.0,
    impulse_ratio=0.0,
    ground_drag=0.6,
    launch_height=0.666,
    vehicle_decel=0.7,
)


@pytest.mark.parametrize(("kmh", "printed"), [(20, "0.220"), (50, "0.069")])
def test_solve_restitution_onebox_toor_0deg(kmh, printed):
    """OneBox-Toor section: e 0.220 at 20 km/h and 0.069 at 50 km/h for a 0 deg grille."""
    v = kmh / 3.6
    sol = solve_restitution(
        float(toor_araszewski_distance(v)), vehicle_speed=v, impact_angle=0.0, **ONEBOX
    )
    assert sol.physical and round_printed(sol.restitution, 3) == printed
    assert float(sol.result.throw_distance) == pytest.approx(float(toor_araszewski_distance(v)))


def test_solve_restitution_says_when_unreachable():
    v = 50 / 3.6
    target = float(toor_araszewski_distance(v))
    sol = solve_restitution(target, vehicle_speed=v, impact_angle=np.radians(10), **ONEBOX)
    assert not sol.reachable and np.isnan(sol.restitution) and sol.lowest_distance > target
    ext = solve_restitution(
        target, vehicle_speed=v, impact_angle=np.radians(10), lower=-0.5, **ONEBOX
    )
    assert ext.reachable and not ext.physical and ext.restitution < 0


def test_fit_cli_json(capsys):
    code = main(
        [
            "fit",
            "--vehicle",
            "SUV",
            "--pedestrian",
            "male50",
            "--speed-kmh",
            "40",
            "--launch-speed",
            "9.4",
            "--launch-angle",
            "17.5",
            "--throw-distance",
            "12.4",
            "--json",
        ]
    )
    out = json.loads(capsys.readouterr().out)
    assert code == 0
    for key in (
        "restitution",
        "impulse_ratio",
        "ground_drag",
        "launch_speed",
        "launch_angle_deg",
        "throw_distance",
        "residual_ssq",
        "active_bounds",
        "critical_impulse_ratio",
    ):
        assert key in out
    assert (
        round(out["restitution"], 2),
        round(out["impulse_ratio"], 2),
        round(out["ground_drag"], 2),
    ) == (1.0, 1.67, 0.49)
    assert (
        round(out["launch_speed"], 1),
        round(out["launch_angle_deg"], 1),
        round(out["throw_distance"], 1),
    ) == (9.3, 17.5, 12.4)


def test_fit_cli_text_and_bad_input(capsys):
    code = main(
        [
            "fit",
            "--sheet",
            "A",
            "--launch-speed",
            "9.4",
            "--launch-angle",
            "17.5",
            "--throw-distance",
            "12.4",
        ]
    )
    out = capsys.readouterr().out
    assert code == 0 and "e    = 1.000" in out and "f_pc = 1.673" in out
    code = main(
        [
            "fit",
            "--sheet",
            "A",
            "--launch-speed",
            "-9",
            "--launch-angle",
            "17.5",
            "--throw-distance",
            "12.4",
        ]
    )
    err = capsys.readouterr().err
    assert code == 2 and "--launch-speed=-9 is outside" in err and err.count("\n") == 1


# --- issue 10 item 2: fits explained and weighted -------------------------------------------


def test_weighting_degrees_against_radians_moves_table1():
    """Issue 10: the SUV fit with the angle residual in radians gives mu 1.705, 9.40 m/s, 17.0 deg
    instead of 1.673, 9.27 m/s, 17.47 deg (degrees, the paper's units)."""
    from pedthrow.analysis.fit import fit_throw

    deg = fit_throw(9.4, 17.5, 12.4, **SUV)
    rad = fit_throw(9.4, 17.5, 12.4, **SUV, sd=(1.0, np.degrees(1.0), 1.0))
    assert (round_printed(deg.impulse_ratio, 3), round_printed(deg.launch_speed, 2)) == (
        "1.673",
        "9.27",
    )
    assert round_printed(deg.launch_angle_deg, 2) == "17.47"
    # 1.7045 rounds to 1.704; the "1.705" is the same fit within its rounding
    assert rad.impulse_ratio == pytest.approx(1.705, abs=1e-3)
    assert round_printed(rad.launch_speed, 2) == "9.40"
    assert round_printed(rad.launch_angle_deg, 1) == "17.0"
    assert rad.restitution == deg.restitution == 1.0  # e stays on its bound
    assert rad.sd == (1.0, np.degrees(1.0), 1.0) and deg.sd == (1.0, 1.0, 1.0)


def test_weights_pull_the_fit_towards_the_precise_target():
    from pedthrow.analysis.fit import fit_throw

    plain = fit_throw(9.4, 17.5, 12.4, **SUV)
    tight_speed = fit_throw(9.4, 17.5, 12.4, **SUV, sd=(0.01, 1.0, 1.0))
    tight_angle = fit_throw(9.4, 17.5, 12.4, **SUV, sd=(1.0, 0.01, 1.0))
    assert abs(tight_speed.residuals[0]) < 0.01 < abs(plain.residuals[0])
    assert abs(tight_angle.residuals[1]) < abs(plain.residuals[1]) / 10
    assert abs(tight_speed.residuals[1]) > abs(plain.residuals[1])


def test_bad_standard_deviation_is_refused():
    from pedthrow.analysis.fit import fit_throw
    from pedthrow.model._validate import ParameterError

    with pytest.raises(ParameterError, match="sd_launch_angle"):
        fit_throw(9.4, 17.5, 12.4, **SUV, sd=(1.0, 0.0, 1.0))


def test_closed_form_is_the_fit_inside_the_bounds():
    from pedthrow.analysis.fit import closed_form, fit_throw

    kw = {**SUV, "vehicle_speed": 30 / 3.6}
    fwd = throw(30 / 3.6, 1700.0, 75.7, np.radians(76.6), 0.45, 1.2, 0.6, 0.959, 0.8, 1.11)
    targets = (float(fwd.launch_speed), float(fwd.launch_angle_deg), float(fwd.throw_distance))
    cf = closed_form(*targets, **kw)
    assert cf.inside and cf.reasons == ()
    assert (cf.restitution, cf.impulse_ratio, cf.ground_drag) == pytest.approx(
        (0.45, 1.2, 0.6), abs=1e-10
    )
    fit = fit_throw(*targets, **kw)
    assert fit.exact and fit.starts == 1
    assert fit.closed_form == cf


def test_closed_form_says_why_table1_is_not_exact():
    from pedthrow.analysis.fit import closed_form

    cf = closed_form(9.4, 17.5, 12.4, **SUV)
    assert not cf.inside
    assert cf.restitution == pytest.approx(1.0287, abs=1e-4)  # 9.4 m/s needs e > 1
    assert "needs e = 1.029" in cf.reasons[0]
    above = closed_form(9.4, 80.0, 12.4, **SUV)
    assert above.impulse_ratio < 0 and "above γ = 76.6 deg" in above.reasons[0]


def test_sensitivity_is_the_derivative_of_the_fit():
    """d(e, mu, f_p)/d(targets) against central differences of the fit itself."""
    from pedthrow.analysis.fit import fit_throw

    kw = {**SUV, "vehicle_speed": 30 / 3.6}
    fwd = throw(30 / 3.6, 1700.0, 75.7, np.radians(76.6), 0.45, 1.2, 0.6, 0.959, 0.8, 1.11)
    t = np.array([float(fwd.launch_speed), float(fwd.launch_angle_deg), float(fwd.throw_distance)])
    fit = fit_throw(*t, **kw)
    fd = np.empty((3, 3))
    for j in range(3):
        h = 1e-6 * max(1.0, abs(t[j]))
        up, dn = t.copy(), t.copy()
        up[j] += h
        dn[j] -= h
        fu, fdn = fit_throw(*up, **kw), fit_throw(*dn, **kw)
        pu = np.array([fu.restitution, fu.impulse_ratio, fu.ground_drag])
        pd_ = np.array([fdn.restitution, fdn.impulse_ratio, fdn.ground_drag])
        fd[:, j] = (pu - pd_) / (2 * h)
    assert fit.sensitivity == pytest.approx(fd, rel=1e-6, abs=1e-8)
    # triangular: mu depends on the angle only; e not on the throw distance
    assert fit.sensitivity[1, 0] == pytest.approx(0, abs=1e-8)
    assert fit.sensitivity[1, 2] == pytest.approx(0, abs=1e-8)
    assert fit.sensitivity[0, 2] == pytest.approx(0, abs=1e-8)


def test_cli_sigma_changes_the_suv_fit(capsys):
    assert (
        main(
            [
                "fit",
                "--sheet",
                "A",
                "--launch-speed",
                "9.4",
                "--launch-angle",
                "17.5",
                "--throw-distance",
                "12.4",
                "--json",
            ]
        )
        == 0
    )
    deg = json.loads(capsys.readouterr().out)
    assert (
        main(
            [
                "fit",
                "--sheet",
                "A",
                "--launch-speed",
                "9.4",
                "--launch-angle",
                "17.5",
                "--throw-distance",
                "12.4",
                "--sigma",
                "1",
                "57.29577951308232",
                "1",
                "--json",
            ]
        )
        == 0
    )
    rad = json.loads(capsys.readouterr().out)
    assert round(deg["impulse_ratio"], 3) == 1.673 and round(rad["impulse_ratio"], 2) == 1.70
    assert rad["sd"][1] == pytest.approx(np.degrees(1.0))
    assert set(rad["sensitivity"]) == {"restitution", "impulse_ratio", "ground_drag"}
    assert (
        main(
            [
                "fit",
                "--sheet",
                "A",
                "--launch-speed",
                "9.4",
                "--launch-angle",
                "17.5",
                "--throw-distance",
                "12.4",
                "--sd-launch-angle",
                "-1",
            ]
        )
        == 2
    )
    assert "--sd-launch-angle" in capsys.readouterr().err


def test_closed_form_says_when_f_p_is_not_determined():
    """A throw that ends where the pedestrian lands: every f_p >= V_px / v_y fits."""
    from pedthrow.analysis.fit import closed_form

    kw = {**SUV, "vehicle_speed": 30 / 3.6}
    fwd = throw(30 / 3.6, 1700.0, 75.7, np.radians(76.6), 0.45, 1.2, 5.0, 0.959, 0.8, 1.11)
    assert float(fwd.slide_distance) == 0.0
    cf = closed_form(
        float(fwd.launch_speed), float(fwd.launch_angle_deg), float(fwd.throw_distance), **kw
    )
    assert any(r.startswith("f_p not determined") for r in cf.reasons)
    v_x, v_y = float(fwd.impact.pedestrian_vx), float(fwd.landing_vertical_speed)
    assert cf.ground_drag == pytest.approx(v_x / v_y, rel=1e-12)


def test_sensitivity_on_a_bound_is_gauss_newton():
    """Table 1 (e on its bound, residuals not zero): the reported sensitivity is the
    Gauss-Newton form, which drops the residual-times-curvature term of implicit
    differentiation. Against central differences of the fit itself it differs by 0.2 % of the
    largest entry (documented in FitResult.sensitivity); e's row is exactly zero."""
    from pedthrow.analysis.fit import fit_throw

    t = np.array([9.4, 17.5, 12.4])
    fit = fit_throw(*t, **SUV)
    fd = np.empty((3, 3))
    for j in range(3):
        h = 1e-5 * t[j]
        up, dn = t.copy(), t.copy()
        up[j] += h
        dn[j] -= h
        a, b = fit_throw(*up, **SUV), fit_throw(*dn, **SUV)
        fd[:, j] = (
            np.array([a.restitution, a.impulse_ratio, a.ground_drag])
            - np.array([b.restitution, b.impulse_ratio, b.ground_drag])
        ) / (2 * h)
    assert (fit.sensitivity[0] == 0).all() and (fd[0] == 0).all()
    rel = np.abs(fit.sensitivity - fd).max() / np.abs(fd).max()
    assert 1e-3 < rel < 3e-3, rel  # 0.0021: the neglected second-order term, not noise


def test_a_fit_without_a_slide_reports_the_smallest_ground_drag_and_says_it_is_not_determined(
    tmp_path,
):
    """Targets whose best fit ends where the pedestrian lands (a throw 1 m shorter than the
    model's no-slide throw): every f_p >= V_px/v_y gives the same residuals, so f_p is not
    determined. The fit says so and shows the smallest, V_px/v_y, whatever its start (not
    the point of that ray the optimiser's last bits happen to stop at)."""
    from pedthrow.analysis import runs
    from pedthrow.analysis.fit import fit_table

    from ..cases import SUV, forward
    from ..cases import targets as run_targets

    r = forward(0.3, 0.5, 0.5)
    v, th, _ = run_targets(r)
    short = float(r.throw_distance - r.slide_distance) - 1.0
    fits = [fit_throw(v, th, short, start=s, **SUV) for s in (None, (0.5, 0.2, 3.0), (0.2, 1, 8))]
    for f in fits:
        assert not f.exact and not f.ground_drag_determined
        assert float(f.result.slide_distance) == pytest.approx(0.0, abs=1e-12)
        stop = float(f.result.impact.pedestrian_vx / f.result.landing_vertical_speed)
        assert f.ground_drag == pytest.approx(stop, rel=1e-12)
        assert f.row()["ground_drag_determined"] is False
        assert f.as_dict()["ground_drag_determined"] is False
        assert np.all(f.sensitivity[2] == 0.0)  # f_p does not move with the targets
    assert fits[1].ground_drag == pytest.approx(fits[0].ground_drag, rel=1e-12)
    assert fits[2].ground_drag == pytest.approx(fits[0].ground_drag, rel=1e-12)
    # a fit that slides is determined
    assert fit_throw(*run_targets(forward(0.3, 0.5, 0.3)), **SUV).ground_drag_determined
    # fit_table on the same run (Table 1's SUV preset): the same value, and a flag says why
    header = (
        "run_id,source_tool,vehicle,pedestrian,speed_kmh,vehicle_decel_g,contact_distance_m,"
        "launch_speed_m_per_s,launch_angle_deg,throw_distance_m\n"
    )
    path = tmp_path / "short.csv"
    path.write_text(header + f"short,test,SUV,male50,40,0.8,1.11,{v!r},{th!r},{short!r}\n")
    row = fit_table(runs.read_runs(path)).iloc[0]
    assert row.ground_drag == pytest.approx(fits[0].ground_drag, rel=1e-9)
    assert "f_p not determined: the best fit ends without a slide" in row["flags"]
    assert row.d_ground_drag_d_throw_distance == 0.0


def test_fit_throw_refusals_read_in_full():
    """The one-line refusals of a target or a standard deviation: name, value, range, unit."""
    from pedthrow.analysis.fit import fit_throw

    def refusal(*targets, **kw):
        with pytest.raises(ValueError) as err:
            fit_throw(*targets, **SUV, **kw)
        return str(err.value)

    assert refusal(9.4, 90.0, 12.4) == (
        "launch_angle_deg=90.0 is outside the allowed range (-90, 90) deg"
    )
    assert refusal(9.4, 17.5, 12.4, sd=(1.0, 1.0)) == (
        "sd must give three standard deviations (m/s, deg, m) or None"
    )
    assert refusal(9.4, 17.5, 12.4, sd=(1.0, 0.0, 1.0)) == (
        "sd_launch_angle=0.0 is outside the allowed range (0, inf) deg"
    )
    with pytest.raises(ValueError) as err:
        fit_throw(9.4, 17.5, 12.4, **{**SUV, "vehicle_mass": np.array([1700.0, 1800.0])})
    assert str(err.value) == "a fit is for one case: vehicle_mass must be a scalar"
