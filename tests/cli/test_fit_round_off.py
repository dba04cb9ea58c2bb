"""What ``pedthrow fit`` prints for Table 1's case: every line, and no round-off (a bug found
while writing the book's CLI guide: sensitivities of 1e-12 and below printed)."""

import re

from pedthrow.cli import main

TABLE_1 = [
    "fit",
    "--vehicle", "SUV", "--pedestrian", "male50", "--speed-kmh", "40",
    "--launch-speed", "9.4", "--launch-angle", "17.5", "--throw-distance", "12.4",
]  # fmt: skip


def test_fit_sensitivity_table_prints_no_round_off(capsys):
    code = main(TABLE_1)
    out = capsys.readouterr().out
    assert code == 0 and type(code) is int
    table = out.split("sensitivity d(parameter)/d(target):", 1)[1]
    assert not re.search(r"\de-(1[2-9]|[2-9]\d|\d{3})\b", table), table
    assert "-0.000 " not in out  # a residual that rounds to zero has no sign
    # Table 1's SUV / male50 at 40 km/h: e on its upper bound, so not an exact match, and
    # the closed form says which target lies outside the model
    assert out.splitlines() == FIT_TABLE_1


FIT_TABLE_1 = [
    "Least-squares fit (unweighted) of the enhanced Han-Brach model to a multibody result",
    "  e    = 1.000   (bounds [0, 1])",
    "  f_pc = 1.673   (impulse ratio μ; critical 2.022, at or below critical)",
    "  f_p  = 0.491",
    "                    target     model  residual        sd",
    "  launch speed        9.40      9.27    -0.129         1  m/s",
    "  launch angle       17.50     17.47    -0.035         1  deg",
    "  throw distance     12.40     12.40    +0.000         1  m",
    "  residual sum of squares 0.0177; not an exact match; active bounds: restitution=1 (upper)",
    "  closed-form inversion (exact, bounds ignored): e = 1.029, μ = 1.671, f_p = 0.4899; "
    "outside the model: launch speed 9.4 m/s above the model's 9.262 m/s at e = 1 "
    "(μ = 1.671): it needs e = 1.029",
    "  sensitivity d(parameter)/d(target):  per m/s    per deg      per m",
    "    restitution                               +0         +0         +0",
    "    impulse_ratio                       +0.01673   -0.06179         +0",
    "    ground_drag                        +0.009547   -0.03526   -0.06592",
]


def test_exact_fit_prints_a_zero_sensitivity_as_zero(capsys):
    """Appendix A's sheet with the targets of e = 0.3, mu = 0.5, f_p = 0.43: d(mu)/d(launch
    speed) is below what the central differences resolve (it was printed as -2.812e-11, round-off
    whose sign depends on the processor); it is shown as +0 beside the resolved entries."""
    argv = ["fit", "--sheet", "A", "--launch-speed", "3.388555", "--launch-angle", "50.034949",
            "--throw-distance", "2.807934"]  # fmt: skip
    assert main(argv) == 0
    out = capsys.readouterr().out
    table = out.split("sensitivity d(parameter)/d(target):", 1)[1].splitlines()
    assert table[1:] == [
        "    restitution                          +0.3628   +0.01073         +0",
        "    impulse_ratio                             +0   -0.02182         +0",
        "    ground_drag                           +802.1     -23.91      -1057",
    ]
