"""What ``--help`` shows a user: each command's line in ``pedthrow --help``, the units and
ranges named by metavars and option help, and a command's description."""

import sys
from pathlib import Path

import pytest

from pedthrow.cli import main


def help_text(capsys, monkeypatch, *command):
    """The help of ``pedthrow COMMAND``, its whitespace folded (argparse wraps at COLUMNS)."""
    monkeypatch.setenv("COLUMNS", "400")
    with pytest.raises(SystemExit) as stop:
        main([*command, "--help"])
    out, err = capsys.readouterr()
    assert (stop.value.code, err) == (0, "")
    return " ".join(out.split())


def test_top_level_help_describes_case_and_toor(capsys, monkeypatch):
    text = help_text(capsys, monkeypatch)
    assert "case run one case and print the Appendix-style sheet" in text
    assert "toor Toor-Araszewski formula (Eq 8)" in text


def test_fit_help_describes_the_fit_and_names_x_l_in_metres(capsys, monkeypatch):
    text = help_text(capsys, monkeypatch, "fit")
    assert "Fit e, f_pc and f_p to a multibody launch speed, angle and throw distance" in text
    assert "--assume-contact-distance M x_L [m]" in text


def test_scene_options_show_a_value_in_case_and_a_range_in_speed_help(capsys, monkeypatch):
    grade = "road grade φ, positive uphill in the direction of travel (default 0) [deg]"
    text = help_text(capsys, monkeypatch, "case")
    assert f"--road-grade-deg X, --road-grade X {grade}" in text
    text = help_text(capsys, monkeypatch, "speed")
    assert f"--road-grade-deg X|LOW:HIGH|..., --road-grade X|LOW:HIGH|... {grade}" in text


def test_simulate_help_shows_workers_n_and_the_sensitivity_cases(capsys, monkeypatch):
    text = help_text(capsys, monkeypatch, "simulate")
    assert "--workers N local processes (default: cores)" in text
    assert "also run SUV/male50/40 km/h with other front stiffness and ground friction" in text


def test_speed_help_describes_the_min_max_option(capsys, monkeypatch):
    text = help_text(capsys, monkeypatch, "speed")
    assert "also the deterministic minimum and maximum impact speed over the input box" in text
    assert "XX" not in text


def test_toor_help_names_the_throw_distance_in_metres_and_json_in_si(capsys, monkeypatch):
    text = help_text(capsys, monkeypatch, "toor")
    assert "--throw-distance M throw distance s_p [m]" in text
    assert "print one JSON object (SI units)" in text and "XX" not in text


# --- every command's whole --help, against the committed text -------------------------------

HELP = Path(__file__).with_name("help")  # pedthrow.txt (the top level), then one per command
WIDTH = "100"  # COLUMNS the committed texts were written at (argparse wraps at COLUMNS - 2)


def _commands():
    from pedthrow.cli import build_parser

    sub = next(a for a in build_parser()._actions if a.dest == "command")
    return list(sub.choices)


def test_every_command_has_a_committed_help_text():
    assert sorted(p.stem for p in HELP.glob("*.txt")) == sorted(["pedthrow", *_commands()])


@pytest.mark.skipif(
    sys.version_info[:2] not in ((3, 11), (3, 12)),
    reason="argparse's layout of aliases and metavars changed in Python 3.13",
)
@pytest.mark.parametrize("command", ["pedthrow", *_commands()])
def test_help_is_the_committed_text(capsys, monkeypatch, command):
    """The whole help a user reads (usage, description, every option's names, metavar and
    help, the groups), at 100 columns. To rewrite a text after a deliberate change:
    ``COLUMNS=100 pedthrow COMMAND --help > tests/cli/help/COMMAND.txt``, then read its diff."""
    monkeypatch.setenv("COLUMNS", WIDTH)
    with pytest.raises(SystemExit) as stop:
        main(["--help"] if command == "pedthrow" else [command, "--help"])
    out, err = capsys.readouterr()
    assert (stop.value.code, err) == (0, "")
    assert out == (HELP / f"{command}.txt").read_text(encoding="utf-8")
