"""Type I formulas: Toor-Araszewski (Brach 2016 Eq 8)."""

import numpy as np
import pytest

from pedthrow.data import read_csv
from pedthrow.formulas import TOOR_A, TOOR_B, toor_araszewski_distance, toor_araszewski_speed
from pedthrow.paths import PUBLISHED


def test_coefficients_are_the_published_ones():
    rows = {
        r["coefficient"]: float(r["printed"]) for r in read_csv(PUBLISHED / "toor_araszewski.csv")
    }
    assert (TOOR_A, TOOR_B) == (rows["a"], rows["b"])


def test_appendix_b_throw_distance_is_about_50_kmh():
    # Appendix B: s_p = 18.76 m for the 50 km/h OneBox-child Toor fit.
    assert float(toor_araszewski_speed(18.76)) * 3.6 == pytest.approx(50.0, abs=0.05)


def test_inverse():
    s = np.linspace(1.0, 60.0, 100)
    assert toor_araszewski_distance(toor_araszewski_speed(s)) == pytest.approx(s, rel=1e-12)


@pytest.mark.parametrize("bad", [0.0, -1.0, np.nan, np.inf])
def test_bad_input(bad):
    with pytest.raises(ValueError, match="throw_distance"):
        toor_araszewski_speed(bad)
    with pytest.raises(ValueError, match="vehicle_speed"):
        toor_araszewski_distance(bad)
