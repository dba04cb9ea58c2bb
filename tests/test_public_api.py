"""The top-level namespace: the names a reader reaches for, each the layer's own object, and an
`import pedthrow` that stays light (the heavy layers load on first use)."""

import subprocess
import sys

import pytest

import pedthrow
from pedthrow.analysis import fit, reconstruct
from pedthrow.model import energy, formulas, impact, throw


@pytest.mark.parametrize(
    ("name", "module"),
    [
        ("impact", impact),
        ("ImpactResult", impact),
        ("critical_impulse_ratio", impact),
        ("throw", throw),
        ("ThrowResult", throw),
        ("energy_account", energy),
        ("toor_araszewski_distance", formulas),
        ("fit_throw", fit),
        ("fit_table", fit),
        ("FitResult", fit),
        ("reconstruct", reconstruct),
        ("speed_bounds", reconstruct),
    ],
)
def test_each_public_name_is_the_layer_s_own(name, module):
    assert getattr(pedthrow, name) is getattr(module, name)
    assert name in pedthrow.__all__ and name in dir(pedthrow)


def test_an_unknown_name_is_an_attribute_error():
    with pytest.raises(AttributeError, match="no attribute 'fit_everything'"):
        pedthrow.fit_everything  # noqa: B018


def test_import_pedthrow_loads_no_optimiser():
    code = "import sys, pedthrow; print('scipy.optimize' in sys.modules, 'pandas' in sys.modules)"
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    assert out.stdout.split() == ["False", "False"]


def test_a_name_looked_up_again_is_the_same_object():
    first = pedthrow.fit_throw
    assert pedthrow.fit_throw is first is fit.fit_throw  # the second look-up, from globals()


def test_a_name_not_yet_loaded_is_loaded_once_and_then_kept(monkeypatch):
    """Each public name is looked up by __getattr__ on first use (here forced by removing the
    cached attribute), then stored as a plain attribute that later look-ups return."""
    for name in ("throw", "ImpactResult", "energy_account", "toor_araszewski_distance"):
        monkeypatch.delattr(pedthrow, name, raising=False)
        assert name not in vars(pedthrow)
        first = getattr(pedthrow, name)
        assert vars(pedthrow)[name] is first  # kept as a plain attribute
        assert getattr(pedthrow, name) is first
    assert pedthrow.throw is throw.throw and pedthrow.ImpactResult is impact.ImpactResult
    assert pedthrow.energy_account is energy.energy_account
    assert pedthrow.toor_araszewski_distance is formulas.toor_araszewski_distance


def test_an_unknown_name_says_which_module_and_name():
    with pytest.raises(AttributeError) as exc:
        pedthrow.__getattr__("fit_everything")
    assert str(exc.value) == "module 'pedthrow' has no attribute 'fit_everything'"


def test_dir_lists_every_public_name_and_the_module_s_own_sorted():
    names = pedthrow.__dir__()
    assert names == sorted(names)
    assert set(pedthrow.__all__) <= set(names)
    assert {"__version__", "__all__", "__getattr__", "__dir__"} <= set(names)


def test_the_public_names_and_the_version():
    assert pedthrow.__version__ == "0.1.0"
    assert sorted(pedthrow.__all__) == [
        "FitResult",
        "ImpactResult",
        "ThrowResult",
        "__version__",
        "critical_impulse_ratio",
        "energy_account",
        "fit_table",
        "fit_throw",
        "impact",
        "reconstruct",
        "speed_bounds",
        "throw",
        "toor_araszewski_distance",
    ]
