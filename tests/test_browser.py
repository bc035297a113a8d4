"""The built book in a real browser: every page loads, draws its figures, and asks nothing of
any other host.

Run after ``make book`` with ``make browser-test`` (CI does). Needs Debian's chromium
(``/usr/bin/chromium``, or ``$CHROMIUM``) and Playwright for Python; no browser download.
"""
import functools
import http.server
import json
import os
import threading
from pathlib import Path
from urllib.parse import urlparse

import pytest

pytestmark = pytest.mark.browser

ROOT = Path(__file__).resolve().parent.parent
SITE = ROOT / "_build" / "html"
EXECUTED = ROOT / "_build" / "jupyter_execute"
CHROMIUM = os.environ.get("CHROMIUM", "/usr/bin/chromium")

#: Errors that pages may raise without anything being wrong, and why.
KNOWN_HARMLESS_ERRORS = [
    # sphinx-thebe declares its configuration twice on every page
    "Identifier 'THEBE_JS_URL' has already been declared",
]


def _pages():
    if not (SITE / "index.html").is_file():
        return []
    skip = {"_static", "_sources", "_images", "reports", "_sphinx_design_static"}
    return sorted(str(p.relative_to(SITE)) for p in SITE.rglob("*.html")
                  if not skip & set(p.relative_to(SITE).parts))


def _is_redirect(page):
    return "http-equiv=\"Refresh\"" in (SITE / page).read_text()[:500]


def _expected_figures(page):
    """Plotly figures and images in the page as the build wrote it (before any script runs)."""
    html = (SITE / page).read_text()
    return html.count('class="plotly-graph-div"'), html.count('src="../_images/') + html.count(
        'src="_images/')


@pytest.fixture(scope="module")
def site_url():
    if not (SITE / "index.html").is_file():
        pytest.fail(f"no built book at {SITE}: run `make book` first")

    class Quiet(http.server.SimpleHTTPRequestHandler):
        def log_message(self, *args):
            pass

    server = http.server.ThreadingHTTPServer(("127.0.0.1", 0),
                                             functools.partial(Quiet, directory=str(SITE)))
    threading.Thread(target=server.serve_forever, daemon=True).start()
    try:
        yield f"http://127.0.0.1:{server.server_address[1]}/"
    finally:
        server.shutdown()
        server.server_close()


@pytest.fixture(scope="module")
def browser():
    playwright_api = pytest.importorskip("playwright.sync_api")
    if not Path(CHROMIUM).is_file():
        pytest.fail(f"no chromium at {CHROMIUM}: apt-get install chromium, or set $CHROMIUM")
    with playwright_api.sync_playwright() as playwright:
        launched = playwright.chromium.launch(
            executable_path=CHROMIUM,
            args=["--headless", "--no-sandbox", "--disable-gpu", "--disable-background-networking",
                  "--disable-component-update", "--disable-sync", "--no-first-run"])
        yield launched
        launched.close()


def test_the_book_has_its_chapters():
    pages = _pages()
    assert pages, f"no built book at {SITE}: run `make book` first"
    for chapter in ("book/index.html", "book/table1.html", "book/honest.html",
                    "book/closed_loop.html"):
        assert chapter in pages
    assert _is_redirect("index.html")  # the site's root sends readers to the landing page
    assert _expected_figures("book/table1.html")[0] > 0


@pytest.mark.parametrize("page", [p for p in _pages() if not _is_redirect(p)] or ["book/index.html"])
def test_page_loads_draws_everything_and_stays_on_its_own_host(browser, site_url, page):
    own_host = urlparse(site_url).netloc
    outside, errors, failed = [], [], []
    context = browser.new_context()

    def guard(route):
        if urlparse(route.request.url).netloc in (own_host, ""):
            route.continue_()
        else:
            outside.append(route.request.url)
            route.abort()

    context.route("**/*", guard)
    tab = context.new_page()
    tab.on("pageerror", lambda error: errors.append(str(error)))
    tab.on("requestfailed", lambda request: failed.append(request.url)
           if urlparse(request.url).netloc == own_host else None)
    response = tab.goto(site_url + page, wait_until="load")
    assert response.status == 200
    plots, images = _expected_figures(page)
    if plots:
        tab.wait_for_function(
            "n => [...document.querySelectorAll('.js-plotly-plot')]"
            ".filter(p => p.querySelector('.main-svg')).length >= n", arg=plots, timeout=30000)
    drawn = tab.evaluate("[...document.querySelectorAll('.js-plotly-plot')]"
                         ".filter(p => p.querySelector('.main-svg')).length")
    broken_images = tab.evaluate("[...document.images].filter(i => i.complete && i.naturalWidth === 0)"
                                 ".map(i => i.src)")
    graph_images = tab.evaluate("[...document.images].filter(i => i.src.includes('/_images/')"
                                " && i.naturalWidth > 0).length")
    context.close()
    assert outside == [], f"{page} asked other hosts for {outside}"
    assert failed == [], f"{page}: requests that failed: {failed}"
    unexpected = [e for e in errors if not any(k in e for k in KNOWN_HARMLESS_ERRORS)]
    assert unexpected == [], f"{page}: JavaScript errors {unexpected}"
    assert drawn == plots, f"{page}: {drawn} plotly figures drawn, {plots} expected"
    assert broken_images == [], f"{page}: images that did not load: {broken_images}"
    assert graph_images >= images, f"{page}: {graph_images} images shown, {images} expected"
