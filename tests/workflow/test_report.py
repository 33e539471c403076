"""`snakemake --report` of a finished run, opened in a real browser (headless Chromium).

The report is one HTML file whose React app embeds every result as a data URI. The test
clicks through it as a reader does (category, subcategory, the eye button of each file)
and checks that every figure and table of the run is listed and loads: a PNG is shown in
the page and must decode to a picture; a GIF or CSV is a download link (Snakemake shows
only PNG, JPEG and SVG inline) whose bytes the browser must fetch and, for the GIF,
decode. It drives Debian's Chromium with Playwright (no browser download); without
Chromium the test skips and says why, unless PAMFLOW_REQUIRE_CHROMIUM=1 (.ci/run sets it
once Chromium is installed)."""

from __future__ import annotations

import base64
import os
import re
import shutil
from pathlib import Path

import numpy as np
import pytest

from tests.workflow.test_snakemake import snakemake

pytestmark = pytest.mark.workflow
# Flags that work in this sandbox (a closed network: no background requests)
CHROMIUM_FLAGS = ["--headless", "--no-sandbox", "--disable-gpu", "--disable-quic",
                  "--no-first-run", "--disable-background-networking",
                  "--disable-component-update", "--disable-sync"]


def chromium() -> str:
    path = shutil.which("chromium") or shutil.which("chromium-browser")
    if path:
        return path
    why = ("no chromium on PATH (Debian's package 'chromium'; .ci/run installs it with "
           "apt-get when it runs as root)")
    if os.environ.get("PAMFLOW_REQUIRE_CHROMIUM") == "1":
        pytest.fail(why)
    pytest.skip(why)


def report_files(workdir: Path) -> set[str]:
    """What the report must hold, from the run's folders: every figure, every lattice
    picture, the three tables and each actuation's times (the rules' report() outputs)."""
    results = workdir / "results"
    files = [*results.glob("figures/*.png"), *results.glob("figures/*.gif"),
             *results.glob("*/lattice/lattice.png"),
             *results.glob("*/actuation/actuation_times.csv"),
             *(results / "tables" / f"{t}.csv" for t in ("moduli", "summary", "stiffening"))]
    return {str(f.relative_to(workdir)) for f in files}


def check_report(html: Path, workdir: Path, screenshot: Path | None = None,
                 show: str | None = None) -> tuple[set[str], list[str]]:
    """Open `html` in Chromium and click through every result. Returns the results the
    report lists and the problems found (a file that does not load, or whose bytes differ
    from the run's); `screenshot` is taken with result `show` open."""
    from playwright.sync_api import sync_playwright

    problems: list[str] = []
    with sync_playwright() as p:
        browser = p.chromium.launch(executable_path=chromium(), args=CHROMIUM_FLAGS)
        try:
            page = browser.new_page(viewport={"width": 1400, "height": 900})
            errors: list[str] = []
            page.on("pageerror", lambda e: errors.append(str(e)))
            page.goto(html.resolve().as_uri())
            page.wait_for_selector("#loading-screen", state="hidden")
            categories = page.evaluate("categories")
            listed = set(page.evaluate("Object.keys(results)"))
            for category, subcategories in categories.items():
                for subcategory, paths in subcategories.items():
                    for path in paths:
                        problems += _open_result(page, category, subcategory, path, workdir)
                        if path == show and screenshot is not None:
                            page.screenshot(path=str(screenshot))
            problems += [f"page error: {e}" for e in errors]
        finally:
            browser.close()
    return listed, problems


def _navigate(page, category: str, subcategory: str) -> None:
    """From anywhere to the file list of one (sub)category, through the sidebar."""
    page.locator("nav ol > li:first-child > a").click()  # the breadcrumb's home icon
    page.get_by_text(category, exact=True).click()
    if page.get_by_text(subcategory, exact=True).count():  # 'Other' lists the files directly
        page.get_by_text(subcategory, exact=True).click()


def _open_result(page, category: str, subcategory: str, path: str, workdir: Path) -> list[str]:
    """Click the eye button of one result and check what the browser gets from it."""
    _navigate(page, category, subcategory)
    eye = page.locator("tr", has=page.get_by_text(path, exact=True)).locator("a[iconname=eye]")
    if eye.count() != 1:
        return [f"{path}: no view button in {category} / {subcategory}"]
    on_disk = (workdir / path).read_bytes()
    href = eye.get_attribute("href")
    if href and href.startswith("data:"):  # a download link: fetch what a reader would save
        got = page.evaluate("async (u) => { const b = await (await fetch(u)).arrayBuffer();"
                            " return Array.from(new Uint8Array(b)); }", href)
        problems = [] if bytes(got) == on_disk else [f"{path}: the link's bytes differ"]
        if path.endswith(".gif"):
            width = page.evaluate("async (u) => { const i = new Image(); i.src = u;"
                                  " try { await i.decode(); } catch (e) { return 0; }"
                                  " return i.naturalWidth; }", href)
            problems += [] if width > 0 else [f"{path}: the GIF does not decode"]
        return problems
    eye.click()
    shown = page.locator("img[src^='data:image/png']").last
    shown.wait_for()
    width = shown.evaluate("async (i) => { try { await i.decode(); } catch (e) { return 0; }"
                           " return i.naturalWidth; }")
    if width == 0:
        return [f"{path}: broken image (does not decode)"]
    src = shown.get_attribute("src") or ""
    if f"filename={Path(path).name};" not in src:
        return [f"{path}: the page shows another file"]
    if base64.b64decode(src.split("base64,", 1)[1]) != on_disk:
        return [f"{path}: the shown image differs from the run's file"]
    return []


@pytest.fixture(scope="module")
def report(workflow_run) -> Path:
    chromium()  # skip before rendering when there is no browser
    proc = snakemake(workflow_run, "--configfile", str(workflow_run / "tiny.yaml"),
                     "--report", "report.html")
    assert proc.returncode == 0, proc.stderr[-3000:]
    return workflow_run / "report.html"


def test_every_figure_and_table_of_the_report_loads_in_chromium(report, workflow_run,
                                                                   tmp_path):
    shot = tmp_path / "report.png"
    show = "results/figures/tiny_j4_compression_snapshots.png"
    listed, problems = check_report(report, workflow_run, shot, show)
    expected = report_files(workflow_run)
    assert len(expected) >= 20 and show in expected
    assert listed == expected, (sorted(expected - listed), sorted(listed - expected))
    assert not problems, "\n".join(problems)
    from PIL import Image

    with Image.open(shot) as img:
        assert img.size == (1400, 900)
        assert len(np.unique(np.asarray(img.convert("L").resize((70, 45))))) > 20  # not blank
    if os.environ.get("PAMFLOW_REPORT_SCREENSHOT"):  # refresh docs/report.png on purpose
        shutil.copy(shot, os.environ["PAMFLOW_REPORT_SCREENSHOT"])


def test_the_check_finds_a_broken_and_a_truncated_image(report, workflow_run, tmp_path):
    """The same check on a copy of the report in which figure3.png's data is not a PNG and
    tiny_rep_compression.png's is cut short (Chromium still draws the top of such a file,
    so only the byte comparison sees it)."""
    html = report.read_text()
    payload = r"[A-Za-z0-9+/=]+"
    garbage = base64.b64encode(b"not a png at all").decode()
    html, n1 = re.subn(rf"(filename=figure3\.png;base64,){payload}", rf"\g<1>{garbage}", html,
                       count=1)
    html, n2 = re.subn(rf"(filename=tiny_rep_compression\.png;base64,[A-Za-z0-9+/]{{400}})"
                       rf"{payload}", r"\g<1>", html, count=1)
    assert (n1, n2) == (1, 1)
    (tmp_path / "report.html").write_text(html)
    _, problems = check_report(tmp_path / "report.html", workflow_run)
    assert sorted(problems) == [
        "results/figures/figure3.png: broken image (does not decode)",
        "results/figures/tiny_rep_compression.png: the shown image differs from the run's file",
    ], problems
