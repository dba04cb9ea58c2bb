"""``pedthrow presets``: each preset's values as the data file prints them, to at most 4
decimals, half away from zero, trailing zeros dropped (no float noise)."""

import dataclasses

from pedthrow.cli import main


def test_presets_print_each_value_to_four_decimals_without_trailing_zeros(capsys, monkeypatch):
    import pedthrow.cli.presets as presets
    from pedthrow.data import vehicles

    suv = vehicles()["SUV"]
    values = {
        **suv.values,
        "mass_kg": 1700.00004,
        "impact_angle_deg": 76.55555,
        "decel_g": 0.12345,
        "contact_distance_m": 1.1 + 1e-12,
    }
    edited = dataclasses.replace(suv, values=values)
    monkeypatch.setattr(presets, "vehicles", lambda: {"SUV": edited})
    assert main(["presets"]) == 0
    lines = capsys.readouterr().out.splitlines()
    assert lines[2:4] == [
        "  SUV          Hamacher et al. (2012) SUV as in Appendix A",
        "               provides --vehicle-mass 1700, --bonnet-angle 76.5556, "
        "--vehicle-decel 0.1235, --contact-distance 1.1, --uniform-distance 0",
    ]
