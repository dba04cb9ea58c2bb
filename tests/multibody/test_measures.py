"""The measures full-scale cadaver (PMHS) tests report, as the open model computes them (issue
20.2): head impact time, head wrap-around distance (WAD), head impact speed relative to the
vehicle, head/T1/pelvis trajectories in the vehicle frame, and the run flags.

Everything here is about the OPEN model; none of it is a check against the paper.
"""

from __future__ import annotations

import dataclasses
import math

import numpy as np
import pandas as pd
import pytest

pytest.importorskip("mujoco")

from pedthrow.data import read_csv
from pedthrow.multibody import grid
from pedthrow.multibody.anthropometry import MB_DATA, pedestrian
from pedthrow.multibody.fronts import front, profile, settings, wrap_around_distance
from pedthrow.multibody.run import simulate
from pedthrow.paths import DATA

GENERATED = DATA / "generated"
SHORT = ("low-sedan", "female5", 20.0)  # a cheap full case with a head strike (3-D model)


@pytest.fixture(scope="module")
def short_with_frames():
    return simulate(*SHORT, frames_every=0.05)


@pytest.fixture(scope="module")
def details():
    return pd.read_csv(GENERATED / "open_multibody_details.csv", comment="#")


def _row(name):
    return {r["name"]: r for r in read_csv(MB_DATA / "fronts.csv")}[name]


def test_wad_is_measured_from_the_ground_along_the_profile():
    fr, row = front("SUV"), _row("SUV")
    lead, top = (float(row[k]) for k in ("bumper_lead_m", "bumper_top_m"))
    pts = profile(fr)
    assert tuple(pts[0]) == (lead, 0.0)  # the tape starts on the ground below the bumper face
    # the bonnet leading edge: up the bumper face, then along the leading-edge plate
    ble_wad = top + math.hypot(lead, fr.ble_height - top)
    assert wrap_around_distance(fr, 0.0, fr.ble_height) == pytest.approx(ble_wad, abs=1e-12)
    # a point 3 cm inside the bonnet (a deflected plate) has the WAD of the surface point
    bonnet = fr.parts[2]
    mid = np.add(bonnet.start, bonnet.end) / 2
    inside = mid - 0.03 * np.array(bonnet.normal)
    half = 0.5 * math.hypot(*np.subtract(bonnet.end, bonnet.start))
    assert wrap_around_distance(fr, *inside) == pytest.approx(ble_wad + half, abs=1e-12)
    # along the profile the WAD only grows
    along = [wrap_around_distance(fr, *p) for p in pts]
    assert np.all(np.diff(along) > 0)


def test_a_gap_between_the_bumper_and_the_bonnet_is_bridged_by_a_straight_line():
    """A front without a leading-edge plate whose bumper face is ahead of the BLE: the
    profile goes straight from the bumper's top to the BLE, and the WAD with it."""
    fr = front("SUV")
    assert [p.name for p in fr.parts][:2] == ["bumper", "edge"]
    gapped = dataclasses.replace(fr, parts=(fr.parts[0], *fr.parts[2:]))
    bumper, bonnet = gapped.parts[:2]
    pts = profile(gapped)
    assert [tuple(p) for p in pts[:4]] == [
        (bumper.start[0], 0.0),
        bumper.start,
        bumper.end,
        bonnet.start,
    ]
    ble_wad = bumper.end[1] + math.hypot(*np.subtract(bonnet.start, bumper.end))
    assert wrap_around_distance(gapped, *bonnet.start) == pytest.approx(ble_wad, abs=1e-12)


def test_head_strike_measures_match_the_trajectories(short_with_frames):
    r = short_with_frames
    assert r.head_impact_part in [p.name for p in front(SHORT[0]).parts]
    assert 0 < r.head_impact_time < 1.0
    first_contact = r.separation_time - r.contact_time  # s after the release
    tab = grid.frames_table(r)
    head = tab[tab.geom == "head_cg"].set_index("t")
    t_hit = first_contact + r.head_impact_time
    near = head.iloc[int(np.argmin(np.abs(head.index - t_hit)))]
    assert abs(near.name - t_hit) <= 0.001 + 1e-9  # points every 2 ms
    # the head's cg at the strike lies within a head radius (+ plate deflection) of the front
    radius = next(s.radius for s in pedestrian(SHORT[1]).segments if s.name == "head")
    fr = front(SHORT[0])
    wad_of_cg = wrap_around_distance(fr, near.x0_vehicle, near.z0)
    assert abs(wad_of_cg - r.head_wad) < 1.5 * radius
    # the head moves towards the vehicle (vehicle frame: x falls) faster than ~ the impact speed
    v_rel = np.hypot(*np.gradient(head[["x0_vehicle", "z0"]].to_numpy(), head.index, axis=0).T)
    at = int(np.argmin(np.abs(head.index - t_hit)))
    assert abs(v_rel[at - 2] - r.head_impact_speed) < 0.25 * r.head_impact_speed


def test_trajectory_points_in_both_frames(short_with_frames):
    tab = grid.frames_table(short_with_frames)
    assert {"head_cg", "T1", "pelvis"} <= set(tab.geom)
    for name in ("T1", "pelvis"):
        pts = tab[tab.geom == name]
        assert (pts.x0 == pts.x1).all() and (pts.r == 0).all()
        assert np.diff(pts.t.to_numpy()[:10]) == pytest.approx(0.002)
    # x in the vehicle frame = world x minus the vehicle's travel; z is shared
    t0 = tab[tab.t == 0]
    lower = t0[t0.geom == "pelvis"].iloc[0]
    # at the release the pelvis stands just ahead of the bonnet leading edge (vehicle x = 0)
    assert lower.x0 - lower.x0_vehicle < 0 < lower.x0_vehicle < 0.5
    later = tab[(tab.geom == "pelvis") & (tab.t == 0.05)].iloc[0]
    travel = (later.x0 - later.x0_vehicle) - (lower.x0 - lower.x0_vehicle)
    assert travel == pytest.approx(SHORT[2] / 3.6 * 0.05, rel=0.1)  # the vehicle moved
    # T1 above the pelvis and below the head's cg in the standing pose
    z = t0.set_index("geom").z0
    assert z["pelvis"] < z["T1"] < z["head_cg"]


def test_flags_follow_their_definitions(details):
    runs = pd.read_csv(GENERATED / "open_multibody.csv", comment="#")
    flags = details["flags"].fillna("").str.split(";")
    below = details.launch_angle_deg < 0
    assert (flags[below].map(lambda f: "launch_below_horizontal" in f)).all()
    assert not (flags[~below].map(lambda f: "launch_below_horizontal" in f)).any()
    limit = settings()["carry_speed_fraction"] * runs.speed_kmh / 3.6
    stopped = runs.vehicle_speed_at_separation_m_per_s < limit
    assert stopped.any()  # the average front nearly stops under the 95th male at 20 km/h
    assert flags[stopped].map(lambda f: "carry" in f).all()
    no_landing = details.alt_separation_time.isna()
    assert flags[no_landing].map(lambda f: "no_landing" in f).all()


def test_sedan_names_the_low_sedan_front():
    assert front("sedan").name == "low-sedan"
    r = simulate("sedan", "child6", 20.0, max_time=0.1)
    assert r.vehicle == "low-sedan"
    # cut short while still in contact: named, with the last state's values (no IndexError)
    assert "no_separation" in r.flags and "no_rest" in r.flags


def test_ground_impulse_during_contact_is_small_but_for_the_tall_male(details):
    """docs/open-multibody.md: on the 3-D grid the ground's horizontal impulse on the feet up to
    separation is at most 1.5 % of the transmitted impulse for the 50th male, the child and the
    5th female (Brach's free pedestrian), but not for the 95th male on the low sedan at
    20 km/h, a carry (34 %)."""
    share = (details.ground_impulse / details.vehicle_contact_impulse).abs()
    tall = details.pedestrian == "male95"
    assert share[~tall].max() < 0.015
    assert share[tall].max() > 0.30
    worst = details.run_id[share.idxmax()]
    assert worst == "open-low-sedan-male95-20kmh"


@pytest.mark.parametrize(
    "name, stature_m, mass_kg, sex",
    [
        ("female5", 1.501, 48.99, "female"),  # Hybrid III 5th female: 59.1 in, 108.0 lb (NHTSA)
        ("male95", 1.880, 100.0, "male"),  # Hybrid III 95th male: 188 cm, 100 kg (secondary)
    ],
)
def test_hybrid_iii_sizes_are_the_cited_ones(name, stature_m, mass_kg, sex):
    p = pedestrian(name)
    assert (p.stature, p.mass) == (stature_m, mass_kg)
    row = {r["name"]: r for r in read_csv(MB_DATA / "pedestrians.csv")}[name]
    assert row["sex"] == sex and row["target_cg_height_m"] == ""  # no cited cg height: missing
    head = next(s for s in p.segments if s.name == "head")
    # de Leva's vertex-C7 head: its cg 0.5002 (male) / 0.4841 (female) of its length down
    fraction = {"male": 0.5002, "female": 0.4841}[sex]
    length = head.top[2] - head.bottom[2]
    assert (head.top[2] - head.com[2]) / length == pytest.approx(fraction)


def _committed_lines(name, run_id):
    """The header and ``run_id``'s line of a committed table, as written."""
    lines = (GENERATED / name).read_text(encoding="utf-8").splitlines()
    header = next(ln for ln in lines if not ln.startswith("#"))
    return header, next(ln for ln in lines if ln.startswith(f"{run_id},"))


def test_a_fresh_runs_tables_are_the_committed_rows_as_written(short_with_frames, tmp_path):
    """run_table and details_table of the short case, written by write_csv, give the committed
    header and row of open_multibody.csv and open_multibody_details.csv character for character
    (every column, every value to its 6 printed digits); the file starts with the provenance
    lines and reads back into the same columns."""
    r = short_with_frames
    rid = grid.run_id(r)
    assert rid == "open-low-sedan-female5-20kmh"
    for table, name in (
        (grid.run_table([r]), "open_multibody.csv"),
        (grid.details_table([r]), "open_multibody_details.csv"),
    ):
        path = tmp_path / name
        grid.write_csv(table, path)
        text = path.read_text(encoding="utf-8")
        assert "\r" not in text
        lines = text.splitlines()
        assert lines[:3] == list(grid.PROVENANCE)
        assert (lines[3], lines[4]) == _committed_lines(name, rid), name
        assert len(lines) == 5
        back = pd.read_csv(path, comment="#")
        assert list(back.columns) == list(table.columns)  # no index column added
        assert back.run_id[0] == rid
    tab = grid.run_table([r])
    assert tab.bonnet_angle_from[0] == "vertical"
    assert tab.vehicle_mass_kg[0] == front(SHORT[0]).mass


def test_write_csv_takes_its_own_header_lines(tmp_path):
    path = tmp_path / "t.csv"
    grid.write_csv(pd.DataFrame({"a": [1.0 / 3, 2.0], "b": ["x", "y"]}), path, header=["# one"])
    assert path.read_text(encoding="utf-8") == "# one\na,b\n0.333333,x\n2,y\n"


def test_a_frame_carries_each_capsules_two_ends(short_with_frames):
    """At the release a standing limb's capsule is drawn from end to end: its two ends are the
    segment's length less its two radii apart (pulled in by its radius at each end), a trunk
    part's its length; the head, a sphere, has both ends at its centre. (The feet point along
    y, where the 3-D body faces, so their (x, z) ends nearly meet; they are left out.)"""
    tab = grid.frames_table(short_with_frames)
    t0 = tab[tab.t == 0].set_index("geom")
    for seg in pedestrian(SHORT[1]).segments:
        if seg.name.startswith("foot"):
            continue
        row = t0.loc[seg.name]
        gap = math.hypot(row.x1 - row.x0, row.z1 - row.z0)
        length = math.dist(seg.top, seg.bottom)
        if seg.name == "head":
            assert gap == 0 and row.r == pytest.approx(seg.radius)
        elif not seg.name.startswith(("foot", "lower_trunk", "middle_trunk", "upper_trunk")):
            assert gap == pytest.approx(length - 2 * seg.radius, abs=2e-3), seg.name
        else:
            assert gap == pytest.approx(length, abs=2e-3), seg.name


@pytest.mark.parametrize("name", ["SUV", "average", "OneBox", "low-sedan"])
def test_a_front_is_built_from_its_row_of_fronts_csv_and_its_preset(name):
    """Each part of a front from its fronts.csv columns: the bumper face at bumper_lead_m from
    bumper_bottom_m to bumper_top_m, a leading-edge plate up to the BLE only where the BLE is
    above the bumper, the bonnet from the BLE along bonnet_angle_deg (from vertical), then the
    windscreen; each with its k, c, crush. Mass, BLE height, bonnet angle and braking: the
    row's own value ("assumed (fronts.csv)") else the preset's ("data/vehicles.csv PRESET")."""
    from pedthrow.data import vehicle

    fr, row = front(name), _row(name)
    preset = vehicle(row["preset"])
    assert (fr.name, fr.preset) == (name, row["preset"])
    for attr, key in (
        ("mass", "mass_kg"),
        ("ble_height", "ble_height_m"),
        ("decel_g", "decel_g"),
    ):
        own = row[key]
        want = float(own) if own != "" else float(preset.get(key))
        assert getattr(fr, attr) == pytest.approx(want), key
    for key in ("mass_kg", "ble_height_m", "bonnet_angle_deg", "decel_g"):
        if row[key] == "":
            want = f"data/vehicles.csv {row['preset']}"
        else:
            want = row["decel_source"] if key == "decel_g" else "assumed (fronts.csv)"
        assert fr.sources[key] == want, key
    angle = row["bonnet_angle_deg"]
    gamma = math.radians(float(angle) if angle != "" else float(preset.get("bonnet_angle_deg")))
    assert fr.bonnet_angle == pytest.approx(gamma)
    lead, bottom, top = (
        float(row[k]) for k in ("bumper_lead_m", "bumper_bottom_m", "bumper_top_m")
    )
    b, length = fr.ble_height, float(row["bonnet_length_m"])
    end = (-math.sin(gamma) * length, b + math.cos(gamma) * length)
    w, ws = math.radians(float(row["windscreen_angle_deg"])), float(row["windscreen_length_m"])
    plates = [("bumper", (lead, bottom), (lead, top))]
    if b > top + 1e-9:
        plates.append(("edge", (lead, top), (0.0, b)))
    plates += [
        ("bonnet", (0.0, b), end),
        ("windscreen", end, (end[0] - math.sin(w) * ws, end[1] + math.cos(w) * ws)),
    ]
    assert [p.name for p in fr.parts] == [n for n, _, _ in plates]
    for part, (pname, start, stop) in zip(fr.parts, plates, strict=True):
        assert part.start == pytest.approx(start) and part.end == pytest.approx(stop), pname
        kcc = tuple(float(row[f"{pname}_{x}"]) for x in ("k", "c", "crush_m"))
        assert (part.k, part.c, part.crush) == kcc, pname


def test_wad_of_a_point_beyond_the_profile_is_that_of_its_nearest_end():
    """A point beyond the windscreen's top (on its line, half its length further) has the WAD
    of the windscreen's top, the whole profile's length; one below the ground ahead of the
    bumper face has the WAD of the tape's start, 0."""
    fr = front("SUV")
    pts = profile(fr)
    total = float(np.hypot(*np.diff(pts, axis=0).T).sum())
    ws = fr.parts[-1]
    beyond = np.add(ws.end, 0.5 * np.subtract(ws.end, ws.start))
    assert wrap_around_distance(fr, *beyond) == pytest.approx(total, abs=1e-12)
    assert wrap_around_distance(fr, pts[0][0] + 0.3, -0.2) == 0.0


def test_standing_cg_height_is_the_run_tables_cg_height():
    """standing_cg_height (public) is the built pedestrian's cg height before any settle: the
    cg_height_m every committed run of that pedestrian carries (6 digits), within 1 mm of the
    cited cg height where pedestrians.csv gives one."""
    from pedthrow.multibody.anthropometry import pedestrian_names, standing_cg_height

    runs = pd.read_csv(GENERATED / "open_multibody.csv", comment="#")
    for name in pedestrian_names():
        h = standing_cg_height(name)
        assert h == pedestrian(name).cg[2]
        assert set(runs.cg_height_m[runs.pedestrian == name]) == {float(f"{h:.6g}")}
        target = pedestrian(name).target_cg_height
        assert np.isnan(target) or abs(h - target) < 1e-3


def test_a_front_with_neither_its_own_nor_a_preset_value_is_refused_by_name(monkeypatch):
    """A fronts.csv row that leaves the mass to a preset without one (compact has no mass_kg in
    data/vehicles.csv) is refused with the front, the value and the preset named; given its
    own mass, the next missing value is named."""
    from pedthrow.multibody import fronts

    row = {**_row("SUV"), "name": "x", "preset": "compact"}
    monkeypatch.setattr(fronts, "_table", lambda: {"x": row})
    build = fronts.front.__wrapped__  # not the cached front()
    with pytest.raises(ValueError) as err:
        build("x")
    assert str(err.value) == "front 'x': no mass_kg in fronts.csv nor in preset compact"
    row["mass_kg"] = "1200"
    with pytest.raises(ValueError, match="^front 'x': no ble_height_m in fronts.csv nor in"):
        build("x")


def test_settings_digest_names_the_committed_rows_settings():
    """settings_digest(step, variation) is the 12-hex digest the committed sensitivity rows
    carry: the step and the variation (in any key order) name the settings; no variation is
    the same as an empty one, and another step another digest."""
    from pedthrow.multibody.run import settings_digest

    sens = pd.read_csv(GENERATED / "open_multibody_sensitivity.csv", comment="#")
    digest = dict(zip(sens.run_id, sens.settings_digest, strict=True))
    side_on = {"model": "3d", "side": "left"}
    base = "open-SUV-male50-40kmh"
    assert settings_digest(2e-4, side_on) == digest[f"{base}-k1-ground0.6"]
    assert (
        settings_digest(1e-4, {"stiffness_scale": 0.5, **side_on})
        == digest[f"{base}-k0.5-ground0.6"]
    )
    ground = settings_digest(2e-4, {**side_on, "ground_friction": 0.4})
    assert ground == settings_digest(2e-4, {"ground_friction": 0.4, **side_on})
    assert ground == digest[f"{base}-k1-ground0.4"]
    assert settings_digest(2e-4) == settings_digest(2e-4, {}) != settings_digest(1e-4)
    assert len(settings_digest()) == 12 and int(settings_digest(), 16) >= 0
