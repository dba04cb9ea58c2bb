"""Options each command takes, refuses and passes on: what a user gets for a given or a
forbidden option (the one-line refusal, exit status 2), and the value a command hands on."""

import json
from pathlib import Path

from pedthrow.cli import main

ROOT = Path(__file__).resolve().parents[2]
TABLE = ROOT / "examples" / "multibody_runs.csv"
SPEED = [
    "speed", "--vehicle", "OneBox", "--pedestrian", "child6", "--throw-distance", "18.76",
    "--restitution", "0:0.3", "--ground-drag", "0.45:0.75", "--bonnet-angle", "0:10",
    "--launch-height", "0.6:0.7", "--samples", "2000", "--json",
]  # fmt: skip


def run(capsys, *args):
    code = main(list(args))
    out, err = capsys.readouterr()
    return code, out, err


def test_simulate_grid_refuses_zero_workers_in_one_line(capsys, tmp_path):
    grid = tmp_path / "grid.csv"
    code, out, err = run(capsys, "simulate", "--grid", str(grid), "--workers", "0")
    assert (code, out, grid.exists()) == (2, "", False)
    assert err == "pedthrow: error: --workers=0 must be at least 1\n"


def test_calibrate_hands_a_given_seed_on_as_an_int_and_refuses_a_negative(capsys, monkeypatch):
    import pedthrow.analysis.calibrate as cal

    class Stop(Exception):
        pass

    seeds = []

    def fitted(name, *, samples, seed):
        seeds.append(seed)
        raise Stop

    monkeypatch.setattr(cal, "calibrate", fitted)
    try:
        main(["calibrate", "--samples", "1000", "--seed", "7"])
    except Stop:
        pass
    assert seeds == [7] and type(seeds[0]) is int
    code, out, err = run(capsys, "calibrate", "--seed=-1")
    assert (code, out, seeds) == (2, "", [7])
    assert "--seed" in err and err.count("\n") == 1


def test_fit_refuses_the_parameters_it_fits(capsys):
    for option in ("--restitution", "--impulse-ratio", "--ground-drag"):
        code, out, err = run(capsys, "fit", "--csv", str(TABLE), option, "0.5")
        assert (code, out) == (2, "")
        assert "unrecognized arguments" in err and option in err and err.count("\n") == 1


def test_fit_csv_takes_x_l_0_for_rows_without_contact_distance(capsys, monkeypatch, tmp_path):
    import pedthrow.analysis.fit as fit

    given = []
    real = fit.fit_table

    def recorded(runs, *, defaults):
        given.append(dict(defaults))
        return real(runs.iloc[:1], defaults=defaults)

    monkeypatch.setattr(fit, "fit_table", recorded)
    code, _, err = run(capsys, "fit", "--csv", str(TABLE), "--out", str(tmp_path / "f.csv"))
    assert code == 0, err
    assert given[0]["contact_distance_m"] == 0.0


def test_speed_takes_launch_angle_deg_as_an_alias_of_launch_angle(capsys):
    code, short, err = run(capsys, *SPEED, "--launch-angle", "20:30")
    assert code == 0, err
    code, long, err = run(capsys, *SPEED, "--launch-angle-deg", "20:30")
    assert code == 0, err
    assert json.loads(long) == json.loads(short)


def test_ctrl_c_in_a_command_prints_one_line_and_exits_130(capsys, monkeypatch):
    import pedthrow.cli.toor as toor

    def interrupted(args):
        raise KeyboardInterrupt

    monkeypatch.setattr(toor, "run", interrupted)
    code, out, err = run(capsys, "toor", "--throw-distance", "20")
    assert (code, out, err) == (130, "", "pedthrow: interrupted\n")


def test_unknown_preset_lists_the_named_only_presets_comma_separated(capsys):
    code, _, err = run(capsys, "case", "--vehicle", "bus", "--pedestrian", "male50")
    assert code == 2
    named = err.split(" (")[1].split(": named in the paper")[0]
    assert "sedan" in named.split(", ")
    assert all(n and n.strip() == n and "XX" not in n for n in named.split(", "))


def test_a_negative_value_after_a_long_option_is_joined_to_it():
    from pedthrow.cli.common import join_negative_values as join

    assert join(["--road-grade", "-5:5", "--json"]) == ["--road-grade=-5:5", "--json"]
    assert join(["--a", "-.5", "--b", "-inf", "--c", "-3"]) == ["--a=-.5", "--b=-inf", "--c=-3"]
    assert join(["-5", "--a=1", "-5", "--b", "-h", "--c", "-infx"]) == [
        "-5", "--a=1", "-5", "--b", "-h", "--c", "-infx",
    ]  # fmt: skip


def test_speed_with_a_vehicle_travel_or_rest_gap_asks_for_the_vehicle_decel(capsys):
    """average has no a_2: without --vehicle-travel or --rest-gap none is needed (x_L = 0);
    with either the vehicle's travel is computed, and a_2 must be given."""
    wrap = ["speed", "--vehicle", "average", "--pedestrian", "male50", "--throw-distance", "20"]
    wrap += ["--samples", "5"]
    for scene, needs in (
        (["--vehicle-travel", "11"], "a measured vehicle travel needs a_2"),
        (["--rest-gap", "-2"], "a measured rest gap needs a_2"),
        (
            ["--vehicle-travel", "11", "--rest-gap", "-2"],
            "a measured vehicle travel and rest gap need a_2",
        ),
    ):
        assert run(capsys, *wrap, *scene) == (
            2,
            "",
            f"pedthrow: error: missing --vehicle-decel ({needs}); "
            "vehicle preset 'average' has no --vehicle-decel (pedthrow presets lists what each "
            "preset provides)\n",
        )
        code, out, _ = run(capsys, *wrap, *scene, "--vehicle-decel", "0.7", "--json")
        assert code == 0 and json.loads(out)["inputs"]["vehicle_decel"] == "0.7 g"
