"""The book (``make docs``), read in a real browser: headless Chromium (Debian's
``chromium``) driven by Playwright, never a downloaded browser.

The book is built once into a temporary folder (``docs/make_book.py --strict``: nothing in
the checkout is written, and a Sphinx warning, such as a broken reference, an unknown
citation or a docstring docutils cannot read, fails the build) and served over HTTP on
127.0.0.1. Every page must load without a
console error or a failed request, show every image (``naturalWidth > 0``), and typeset its
math (MathJax output in place of every formula, no MathJax error); every request that
would leave 127.0.0.1 is recorded, and there must be none (the browser's proxy is a port where
nothing listens, so such a request fails instead of leaving). A few screenshots go
to ``build/screenshots/``. Without ``/usr/bin/chromium`` the test is skipped, with the
reason (``.ci/run`` installs it on CI).
"""

from __future__ import annotations

import functools
import http.server
import os
import socket
import subprocess
import sys
import threading
from pathlib import Path
from urllib.parse import urlsplit

import pytest

from pedthrow.paths import BUILD, ROOT

CHROMIUM = Path(os.environ.get("PEDTHROW_CHROMIUM", "/usr/bin/chromium"))
ARGS = [
    "--no-sandbox",
    "--disable-gpu",
    "--disable-background-networking",
    "--disable-component-update",
    "--disable-sync",
    "--no-first-run",
    "--disable-quic",
]
SHOTS = BUILD / "screenshots"
# Pages worth a look: the cover, a chapter with equations and figures, a guide, the API page
# with Eqs 1-7, the bibliography.
SCREENSHOTS = {
    "index.html": "book_index.png",
    "notebooks/00_impact_mechanics.html": "book_00_primer.png",
    "notebooks/01_single_suv_case.html": "book_01_single_case.png",
    "conventions.html": "book_conventions.png",
    "api/pedthrow.model.impact.html": "book_api_impact.png",
    "references.html": "book_references.png",
}
# Pages that must hold typeset math: a page of each kind that has formulas.
MUST_TYPESET = {
    "index.html",
    "conventions.html",
    "notebooks/00_impact_mechanics.html",
    "notebooks/01_single_suv_case.html",
    "api/pedthrow.model.throw.html",
}

needs_chromium = pytest.mark.skipif(
    not CHROMIUM.exists(),
    reason=f"browser tests skipped: no Chromium at {CHROMIUM} "
    "(apt-get install chromium chromium-driver fonts-dejavu-core; .ci/run does this)",
)


def test_docstrings_hold_no_control_characters():
    """The API reference is read from the docstrings: a control character in one (a form feed
    where ``\\frac`` was meant) breaks its lines and its math."""
    bad = [
        f"{p.relative_to(ROOT)}:{n}"
        for p in sorted((ROOT / "src" / "pedthrow").rglob("*.py"))
        for n, line in enumerate(p.read_text(encoding="utf-8").splitlines(keepends=True), 1)
        if any(ord(c) < 32 and c not in "\t\n\r" for c in line)
    ]
    assert not bad


@pytest.fixture(scope="module")
def book(tmp_path_factory) -> Path:
    """The book built from this checkout into a temporary folder (``PEDTHROW_BOOK=DIR``:
    test a book already built there instead, e.g. ``build/docs`` after ``make docs``)."""
    if os.environ.get("PEDTHROW_BOOK"):
        return Path(os.environ["PEDTHROW_BOOK"]).resolve()
    out = tmp_path_factory.mktemp("book") / "docs"
    done = subprocess.run(
        [sys.executable, str(ROOT / "docs" / "make_book.py"), "--out", str(out), "--strict"],
        capture_output=True,
        text=True,
        timeout=600,
    )
    assert done.returncode == 0, done.stdout + done.stderr
    return out


@pytest.fixture(scope="module")
def server(book):
    """The book over HTTP on 127.0.0.1 (a free port), as a reader's browser would get it."""

    class Quiet(http.server.SimpleHTTPRequestHandler):
        def log_message(self, *args):
            pass

    httpd = http.server.ThreadingHTTPServer(
        ("127.0.0.1", 0), functools.partial(Quiet, directory=str(book))
    )
    thread = threading.Thread(target=httpd.serve_forever, daemon=True)
    thread.start()
    yield f"http://127.0.0.1:{httpd.server_address[1]}"
    httpd.shutdown()
    httpd.server_close()


def _closed_port() -> int:
    """A port of 127.0.0.1 where nothing listens (bound, then released)."""
    with socket.socket() as sock:
        sock.bind(("127.0.0.1", 0))
        return sock.getsockname()[1]


# Every request goes to this proxy, which refuses it, except those to the book's server on
# 127.0.0.1: nothing can leave the machine.
PROXY = {"server": f"http://127.0.0.1:{_closed_port()}", "bypass": "127.0.0.1"}


@pytest.fixture(scope="module")
def browser():
    sync_api = pytest.importorskip("playwright.sync_api", reason="playwright is not installed")
    with sync_api.sync_playwright() as p:
        b = p.chromium.launch(executable_path=str(CHROMIUM), args=ARGS, headless=True, proxy=PROXY)
        yield b
        b.close()


# MathJax 2 signals the end of its start-up typesetting ("End"); a hook registered after
# that fires at once. Errors and fonts it cannot load are collected too.
WATCH_MATHJAX = """
window.__mjErrors = [];
document.addEventListener("DOMContentLoaded", () => {
  if (!document.querySelector('script[src*="MathJax.js"]')) { return; }
  const hook = () => {
    if (!window.MathJax || !MathJax.Hub || !MathJax.Hub.Register) { return setTimeout(hook, 20); }
    const keep = (m) => {
      const text = String(m);
      if (/error|fail|no valid font|can't load|cannot load/i.test(
            text.replace(/noErrors|noUndefined/g, ""))) { window.__mjErrors.push(text); }
    };
    MathJax.Hub.signal.Interest(keep);
    MathJax.Hub.Startup.signal.Interest(keep);
    MathJax.Hub.Register.StartupHook("End", () => { document.body.dataset.mathjax = "done"; });
  };
  hook();
});
"""
# Every formula Sphinx marked up, and how many MathJax replaced by its output (it leaves a
# script of type math/tex behind each typeset formula, and no raw \\( or \\[).
MATH_STATE = """() => {
  const formulas = Array.from(document.querySelectorAll('.math.notranslate'));
  const typeset = formulas.filter(f => f.querySelector('script[type^="math/tex"]'));
  const raw = formulas.filter(f => /\\\\[\\(\\[]/.test(
      Array.from(f.childNodes).filter(n => n.nodeType === 3).map(n => n.data).join('')));
  return {formulas: formulas.length, typeset: typeset.length, raw: raw.length,
          output: document.querySelectorAll('.MathJax, .MathJax_Display').length,
          errors: document.querySelectorAll('.MathJax_Error, merror').length};
}"""
IMAGES = """() => Array.from(document.images).map(i => ({src: i.getAttribute('src'),
                                                    ok: i.complete && i.naturalWidth > 0}))"""


def _pages(book: Path) -> list[str]:
    return sorted(
        p.relative_to(book).as_posix()
        for p in book.rglob("*.html")
        if not p.relative_to(book).as_posix().startswith("_static/")
    )


def _browser_favicon(url: str) -> bool:
    """The browser's own request for ``/favicon.ico``, which no page of the book makes (the book
    declares no icon): its 404 is not the book's."""
    return urlsplit(url).path == "/favicon.ico"


@pytest.mark.browser
@needs_chromium
def test_book_pages_load_show_every_image_and_typeset_offline(browser, book, server):
    pages = _pages(book)
    chapters = [p for p in pages if p.startswith("notebooks/")]
    assert len(chapters) == len(list((ROOT / "notebooks").glob("[0-9][0-9]_*.ipynb")))
    assert {"index.html", "api.html", "references.html", "cli.html"} <= set(pages)
    host = urlsplit(server).netloc
    outside: list[str] = []
    problems: list[str] = []
    ctx = browser.new_context(viewport={"width": 1280, "height": 900})
    ctx.add_init_script(WATCH_MATHJAX)

    SHOTS.mkdir(parents=True, exist_ok=True)
    images = 0
    page = ctx.new_page()
    current = [""]  # the page being read, for the listeners
    page.on(
        "console",
        lambda m: (
            problems.append(f"{current[0]}: console {m.type}: {m.text}")
            if m.type == "error" and not _browser_favicon(m.location.get("url", ""))
            else None
        ),
    )
    page.on("pageerror", lambda e: problems.append(f"{current[0]}: script error: {e}"))
    # recorded, not routed: a route would stop every request of every page for this process
    page.on(
        "request",
        lambda r: (
            outside.append(r.url)
            if urlsplit(r.url).scheme not in ("data", "blob") and urlsplit(r.url).netloc != host
            else None
        ),
    )
    page.on(
        "response",
        lambda r: (
            problems.append(f"{current[0]}: HTTP {r.status} for {r.url}")
            if r.status >= 400
            else None
        ),
    )
    for name in pages:
        current[0] = name
        response = page.goto(f"{server}/{name}", wait_until="load")
        assert response is not None and response.status == 200, name
        has_mathjax = page.evaluate("() => !!document.querySelector('script[src*=\"MathJax.js\"]')")
        if has_mathjax:
            page.wait_for_function("() => document.body.dataset.mathjax === 'done'", timeout=60000)
            state = page.evaluate(MATH_STATE)
            errors = page.evaluate("() => window.__mjErrors")
            if errors or state["errors"]:
                problems.append(f"{name}: MathJax errors {errors} ({state['errors']} in the page)")
            if state["typeset"] < state["formulas"] or state["raw"]:
                problems.append(f"{name}: math not typeset: {state}")
        elif page.evaluate("() => document.querySelectorAll('.math.notranslate').length"):
            problems.append(f"{name}: formulas but no MathJax")
        if name in MUST_TYPESET:
            state = page.evaluate(MATH_STATE)
            if not (has_mathjax and state["formulas"] and state["output"]):
                problems.append(f"{name}: no formula typeset ({state})")
        for img in page.evaluate(IMAGES):
            images += 1
            if not img["ok"]:
                problems.append(f"{name}: image not shown: {img['src']}")
        if name.startswith("notebooks/") and not page.evaluate("() => document.images.length"):
            problems.append(f"{name}: a chapter without a single figure")
        if name in SCREENSHOTS:
            page.screenshot(path=str(SHOTS / SCREENSHOTS[name]), full_page=False)
    page.close()
    ctx.close()
    assert not outside, f"requests that would leave 127.0.0.1: {sorted(set(outside))[:10]}"
    assert not problems, "\n".join(problems)
    assert images >= len(chapters)
