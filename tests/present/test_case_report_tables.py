"""The case report's every table read back: values, units, row order, and the sample each
figure is drawn from (issue 17 item 4, issue 18 item 8).

Each expected value is computed here from the Reconstruction and the Bounds the report was
given (degrees by ``math.degrees``, the median sample by its own argmin), so a report that
shows radians labelled as degrees, swaps the 5th and 95th percentile rows, or draws its
"median" trajectory from another sample fails.
"""

from __future__ import annotations

import dataclasses
import io
import logging
import math
import re
import tomllib

import lxml.html
import numpy as np
import pypdf
import pytest

from pedthrow.analysis.reconstruct import KMH, SPEED_LIMIT, sensitivity
from pedthrow.cli import build_parser
from pedthrow.cli.report import speed_argv
from pedthrow.cli.speed import analyse
from pedthrow.paths import ROOT
from pedthrow.present import casereport

A4 = (595.28, 841.89)  # pt: 210 x 297 mm
SAMPLES = 3000


def _analysis(example: str) -> dict:
    text = (ROOT / "examples" / example).read_text(encoding="utf-8")
    case = tomllib.loads(re.sub(r"samples = \d+", f"samples = {SAMPLES}", text))
    out = analyse(build_parser().parse_args(speed_argv(case, example)))
    out["sensitivity"] = sensitivity(out["result"])
    return out


class Rendered:
    """One report rendered into ``tmp``: its analysis, HTML tree, PDF reader and log."""

    def __init__(self, analysis, tmp, name):
        self.analysis = analysis
        self.r, self.b = analysis["result"], analysis["bounds"]
        self.name = name
        records = []
        handler = logging.Handler(logging.WARNING)
        handler.emit = records.append
        log = logging.getLogger("xhtml2pdf")
        log.addHandler(handler)
        self.figures = []  # each figure as drawn, before it is saved as PNG
        to_png = casereport._png
        mp = pytest.MonkeyPatch()
        mp.setattr(casereport, "_png", lambda fig: self.figures.append(fig) or to_png(fig))
        try:
            self.html_path, self.pdf_path = casereport.write_case_report(
                analysis, tmp, name=name, title=f"test {name}", command=f"pedthrow report {name}"
            )
        finally:
            log.removeHandler(handler)
            mp.undo()
        self.typesetting_warnings = [r.getMessage() for r in records]
        self.html = self.html_path.read_text(encoding="utf-8")
        self.tree = lxml.html.fromstring(self.html)
        self.pdf = pypdf.PdfReader(io.BytesIO(self.pdf_path.read_bytes()))
        self.pdf_text = "\n".join(p.extract_text() for p in self.pdf.pages)

    def table(self, tid: str) -> list[list[str]]:
        """The rows of table ``tid`` (header first), cells as their text."""
        (t,) = self.tree.xpath(f"//table[@id='{tid}']")
        return [
            [" ".join(c.text_content().split()) for c in tr.xpath("./th|./td")]
            for tr in t.xpath(".//tr")
        ]

    def row(self, tid: str, first: str) -> list[str]:
        rows = [r for r in self.table(tid) if r[0] == first]
        assert len(rows) == 1, (tid, first, self.table(tid))
        return rows[0]


def value(cell: str) -> float:
    """A shown number back as a float; ``n/a`` (an inadmissible end) as NaN."""
    return math.nan if cell == "n/a" else float(cell.replace("\u2212", "-"))


@pytest.fixture(scope="module")
def suv(tmp_path_factory):
    """The SUV wrap with a measured launch angle: angles among the bounds' inputs."""
    calls = []
    from pedthrow.model import throw as throw_module

    original = throw_module.throw

    def recording(v_c, *args, **kwargs):
        calls.append(float(v_c))
        return original(v_c, *args, **kwargs)

    analysis = _analysis("suv_male50_table1.toml")
    mp = pytest.MonkeyPatch()
    mp.setattr(throw_module, "throw", recording)
    try:
        rendered = Rendered(analysis, tmp_path_factory.mktemp("s"), "suv")
    finally:
        mp.undo()
    rendered.throw_calls = calls
    return rendered


@pytest.fixture(scope="module")
def child(tmp_path_factory):
    """The OneBox child: a forward projection (Toor–Araszewski applies), γ uncertain."""
    return Rendered(_analysis("onebox_child_appendix_b.toml"), tmp_path_factory.mktemp("c"), "c")


@pytest.fixture(params=["suv", "child"])
def report(request):
    return request.getfixturevalue(request.param)


def test_percentile_rows_are_5th_median_95th_with_their_values(report):
    rows = report.table("t-percentiles")
    assert rows[0] == ["quantity", "impact speed, km/h", "Monte Carlo SE, km/h"]
    assert [r[0] for r in rows[1:]] == ["5th percentile", "median", "95th percentile"]
    p, se = report.r.percentiles, report.r.percentile_se
    for row, q in zip(rows[1:], (5, 50, 95), strict=True):
        assert value(row[1]) == pytest.approx(p[q], abs=0.05)
        assert value(row[2]) == pytest.approx(se[q], abs=0.005)
    speeds = [value(r[1]) for r in rows[1:]]
    assert speeds == sorted(speeds) and speeds[0] < speeds[2]


def test_accepted_share_and_meaning_after_filtering(report):
    r = report.r
    ok = int(r.valid.sum())
    share = report.tree.xpath("//p[@id='accepted-share']")[0].text_content()
    assert f"Accepted samples: {ok} of {r.samples} ({100 * ok / r.samples:.1f} %)" in share
    assert "not a confidence interval" in report.html


def test_bounds_angles_are_degrees_and_speeds_are_min_then_max(suv):
    rows = suv.table("t-bounds")
    assert rows[0] == ["quantity", "unit", "at the minimum", "at the maximum"]
    speed = suv.row("t-bounds", "impact speed")
    assert speed[1] == "km/h"
    assert value(speed[2]) == pytest.approx(suv.b.speed_kmh_min, abs=0.05)
    assert value(speed[3]) == pytest.approx(suv.b.speed_kmh_max, abs=0.05)
    assert value(speed[2]) < value(speed[3])
    theta = suv.row("t-bounds", "launch angle (measured) θ")
    assert theta[1] == "°"
    for cell, rad in (
        (theta[2], suv.b.at_min["launch_angle"]),
        (theta[3], suv.b.at_max["launch_angle"]),
    ):
        assert value(cell) == pytest.approx(math.degrees(rad), abs=0.005)
        assert value(cell) > 5  # 16.5°-18.5°, never 0.29-0.32 rad
    e = suv.row("t-bounds", "restitution (effective) e")
    assert e[1] == ""
    assert value(e[2]) == pytest.approx(suv.b.at_min["restitution"], rel=1e-3)
    assert value(e[3]) == pytest.approx(suv.b.at_max["restitution"], rel=1e-3)
    assert len(rows) == 2 + len(suv.b.at_min)


def test_bounds_status_says_converged_and_inside_the_search_range(suv):
    status = suv.table("t-bounds-status")
    assert status[1] == ["optimiser", "converged", "converged"]
    assert status[3] == ["search range of the speed"] + ["inside the search range"] * 2


def test_a_bound_at_the_search_limit_is_reported_as_such(suv):
    cap = SPEED_LIMIT * KMH
    capped = dict(suv.analysis, bounds=dataclasses.replace(suv.b, speed_kmh_max=cap))
    ctx = casereport.report_context(capped, title="t", command="c")
    limit = ctx["bounds"]["status"]["rows"][2]
    assert limit[1] == "inside the search range"
    assert limit[2].startswith(f"at the search limit ({cap:.1f} km/h)")


def test_inputs_table_shows_angles_in_degrees_with_their_source(report):
    rows = {r[0]: r for r in report.table("t-inputs")[1:]}
    gamma = rows["launch surface angle from the vertical"]
    d = report.r.inputs["impact_angle"]
    assert gamma[1:4:2] == ["γ", "°"]
    numbers = [value(x) for x in re.findall(r"[\d.]+", gamma[2])]
    assert numbers == pytest.approx([math.degrees(x) for x in d.params], abs=0.05)
    assert gamma[4] == report.analysis["sources"]["bonnet_angle"]
    s = rows["throw distance"]
    assert s[3] == "m" and s[4] == "user"
    for name, row in rows.items():
        assert row[4], f"{name} has no source"


def test_inputs_table_lists_every_input_once(report):
    names = [r[0] for r in report.table("t-inputs")[1:]]
    assert len(names) == len(set(names))
    labels = {casereport.labels(report.r.projection)[k][0] for k in report.r.inputs}
    assert labels <= set(names)


def test_trajectory_is_drawn_from_the_accepted_sample_nearest_the_median(suv):
    r = suv.r
    ok = np.flatnonzero(r.valid)
    i = int(ok[np.argmin(np.abs(r.speed_kmh[ok] - np.median(r.speed_kmh[ok])))])
    (fig,) = suv.tree.xpath("//div[@id='fig-trajectory']")
    assert fig.get("data-sample") == str(i)
    assert f"sample {i}, the accepted sample nearest the median" in fig.text_content()
    assert f"({r.speed_kmh[i]:.1f} km/h; median {r.percentiles[50]:.1f} km/h" in " ".join(
        fig.text_content().split()
    )
    # the figure was computed at that sample's speed, not at a percentile's
    assert suv.throw_calls == [pytest.approx(r.speed_kmh[i] / KMH, rel=1e-12)]
    rows = {row[0]: row for row in suv.table("t-median-sample")[1:]}
    e = rows["restitution (effective) e"]
    assert value(e[2]) == pytest.approx(r.draws["restitution"][i], rel=1e-3)
    theta = rows["launch angle (measured) θ"]
    assert theta[1] == "°"
    assert value(theta[2]) == pytest.approx(math.degrees(r.draws["launch_angle"][i]), abs=0.005)


def test_other_figures_say_what_they_are_drawn_from(report):
    figs = {f.get("id"): f for f in report.tree.xpath("//div[@class='figure']")}
    assert list(figs) == ["fig-speed", "fig-sensitivity", "fig-trajectory"]
    assert figs["fig-speed"].get("data-sample") == "accepted"
    assert f"all {int(report.r.valid.sum())} accepted samples" in figs["fig-speed"].text_content()
    assert figs["fig-sensitivity"].get("data-sample") == "sensitivity"


def test_type_one_table_values_and_applicability(report):
    f = report.r.formulas
    rows = report.table("t-type1")
    assert [r[0] for r in rows[1:]] == [
        "Toor–Araszewski (Brach 2016 Eq 8)",
        "Wood et al. (2005), wrap (real accidents)",
        "Wood et al. (2005), forward projection (real accidents)",
        "Searle, minimum to maximum",
        "Searle, as impact speed",
    ]
    toor = rows[1]
    if f["toor_araszewski_kmh"] is None:
        assert toor[2] == "—" and toor[3].startswith("not applicable")
    else:
        assert value(toor[2]) == pytest.approx(f["toor_araszewski_kmh"], abs=0.05)
    # Wood et al. (2005) Table 1 at the median throw: v = C (S - So)^D (wrap), A sqrt(S) + B
    # (forward), m/s, from the published coefficients themselves
    s = f["throw_distance"]
    wrap = {"0.1": (1.9, 2.3, 0.51), "mean": (1.6, 4.0, 0.47), "99.9": (1.2, 5.3, 0.46)}
    fwd = {"0.1": (2.5, -1.2), "mean": (3.7, -1.5), "99.9": (4.6, -1.0)}
    for row, speeds, kind in (
        (rows[2], {k: c * (s - so) ** d * 3.6 for k, (so, c, d) in wrap.items()}, "wrap"),
        (rows[3], {k: (a * s**0.5 + b) * 3.6 for k, (a, b) in fwd.items()}, "forward"),
    ):
        mean, band = row[2].split(" (0.1–99.9 %: ")
        lo, hi = (value(x) for x in band.rstrip(")").split(" to "))
        assert value(mean) == pytest.approx(speeds["mean"], abs=0.05)
        assert (lo, hi) == pytest.approx((speeds["0.1"], speeds["99.9"]), abs=0.05)
        applies = report.r.projection.kind == kind
        assert row[3].endswith("applies to this case" if applies else "does not apply to this case")
    lo, hi = (value(x) for x in rows[4][2].split(" to "))
    assert (lo, hi) == pytest.approx((f["searle_min_kmh"], f["searle_max_kmh"]), abs=0.05)
    assert rows[4][1] == "projection (launch) speed" and lo < hi


def test_forward_case_has_toor_and_searle_as_impact_speed(child):
    assert child.r.projection.kind == "forward"
    toor = child.table("t-type1")[1]
    assert toor[2] != "—"
    imp = child.r.formulas["searle_impact_kmh"]
    lo, hi = (value(x) for x in child.table("t-type1")[5][2].split(" to "))
    assert (lo, hi) == pytest.approx(tuple(imp), abs=0.05)


def test_sensitivity_rows_by_swing_with_their_ends(report):
    sens = report.analysis["sensitivity"]
    rows = report.table("t-sensitivity")[1:]
    assert len(rows) == len(sens)
    swings = [value(r[6]) for r in rows]
    finite = [x for x in swings if math.isfinite(x)]
    assert swings[: len(finite)] == sorted(finite, reverse=True)  # n/a (NaN) last
    for row, s in zip(rows, sens.itertuples(), strict=True):
        assert row[0] == casereport._name(casereport.labels(report.r.projection), s.input)
        k = 180 / math.pi if s.input in ("impact_angle", "launch_angle", "road_grade") else 1
        assert value(row[2]) == pytest.approx(s.low_value * k, rel=1e-3, nan_ok=True)
        assert value(row[3]) == pytest.approx(s.high_value * k, rel=1e-3, nan_ok=True)
        assert value(row[4]) == pytest.approx(s.speed_kmh_at_low, abs=0.05, nan_ok=True)
        assert value(row[5]) == pytest.approx(s.speed_kmh_at_high, abs=0.05, nan_ok=True)
        assert row[1] == ("°" if k != 1 else casereport._unit(s.input))


def test_projection_rules_are_attributed_to_who_made_them(suv, child):
    brach, project, admissible = suv.table("t-projection-rules")[1:]
    assert brach[1].startswith("Brach (2016)") and project[1].startswith("the pedthrow project")
    assert admissible[0].startswith("admissibility μ <= μ_c")
    assert admissible[1].startswith("pedthrow (this project's rule)")
    # SUV: h <= b but the bonnet (γ 76.6°) decides: the project's rule, not Brach's
    assert suv.r.projection.kind == "wrap"
    assert (brach[2], project[2]) == ("overridden by the next rule", "decided the case")
    assert admissible[2] == "not applied (by projection)"  # a wrap: μ is effective
    brach, project, admissible = child.table("t-projection-rules")[1:]
    assert (brach[2], project[2]) == ("decided the case", "did not apply")
    assert admissible[2] == "applied (by projection)"  # forward: μ is a friction


def test_every_warning_shown_once(report):
    items = [
        " ".join(li.text_content().split()) for li in report.tree.xpath("//ol[@id='warnings']/li")
    ]
    expected = list(dict.fromkeys(" ".join(w.split()) for w in report.r.warnings))
    assert items == expected and len(items) == len(set(items))


def test_version_and_inputs_digest(report):
    case = {r[0]: r[1] for r in report.table("t-case")}
    assert case["software"] == f"pedthrow {casereport.__version__}"
    digest = casereport.inputs_digest(report.r)
    assert case["inputs digest (SHA-256)"] == digest and len(digest) == 64


def test_inputs_digest_changes_with_an_input(suv):
    r = suv.r
    other = dataclasses.replace(r, seed=r.seed + 1)
    assert casereport.inputs_digest(other) != casereport.inputs_digest(r)


def test_inputs_digest_of_given_numbers_does_not_change():
    """The digest of one set of resolved inputs is fixed, so that a report made by another
    version from the same numbers shows the same one; every bit of a float counts."""
    from types import SimpleNamespace

    from pedthrow.analysis.reconstruct import normal, uniform

    def digest(mass):
        return casereport.inputs_digest(
            SimpleNamespace(
                inputs={"throw_distance": normal(17.0, 0.5), "impulse_ratio": uniform(0.0, 2.0)},
                fixed_inputs={"vehicle_mass": mass, "gravity": 9.81},
                options={"projection": "wrap", "sliding_rule": False},
                samples=3000,
                seed=1,
            )
        )

    assert digest(1700.0) == "6e2f9a3c13fe7857e4ef2fe2885d4bf3b5105bbee5ed785b62053566646d7ac6"
    assert digest(math.nextafter(1700.0, 2000.0)) != digest(1700.0)


def test_further_relations_are_shown_in_their_own_section(suv):
    r = suv.r
    extra = {"wood_mean_kmh": 39.04, "wood_band_kmh": [24.0, 52.0], "wood_applies": "wrap"}
    analysis = dict(suv.analysis, result=dataclasses.replace(r, formulas={**r.formulas, **extra}))
    ctx = casereport.report_context(analysis, title="t", command="c")
    (wood,) = ctx["further"]
    assert wood["id"] == "t-relation-wood"
    assert wood["rows"] == [
        ["wood mean", "km/h", "39.0"],
        ["wood band", "km/h", "24.0 to 52.0"],
        ["wood applies", "", "wrap"],
    ]
    assert wood["columns"] == ["quantity", "unit", "value"]
    assert wood["widths"] == [45, 12, 43]  # column shares, %
    assert ctx["type1"]["rows"][0][0].startswith("Toor")
    html = casereport.render_html(ctx, [], medium="html")
    assert 'id="s-further"' in html and 'id="t-relation-wood"' in html
    head = html.split('id="t-relation-wood"', 1)[1].split("</thead>", 1)[0]
    assert re.findall(r'<th width="(\d+)%"', head) == ["45", "12", "43"]
    assert casereport.report_context(suv.analysis, title="t", command="c")["further"] == []


def test_pdf_is_a4_and_carries_the_tables(report):
    for page in report.pdf.pages:
        box = page.mediabox
        assert (float(box.width), float(box.height)) == pytest.approx(A4, abs=0.5)
    text = " ".join(report.pdf_text.split())
    n = len(report.pdf.pages)
    assert f"page 1 of {n}" in text and f"page {n} of {n}" in text
    pct = report.table("t-percentiles")
    positions = [text.index(f"{row[0]} {row[1]} {row[2]}") for row in pct[1:]]
    assert positions == sorted(positions)  # 5th, median, 95th in that order on the page
    for row in report.table("t-type1")[1:]:
        assert row[2] in text
    for row in report.table("t-sensitivity")[1:]:
        assert " ".join(row[4:]) in text
    assert "Warnings" in text and "What the model does not cover" in text


def test_pdf_bounds_show_degrees(suv):
    text = " ".join(suv.pdf_text.split())
    theta = suv.row("t-bounds", "launch angle (measured) θ")
    assert f"° {theta[2]} {theta[3]}" in text


def test_pdf_metadata_is_fixed_and_fonts_embedded(suv):
    from reportlab import rl_config

    meta = suv.pdf.metadata
    assert meta["/CreationDate"] == meta["/ModDate"] == _fixed_pdf_date()
    assert rl_config.invariant == 0  # restored after the report
    fonts = set()
    for page in suv.pdf.pages:
        for f in page["/Resources"]["/Font"].values():
            fonts.add(str(f.get_object()["/BaseFont"]))
    assert any("DejaVuSans" in f for f in fonts), fonts
    # reportlab selects its initial font (Helvetica) in every text object; no text may be
    # drawn in it (a glyph the embedded fonts lack would fall back to it)
    for page in suv.pdf.pages:
        names = {
            k
            for k, f in page["/Resources"]["/Font"].items()
            if "Helvetica" in str(f.get_object()["/BaseFont"])
        }
        content = page.get_contents().get_data().decode("latin-1")
        for run in re.split(r"(?=/F[\w+]+ [\d.]+ Tf)", content):
            font = run.split(" ", 1)[0]
            if font in names:
                assert not re.search(r"T[jJ]\b", run), run[:200]


def test_pdf_typesetting_logs_no_warning(report):
    """xhtml2pdf warns of a glyph no embedded font has, an unread font, a CSS rule it drops."""
    assert report.typesetting_warnings == []


def test_rerun_is_byte_identical(suv, tmp_path):
    name = suv.name
    html, pdf = casereport.write_case_report(
        suv.analysis, tmp_path, name=name, title=f"test {name}", command=f"pedthrow report {name}"
    )
    assert html.read_bytes() == suv.html_path.read_bytes()
    assert pdf.read_bytes() == suv.pdf_path.read_bytes()


def test_number_formatting_has_no_signed_zero():
    assert casereport.num(-0.0001, 2) == "0.00"
    assert casereport.num(-1.25, 1) == "\u22121.2"
    assert casereport.sig(-4.7e-17 + 0.0) == "\u22124.7e\u221217"
    assert casereport._shown("restitution", -4.7e-17) == "0"
    assert casereport._shown("launch_angle", 0.3) == "17.19"
    assert casereport.num(float("nan")) == "n/a" and casereport.num(None) == "—"


@pytest.fixture(scope="module")
def adult(tmp_path_factory):
    """The adult wrap with a measured rest gap: most samples rejected, by two reasons."""
    return Rendered(_analysis("adult_wrap_average_vehicle.toml"), tmp_path_factory.mktemp("a"), "a")


def test_rejected_samples_by_reason_with_their_share(adult):
    r = adult.r
    rows = adult.table("t-rejected")
    assert rows[0] == ["reason", "samples", "share of all, %"]
    assert [row[0] for row in rows[1:]] == list(r.reasons)
    for row, n in zip(rows[1:], r.reasons.values(), strict=True):
        assert int(row[1]) == n
        assert value(row[2]) == pytest.approx(100 * n / r.samples, abs=0.05)
    assert sum(int(row[1]) for row in rows[1:]) == r.samples - int(r.valid.sum())


def test_filtered_interval_says_what_it_is_conditional_on(adult, suv):
    rejected = adult.r.samples - int(adult.r.valid.sum())
    text = " ".join(adult.tree.xpath("//body")[0].text_content().split())
    assert f"After filtering: {rejected} of {adult.r.samples} samples" in text
    assert "no longer independent nor distributed as stated" in text
    assert "nothing was filtered" in " ".join(suv.tree.xpath("//body")[0].text_content().split())


def test_accepted_inputs_are_percentiles_of_the_accepted_draws(report):
    r = report.r
    rows = {row[0]: row for row in report.table("t-accepted-inputs")[1:]}
    drawn = [k for k, v in r.draws.items() if np.ndim(v)]
    assert len(rows) == len(drawn)
    for name in drawn:
        row = rows[casereport._name(casereport.labels(r.projection), name)]
        k = 180 / math.pi if name in ("impact_angle", "launch_angle", "road_grade") else 1
        assert row[1] == ("°" if k != 1 else casereport._unit(name))
        expected = np.percentile(np.asarray(r.draws[name])[r.valid], [5, 50, 95]) * k
        got = [value(x) for x in row[3:6]]
        assert got == pytest.approx(expected, rel=1e-3, abs=1e-9)
        assert got == sorted(got)  # 5th, median, 95th


def test_accepted_inputs_columns_name_the_stated_input_and_the_accepted_percentiles(report):
    assert report.table("t-accepted-inputs")[0] == [
        "input",
        "unit",
        "stated",
        "accepted 5th pct",
        "accepted median",
        "accepted 95th pct",
    ]


def test_accepted_inputs_differ_from_the_stated_ones_after_filtering(adult):
    """μ ≤ μ_c and the rest gap keep only part of μ's stated range 0 to 2 (stated 5th
    percentile 0.1, median 1): the table shows the accepted samples' own percentiles."""
    row = adult.row("t-accepted-inputs", "impulse ratio (effective) μ")
    assert row[2] == "uniform 0 to 2"
    r = adult.r
    mu = r.draws["impulse_ratio"][r.valid]
    assert value(row[3]) == pytest.approx(np.percentile(mu, 5), rel=1e-3)
    assert value(row[4]) == pytest.approx(np.median(mu), rel=1e-3)
    assert value(row[3]) > 0.5 and value(row[4]) > 1.2  # far from the stated 0.1 and 1


def test_e_and_mu_are_labelled_effective_only_in_a_wrap(suv, child):
    wrap = {row[0] for row in suv.table("t-inputs")[1:]}
    forward = {row[0] for row in child.table("t-inputs")[1:]}
    assert "restitution (effective)" in wrap and "restitution" not in wrap
    assert "restitution" in forward and "restitution (effective)" not in forward
    assert "impulse ratio" in forward
    assert "friction" not in " ".join(r[0] for r in suv.table("t-inputs"))


def test_searle_note_says_whether_it_used_percentiles_or_range_ends(suv, child):
    r = suv.r
    fr = r.formulas["searle_friction"]
    note = suv.tree.xpath("//table[@id='t-type1']/following-sibling::p[1]")[0].text_content()
    d = r.inputs["ground_drag"]
    if fr == pytest.approx([d.quantile(0.05, "ground_drag"), d.quantile(0.95, "ground_drag")]):
        assert "the 5th and 95th percentiles of its stated distribution" in note
    else:
        assert fr == pytest.approx(list(r.inputs["ground_drag"].box("ground_drag")))
        assert "(the ends of its range)" in note
    assert "launch height 0.959 to 0.959 m (fixed)" in " ".join(note.split())
    ctx = casereport.report_context(
        dict(
            child.analysis,
            result=dataclasses.replace(
                child.r,
                formulas={**child.r.formulas, "searle_friction": [0.4, 0.75]},
            ),
        ),
        title="t",
        command="c",
    )
    assert "0.400 to 0.750 (the ends of its range)" in ctx["type1"]["notes"][0]


def test_named_priors_are_shown_with_their_source_when_the_analysis_has_them(suv):
    assert "priors" not in {r[0] for r in suv.table("t-case")}
    given = {"name": "calibrated-wrap", "source": "data file X (Wood et al. 2005)"}
    ctx = casereport.report_context(dict(suv.analysis, priors=given), title="t", command="c")
    tree = lxml.html.fromstring(casereport.render_html(ctx, [], medium="html"))
    rows = {
        " ".join(tr.xpath("./th")[0].text_content().split()): tr.xpath("./td")[0].text_content()
        for tr in tree.xpath("//table[@id='t-case']//tr")
    }
    assert rows["priors"] == "name: calibrated-wrap; source: data file X (Wood et al. 2005)"


def test_searle_minimum_is_called_a_lower_bound_only_in_a_wrap(suv, child):
    def sentence(rendered):
        p = rendered.tree.xpath("//table[@id='t-type1']/following-sibling::p[2]")[0]
        return " ".join(p.text_content().split())

    assert sentence(suv).startswith("In a wrap") and "conservative lower bound" in sentence(suv)
    assert sentence(child).startswith("In a forward projection")
    assert "is not a lower bound on the impact speed" in sentence(child)


def test_report_does_not_ask_for_a_launch_angle_that_was_given(suv):
    assert "launch_angle" in suv.r.inputs and suv.r.inputs["launch_angle"].uncertain
    for w in suv.r.warnings:
        assert "--launch-angle" not in w and "compare with a measured" not in w, w


def _fixed_pdf_date():
    """The PDF's fixed date: SOURCE_DATE_EPOCH where it is set (make sets 0), else reportlab's
    invariant date, 2000-01-01; either way the same on every rerun."""
    import os
    import time

    epoch = os.environ.get("SOURCE_DATE_EPOCH")
    if epoch is None:
        return "D:20000101000000+00'00'"
    return time.strftime("D:%Y%m%d%H%M%S+00'00'", time.gmtime(int(epoch)))


# --- every table's header, alignment and column widths; scene rows; ridges; figure sizes -----

TABLE_LAYOUT = {
    # id: (header, right-aligned columns, column widths %)
    "t-inputs": (
        ["input", "symbol", "value or distribution", "unit", "source"],
        (),
        (27, 8, 22, 7, 36),
    ),
    "t-projection-rules": (["rule", "made by", "in this case"], (), (48, 30, 22)),
    "t-percentiles": (
        ["quantity", "impact speed, km/h", "Monte Carlo SE, km/h"],
        (1, 2),
        (40, 30, 30),
    ),
    "t-accepted-inputs": (
        ["input", "unit", "stated", "accepted 5th pct", "accepted median", "accepted 95th pct"],
        (3, 4, 5),
        (28, 7, 26, 13, 13, 13),
    ),
    "t-bounds": (
        ["quantity", "unit", "at the minimum", "at the maximum"],
        (2, 3),
        (40, 12, 24, 24),
    ),
    "t-bounds-status": (["status", "minimum", "maximum"], (), (30, 35, 35)),
    "t-type1": (["relation", "speed of", "km/h", "applies to"], (2,), (22, 17, 14, 47)),
    "t-sensitivity": (
        [
            "input",
            "unit",
            "5th pct value",
            "95th pct value",
            "speed at 5th, km/h",
            "speed at 95th, km/h",
            "swing, km/h",
        ],
        (2, 3, 4, 5, 6),
        (26, 7, 12, 12, 15, 15, 13),
    ),
    "t-median-sample": (["input", "unit", "value"], (2,), (60, 15, 25)),
    "t-rejected": (["reason", "samples", "share of all, %"], (1, 2), (64, 16, 20)),
}


def _tables(ctx):
    """Every table of a report context, by id."""
    out = {}

    def walk(x):
        if isinstance(x, dict):
            if "columns" in x and "id" in x:
                out[x["id"]] = x
            else:
                for v in x.values():
                    walk(v)
        elif isinstance(x, list):
            for v in x:
                walk(v)

    walk(ctx)
    return out


def test_every_table_has_its_header_alignment_and_column_widths(suv, adult):
    tables = _tables(casereport.report_context(suv.analysis, title="t", command="c"))
    tables |= {
        "t-rejected": casereport.report_context(adult.analysis, title="t", command="c")["mc"][
            "rejected"
        ]
    }
    assert set(tables) == set(TABLE_LAYOUT)
    for tid, (header, numeric, widths) in TABLE_LAYOUT.items():
        t = tables[tid]
        assert t["columns"] == header, tid
        assert t["numeric"] == [k in numeric for k in range(len(header))], tid
        assert t["widths"] == list(widths) and sum(widths) == 100, tid
        assert all(len(row) == len(header) for row in t["rows"]), tid
    # what the HTML shows: the header row, right-aligned cells and widths as given
    (t,) = suv.tree.xpath("//table[@id='t-accepted-inputs']")
    assert [" ".join(th.text_content().split()) for th in t.xpath(".//tr[1]/th")] == TABLE_LAYOUT[
        "t-accepted-inputs"
    ][0]


def test_the_tables_notes_say_how_to_read_them(suv):
    ctx = casereport.report_context(suv.analysis, title="t", command="c")
    tables = _tables(ctx)
    assert tables["t-inputs"]["notes"] == [
        "Angles are shown in degrees (the model works in radians); ranges are the "
        "reconstructionist's statement of how closely the model's parameters match this "
        "accident (Brach 2016)."
    ]
    assert tables["t-percentiles"]["notes"] == [
        "Standard errors by the order-statistic method (half the spread between the order "
        "statistics one binomial sd of the rank either side of the percentile)."
    ]
    assert tables["t-sensitivity"]["notes"] == [
        "Each input at the 5th and 95th percentile of the accepted samples, the others at "
        "their medians, largest swing first; n/a where that end is inadmissible."
    ]
    assert tables["t-type1"]["notes"][0] == (
        "Searle with f_p 0.426 to 0.544 (the 5th and 95th percentiles of its stated "
        "distribution, not the ends of its range) and launch height 0.959 to 0.959 m (fixed) "
        "over 11.29 m from the launch point; the formulas are for a level road."
    )
    for tid in ("t-projection-rules", "t-accepted-inputs", "t-bounds", "t-median-sample"):
        assert tables[tid]["notes"] == [], tid


def test_measured_vehicle_travel_and_rest_gap_are_listed_below_the_inputs(suv):
    r = suv.r
    options = {
        **r.options,
        "vehicle_travel": 30.0,
        "vehicle_travel_tolerance": 1.25,
        "rest_gap": 2.5,
        "rest_gap_tolerance": 0.5,
    }
    analysis = dict(suv.analysis, result=dataclasses.replace(r, options=options))
    inputs = casereport.report_context(analysis, title="t", command="c")["inputs"]
    assert inputs["rows"][-2:] == [
        ["measured vehicle travel to rest", "", "30", "m", "user; samples kept within ± 1.25 m"],
        [
            "measured rest gap (vehicle minus pedestrian rest)",
            "d",
            "2.5",
            "m",
            "user; samples kept within ± 0.5 m",
        ],
    ]
    assert inputs["notes"][-1] == "The scene measurements below the inputs filter the samples."
    plain = casereport.report_context(suv.analysis, title="t", command="c")["inputs"]
    assert len(plain["notes"]) == 1
    assert len(inputs["rows"]) == len(plain["rows"]) + 2
    one = dict(options, rest_gap=None)
    analysis = dict(suv.analysis, result=dataclasses.replace(r, options=one))
    rows = casereport.report_context(analysis, title="t", command="c")["inputs"]["rows"]
    assert rows[-1][0] == "measured vehicle travel to rest" and len(rows) == len(plain["rows"]) + 1


def test_inputs_a_bound_does_not_fix_are_shown_as_a_ridge_and_named_in_its_note(suv):
    b = dataclasses.replace(
        suv.b, not_unique=(("restitution", "impulse_ratio"), ("impulse_ratio",))
    )
    bounds = casereport.report_context(dict(suv.analysis, bounds=b), title="t", command="c")[
        "bounds"
    ]
    assert bounds["ridge_note"] == (
        "“not unique (ridge)”: the bound does not fix impulse ratio (effective) μ and "
        "restitution (effective) e: optimiser runs from different starts reached the same "
        "speed with them at different values (for example where the throw depends only on "
        "γ − atan μ), so no single value is the input at that bound."
    )
    rows = {row[0]: row for row in bounds["table"]["rows"]}
    assert rows["impulse ratio (effective) μ"][2:] == ["not unique (ridge)"] * 2
    e = rows["restitution (effective) e"]
    assert e[2] == "not unique (ridge)" and e[3] == casereport._shown(
        "restitution", b.at_max["restitution"]
    )
    plain = casereport.report_context(suv.analysis, title="t", command="c")["bounds"]
    assert plain["ridge_note"] == ""
    assert plain["meaning"][0].isupper()


def test_searle_note_names_sample_percentiles_or_the_values_used(suv):
    r = suv.r
    draws = np.asarray(r.draws["ground_drag"])

    def note(friction):
        formulas = {**r.formulas, "searle_friction": friction}
        analysis = dict(suv.analysis, result=dataclasses.replace(r, formulas=formulas))
        return casereport.report_context(analysis, title="t", command="c")["type1"]["notes"][0]

    assert "(its 5th and 95th percentile over the samples, not the ends of its range)" in note(
        list(np.percentile(draws, [5, 95]))
    )
    assert "f_p 0.430 to 0.540 (the values the analysis used) and" in note([0.43, 0.54])
    assert "f_p 0.420 to 0.550 (the ends of its range)" in note([0.42, 0.55])


def test_sensitivity_cells_are_shown_to_their_stated_precision(report):
    rows = casereport.report_context(report.analysis, title="t", command="c")["sensitivity"]["rows"]
    for row, s in zip(rows, report.analysis["sensitivity"].itertuples(), strict=True):
        k = 180 / math.pi if s.input in ("impact_angle", "launch_angle", "road_grade") else 1
        assert row[2:] == [
            casereport.sig(s.low_value * k),
            casereport.sig(s.high_value * k),
            casereport.num(s.speed_kmh_at_low, 1),
            casereport.num(s.speed_kmh_at_high, 1),
            casereport.num(s.swing_kmh, 1),
        ]
        assert all(re.fullmatch(r"n/a|−?\d+\.\d", c) for c in row[4:]), row


def _png_inches(fig_div):
    """The embedded PNG's width and height in inches at its 150 dpi."""
    import base64
    import struct

    src = fig_div.xpath(".//img")[0].get("src")
    png = base64.b64decode(src.split(",", 1)[1])
    width, height = struct.unpack(">II", png[16:24])
    return width / 150, height / 150


def test_figures_are_sized_for_the_page_the_tornado_by_its_number_of_inputs(report):
    figs = {f.get("id"): f for f in report.tree.xpath("//div[@class='figure']")}
    n = len(report.analysis["sensitivity"])
    w, h = _png_inches(figs["fig-sensitivity"])
    assert abs(h - (0.9 + 0.4 * n)) < 0.4 and 5.5 < w < 7.0
    w, h = _png_inches(figs["fig-speed"])
    assert 5.5 < w < 7.0 and 2.9 < h < 3.6
    w, h = _png_inches(figs["fig-trajectory"])
    assert 6.5 < w < 8.2 and 2.9 < h < 3.6


def test_figure_captions_in_full(suv):
    def caption(fid):
        (div,) = suv.tree.xpath(f"//div[@id='{fid}']")
        return " ".join(div.xpath(".//p[@class='caption']")[0].text_content().split())

    ok = int(suv.r.valid.sum())
    assert caption("fig-speed") == (
        "Figure. Impact speed of the accepted samples, with the 5th–95th percentile band, the "
        "median, the bounds and the Type I formulas that apply as impact speeds. The band is "
        f"input-propagated, not a confidence interval. Drawn from all {ok} accepted samples."
    )
    from pedthrow.analysis.reconstruct import speed_at_medians

    centre = speed_at_medians(suv.r)
    assert caption("fig-sensitivity") == (
        "Figure. Sensitivity: the speed with each input at its 5th and 95th percentile, the "
        "others at their medians (the sensitivity table); the bars start from the speed with "
        f"every input at its median, {centre:.1f} km/h (the line). Drawn from the sensitivity "
        "table (one input at a time about the median)."
    )
    i = casereport.median_sample(suv.r)
    assert caption("fig-trajectory").endswith(
        "the pedestrian's cg path with the vehicle's rest position, and both against time. "
        f"Drawn from sample {i}, the accepted sample nearest the median."
    )
    (img,) = suv.tree.xpath("//div[@id='fig-speed']//img")
    assert img.get("alt").startswith("Impact speed of the accepted samples")


def test_the_suv_inputs_table_in_full(suv):
    preset, male = "preset SUV (text, Appendix A)", "preset male50 (text, Appendix A)"
    assert suv.table("t-inputs") == [
        ["input", "symbol", "value or distribution", "unit", "source"],
        ["throw distance", "s_p", "12.4", "m", "user"],
        ["vehicle mass", "m_c", "1700", "kg", preset],
        ["pedestrian mass", "m_p", "75.7", "kg", male],
        ["launch surface angle from the vertical", "γ", "76.6", "°", preset],
        ["restitution (effective)", "e", "uniform 0.9 to 1", "", "user"],
        ["ground drag", "f_p", "uniform 0.42 to 0.55", "", "user"],
        ["pedestrian cg (launch) height", "h", "0.959", "m", male],
        ["vehicle deceleration after contact", "a_2", "0.8", "g", preset],
        ["vehicle travel during contact", "x_L", "1.11", "m", preset],
        ["vehicle travel before braking", "s_1", "0", "m", preset],
        ["road grade", "φ", "0", "°", "default (0, level)"],
        ["launch angle (measured)", "θ", "uniform 16.5 to 18.5", "°", "user"],
        [
            "impulse ratio (effective)",
            "μ",
            "per sample",
            "",
            "from the launch angle: μ = tan(γ - θ)",
        ],
        ["bonnet leading-edge height", "b", "0.965", "m", preset],
        ["gravity", "g", "9.81", "m/s²", "default (9.81 m/s²)"],
        [
            "vehicle deceleration during contact",
            "a_1",
            "= a_2",
            "g",
            "default (equal to the vehicle deceleration a_2)",
        ],
    ]


def test_an_unneeded_deceleration_and_a_missing_bonnet_edge_are_said_to_be_so(suv):
    r = suv.r
    analysis = dict(
        suv.analysis,
        omit=("vehicle_decel",),
        result=dataclasses.replace(r, options={**r.options, "bonnet_edge_height": None}),
    )
    rows = {
        row[0]: row
        for row in casereport.report_context(analysis, title="t", command="c")["inputs"]["rows"]
    }
    assert rows["vehicle deceleration after contact"] == [
        "vehicle deceleration after contact",
        "a_2",
        "not given",
        "g",
        "not needed: x_L = 0 and no vehicle travel or rest gap",
    ]
    assert rows["bonnet leading-edge height"][2:4] == ["not given", "m"]


def test_the_launch_angles_and_the_accepted_share_are_stated(suv, child):
    for rendered in (suv, child):
        mc = casereport.report_context(rendered.analysis, title="t", command="c")["mc"]
        theta = rendered.r.launch_angle_percentiles_deg()
        assert mc["launch_angle"] == (
            f"Launch angle of the accepted samples: {casereport.num(theta[0])}° to "
            f"{casereport.num(theta[100])}° (5th to 95th percentile {casereport.num(theta[5])}° "
            f"to {casereport.num(theta[95])}°)."
        )
        ok = int(rendered.r.valid.sum())
        assert (mc["samples"], mc["accepted"]) == (rendered.r.samples, ok)
        assert mc["accepted_share"] == casereport.num(100 * ok / rendered.r.samples, 1)
        assert mc["meaning"][0].startswith("Meaning: input-propagated 5th to 95th percentiles")
    mc = casereport.report_context(child.analysis, title="t", command="c")["mc"]
    assert mc["meaning"][1].startswith(
        "After filtering: 1017 of 3000 samples (33.9 %) were rejected"
    )
    assert mc["accepted_share"] == "66.1"
    assert casereport.report_context(suv.analysis, title="t", command="c")["mc"]["rejected"] is None


def _vertical_lines(ax):
    """The vertical lines of ``ax`` as (x, colour, style, width)."""
    return [
        (float(ln.get_xdata()[0]), ln.get_color(), ln.get_linestyle(), ln.get_linewidth())
        for ln in ax.lines
        if len(ln.get_xdata()) == 2 and ln.get_xdata()[0] == ln.get_xdata()[1]
    ]


def test_the_speed_figure_draws_the_samples_band_median_bounds_and_formulas_as_labelled(suv, child):
    for rendered in (suv, child):
        r, b, f = rendered.r, rendered.b, rendered.r.formulas
        p = r.percentiles
        (ax,) = rendered.figures[0].axes
        assert tuple(rendered.figures[0].get_size_inches()) == (6.7, 3.4)
        assert (ax.get_xlabel(), ax.get_ylabel()) == ("impact speed, km/h", "samples")
        *bars, band = ax.patches
        assert len(bars) == 80 and sum(bar.get_height() for bar in bars) == r.valid.sum()
        assert min(bar.get_x() for bar in bars) == pytest.approx(r.speed_kmh[r.valid].min())
        assert (band.get_x(), band.get_x() + band.get_width()) == pytest.approx((p[5], p[95]))
        expected = [(p[50], "C0", "-", 2.0), (b.speed_kmh_min, "k", "-", 1.2)]
        expected += [(b.speed_kmh_max, "k", "-", 1.2)]
        if f["toor_araszewski_kmh"] is not None:
            expected.append((f["toor_araszewski_kmh"], "C2", "--", 1.6))
        for v in f["searle_impact_kmh"] or ():
            expected.append((v, "C3", ":", 1.6))
        assert _vertical_lines(ax) == expected
        legend = ax.get_legend()
        assert [t.get_text() for t in legend.get_texts()] == [
            "accepted samples",
            "5th–95th percentile",
            f"median {casereport.num(p[50], 1)} km/h",
            f"bounds {casereport.num(b.speed_kmh_min, 1)}–"
            f"{casereport.num(b.speed_kmh_max, 1)} km/h",
            *(["Toor–Araszewski"] if f["toor_araszewski_kmh"] is not None else []),
            *(["Searle as impact speed"] if f["searle_impact_kmh"] is not None else []),
        ]
        assert legend._loc == 1 and legend.get_texts()[0].get_fontsize() == 7
    assert child.r.formulas["toor_araszewski_kmh"] is not None  # both kinds drawn above


def test_the_sensitivity_figure_is_a_tornado_about_the_all_medians_speed_by_input(suv):
    from matplotlib.colors import to_rgba

    sens = suv.analysis["sensitivity"]
    fig = suv.figures[1]
    (ax,) = fig.axes
    assert tuple(fig.get_size_inches()) == pytest.approx((6.7, 0.9 + 0.4 * len(sens)))
    assert ax.get_xlabel() == "impact speed, km/h (orange: input at its 5th pct, blue: at its 95th)"
    assert ax.get_ylabel() == "input"
    from pedthrow.analysis.reconstruct import speed_at_medians

    # the bars swing about the speed with every input at its median (each bar moves one input
    # from there), not about the samples' median, which differs (the model is not linear)
    mid = speed_at_medians(suv.r)
    assert mid != pytest.approx(suv.r.percentiles[50], abs=1e-3)
    assert _vertical_lines(ax) == [(mid, "k", "-", 0.8)]
    assert ax.yaxis_inverted()
    labels = [t.get_text() for t in ax.get_yticklabels()]
    assert labels == [casereport._LABEL.get(k, (k, ""))[1] or k for k in sens.input]
    bars = iter(ax.patches)
    for k, s in enumerate(sens.itertuples()):
        for v, colour in ((s.speed_kmh_at_low, "C1"), (s.speed_kmh_at_high, "C0")):
            if not np.isfinite(v):
                continue
            bar = next(bars)
            assert (bar.get_x(), bar.get_width()) == pytest.approx((mid, v - mid))
            assert bar.get_y() + bar.get_height() / 2 == pytest.approx(k)
            assert bar.get_facecolor() == pytest.approx(to_rgba(colour, 0.8))
    assert next(bars, None) is None


def test_the_trajectory_figure_is_the_case_drawn_for_the_median_sample(suv):
    fig = suv.figures[2]
    ax_path, ax_time = fig.axes
    assert tuple(fig.get_size_inches()) == (8.0, 3.3)
    assert ax_path.get_title() == (
        f"$s_p$ = {suv.r.formulas['throw_distance']:.2f} m, d = "
        + ax_path.get_title().split("d = ")[1]
    )
    assert (
        ax_path.get_legend()._loc == 0 and ax_path.get_legend().get_texts()[0].get_fontsize() == 7
    )
    assert [ln.get_label() for ln in ax_time.lines] == ["pedestrian", "vehicle front"]
