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


def test_presets_list_every_preset_with_what_it_provides_and_what_the_paper_does_not_print(
    capsys,
):
    """Both tables in file order: a preset without values says so and the listing goes on;
    "not printed in the paper" names only the options of that kind of preset."""
    assert main(["presets"]) == 0
    assert capsys.readouterr().out.splitlines() == [
        "Presets (names are case-insensitive; explicit options override a preset's values)",
        "Vehicle presets (--vehicle NAME, from data/vehicles.csv):",
        "  SUV          Hamacher et al. (2012) SUV as in Appendix A",
        "               provides --vehicle-mass 1700, --bonnet-angle 76.6, "
        "--vehicle-decel 0.8, --contact-distance 1.11, --uniform-distance 0",
        "  SUV-text     Hamacher et al. (2012) SUV as in the text",
        "               provides --vehicle-mass 1700, --bonnet-angle 76.6",
        "               not printed in the paper: --vehicle-decel, "
        "--contact-distance, --uniform-distance",
        "  OneBox       Hamacher et al. (2012) OneBox; grille launch surface at 0 deg as in "
        "Appendix B",
        "               provides --vehicle-mass 2350, --bonnet-angle 0, "
        "--vehicle-decel 0.7, --contact-distance 0, --uniform-distance 0",
        "  average      Average of the six Hamacher et al. (2012) vehicles",
        "               provides --vehicle-mass 1642, --bonnet-angle 71.3",
        "               not printed in the paper: --vehicle-decel, "
        "--contact-distance, --uniform-distance",
        "  compact      Hamacher et al. (2012) compact car",
        "               no values: named in the paper only, so not usable alone",
        "  sedan        Hamacher et al. (2012) sedan",
        "               no values: named in the paper only, so not usable alone",
        "  van          Hamacher et al. (2012) van",
        "               no values: named in the paper only, so not usable alone",
        "  sports-car   Hamacher et al. (2012) sports car",
        "               no values: named in the paper only, so not usable alone",
        "Pedestrian presets (--pedestrian NAME, from data/pedestrians.csv):",
        "  male50       50th-percentile male (MADYMO), cg height as used in Appendix A",
        "               provides --pedestrian-mass 75.7, --launch-height 0.959",
        "  male50-text  50th-percentile male (MADYMO), cg height as stated in the text",
        "               provides --pedestrian-mass 75.7, --launch-height 0.8438",
        "  child6       6-year-old child (MADYMO)",
        "               provides --pedestrian-mass 23, --launch-height 0.666",
        "  male95       95th-percentile male (MADYMO)",
        "               no values: named in the paper only, so not usable alone",
        "  female5      5th-percentile female (MADYMO)",
        "               no values: named in the paper only, so not usable alone",
    ]
