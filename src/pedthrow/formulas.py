"""Type I formulas: speed from throw distance alone.

Toor-Araszewski forward-projection formula (Brach 2016, Eq 8)
--------------------------------------------------------------
``v_c = a s_p^b`` with ``a = 2.29`` (m/s per m^b) and ``b = 0.6147``, ``v_c`` in m/s
and ``s_p`` in m, from a statistical analysis of forward-projection tests by
A. Toor and M. Araszewski (2003), as quoted by Brach (2016, Eq 8; the coefficients
are in ``data/published/toor_araszewski.csv``).

Searle's minimum and maximum speeds
-----------------------------------
``v_min = √(2 μ g s / (1 + μ²))`` and ``v_max = √(2 μ g s)``, with ``s`` the total
throw distance and ``μ`` the pedestrian-ground friction (drag) coefficient: J. A.
Searle and A. Searle, "The trajectories of pedestrians, motorcycles, motorcyclists,
etc., following a road accident", SAE Technical Paper 831622 (1983). ``v_min`` is the
least launch speed, over all launch angles, that gives the distance; ``v_max`` the
speed of a launch that slides the whole way.
"""

from __future__ import annotations

import numpy as np

from ._validate import check

__all__ = [
    "TOOR_A",
    "TOOR_B",
    "searle_speed_limits",
    "toor_araszewski_distance",
    "toor_araszewski_speed",
]

TOOR_A = 2.29  # m/s per m^b, Brach 2016 Eq 8
TOOR_B = 0.6147  # -, Brach 2016 Eq 8


def toor_araszewski_speed(throw_distance):
    """Vehicle speed from throw distance, ``v_c = 2.29 s_p^0.6147`` (Eq 8).

    Parameters
    ----------
    throw_distance : array_like
        ``s_p``, m, > 0.

    Returns
    -------
    ndarray
        ``v_c``, m/s.
    """
    s_p = check("throw_distance", throw_distance, 0, lower_closed=False, unit="m")
    return TOOR_A * s_p**TOOR_B


def toor_araszewski_distance(vehicle_speed):
    """Throw distance from vehicle speed, the inverse of Eq 8: ``s_p = (v_c / 2.29)^(1/0.6147)``.

    Parameters
    ----------
    vehicle_speed : array_like
        ``v_c``, m/s, > 0.

    Returns
    -------
    ndarray
        ``s_p``, m.
    """
    v_c = check("vehicle_speed", vehicle_speed, 0, lower_closed=False, unit="m/s")
    return (v_c / TOOR_A) ** (1.0 / TOOR_B)


def searle_speed_limits(throw_distance, friction, gravity=9.81):
    """Searle's minimum and maximum speeds for a throw distance (Searle & Searle 1983).

    Parameters
    ----------
    throw_distance : array_like
        ``s``, m, > 0.
    friction : array_like
        ``μ``, pedestrian-ground friction (the throw model's ``f_p``), > 0.
    gravity : float
        ``g``, m/s².

    Returns
    -------
    (ndarray, ndarray)
        ``v_min = √(2 μ g s / (1 + μ²))`` and ``v_max = √(2 μ g s)``, m/s.
    """
    s = check("throw_distance", throw_distance, 0, lower_closed=False, unit="m")
    mu = check("friction", friction, 0, lower_closed=False)
    g = check("gravity", gravity, 0, lower_closed=False, unit="m/s²")
    v_max = np.sqrt(2.0 * mu * g * s)
    return v_max / np.sqrt(1.0 + mu**2), v_max
