"""Where `pedthrow report` writes without --out: the current folder's build/case-reports/,
wherever it is run from (not the checkout's root, not the package's location), and it says
so with the path as a user typing from that folder would write it."""

from pedthrow.cli import main
from pedthrow.paths import ROOT

CASE = (ROOT / "examples" / "onebox_child_appendix_b.toml").read_text(encoding="utf-8")


def test_report_writes_into_the_current_folder(tmp_path, monkeypatch, capsys):
    case = tmp_path / "child.toml"
    case.write_text(CASE.replace("samples = 100000", "samples = 2000"), encoding="utf-8")
    monkeypatch.chdir(tmp_path)
    before = sorted(p.relative_to(ROOT) for p in (ROOT / "build").rglob("child.*"))
    assert main(["report", "child.toml"]) == 0
    out = capsys.readouterr().out.splitlines()
    assert out == ["wrote build/case-reports/child.html", "wrote build/case-reports/child.pdf"]
    assert (tmp_path / "build/case-reports/child.html").stat().st_size > 0
    assert (tmp_path / "build/case-reports/child.pdf").read_bytes().startswith(b"%PDF")
    after = sorted(p.relative_to(ROOT) for p in (ROOT / "build").rglob("child.*"))
    assert after == before  # nothing written into the checkout
    html = (tmp_path / "build/case-reports/child.html").read_text(encoding="utf-8")
    title = "OneBox and 6-year-old child (Brach 2016, Appendix B): 18.76 m throw"
    assert f"<title>{title}</title>" in html and f"<h1>{title}</h1>" in html
    assert "<code>pedthrow report child.toml</code>" in html  # the command that reproduces it


def test_report_hands_on_the_folder_name_title_command_and_digest(tmp_path, monkeypatch, capsys):
    """A case file without a title is titled by its file name's stem; --out is the folder
    written into and part of the command shown."""
    import hashlib
    from pathlib import Path

    import pedthrow.present.casereport as casereport

    given = {}

    def recorded(analysis, out, **kw):
        given.update(kw, out=out, analysis=analysis)
        return Path(out) / "a.html", Path(out) / "a.pdf"

    monkeypatch.setattr(casereport, "write_case_report", recorded)
    text = CASE.replace("samples = 100000", "samples = 2000").split("\n")
    text = "\n".join(line for line in text if not line.startswith("title"))
    (tmp_path / "untitled.toml").write_text(text, encoding="utf-8")
    monkeypatch.chdir(tmp_path)
    assert main(["report", "untitled.toml", "--out", "reports"]) == 0
    assert capsys.readouterr().out == "wrote reports/a.html\nwrote reports/a.pdf\n"
    assert given["out"] == Path("reports")
    assert (given["name"], given["title"]) == ("untitled", "untitled")
    assert given["command"] == "pedthrow report untitled.toml --out reports"
    digest = hashlib.sha256((tmp_path / "untitled.toml").read_bytes()).hexdigest()
    assert given["case_sha256"] == digest
    assert given["analysis"]["result"].valid.any()


def test_report_of_a_case_without_any_solution_is_refused_before_writing(tmp_path, capsys):
    case = tmp_path / "short.toml"
    case.write_text(
        'title = "shorter than x_L"\n[speed]\nsheet = "A"\nthrow-distance = 0.5\nsamples = 300\n',
        encoding="utf-8",
    )
    assert main(["report", str(case), "--out", str(tmp_path / "out")]) == 2
    out, err = capsys.readouterr()
    assert out == ""
    assert err == f"pedthrow: error: {case}: no sample has an admissible solution\n"
    assert not (tmp_path / "out" / "short.html").exists()
