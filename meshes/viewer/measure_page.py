"""``python -m meshes.viewer.measure_page PAGE.html ...``: how long a viewer page takes to load
in headless Chromium, and how much memory it holds, with its size on disk per facet.

Needs Playwright (the test extra) and a system Chromium (``apt install chromium``).
"""

import argparse
import json
import shutil
import sys
import time
from pathlib import Path

import psutil


def measure_page(page_path, chromium):
    """Load ``page_path`` in a fresh headless Chromium; return its facts.

    Returns
    -------
    dict
        ``seconds`` from navigation to the viewer being ready (the data decoded, every panel
        drawn), ``js_heap_mb`` (the page's JavaScript heap), ``browser_pss_mb`` (the
        proportional memory of this browser's processes, GPU and renderer included), ``bytes``
        and ``bytes_per_facet`` of the file, ``facets`` drawn and ``facets_original``.
    """
    from playwright.sync_api import sync_playwright

    page_path = Path(page_path).resolve()
    with sync_playwright() as driver:
        browser = driver.chromium.launch(executable_path=chromium, args=[
            "--no-sandbox", "--use-angle=swiftshader", "--enable-unsafe-swiftshader",
            "--enable-precise-memory-info"])
        page = browser.new_page(viewport={"width": 1400, "height": 800})
        began = time.perf_counter()
        page.goto(page_path.as_uri())
        page.wait_for_function("window.thicknessViewer && window.thicknessViewer.ready",
                               timeout=600_000)
        seconds = time.perf_counter() - began
        facts = page.evaluate("({heap: performance.memory.usedJSHeapSize, "
                              "facets: window.thicknessViewer.manifest.facets, "
                              "original: window.thicknessViewer.manifest.facets_original})")
        # this browser's processes (the driver's children): their proportional set sizes,
        # which count a shared page once across them
        pss = 0
        for process in psutil.Process().children(recursive=True):
            try:
                if "chrom" in process.name():
                    pss += process.memory_full_info().pss
            except psutil.Error:
                pass
        browser.close()
    size = page_path.stat().st_size
    return {"page": page_path.name, "seconds": round(seconds, 2),
            "js_heap_mb": round(facts["heap"] / 1e6, 1), "browser_pss_mb": round(pss / 1e6),
            "bytes": size, "facets": facts["facets"], "facets_original": facts["original"],
            "bytes_per_facet": round(size / facts["facets"], 1)}


def main(argv=None):
    parser = argparse.ArgumentParser(prog="python -m meshes.viewer.measure_page",
                                     description=__doc__.split("\n")[0])
    parser.add_argument("pages", nargs="+", type=Path)
    args = parser.parse_args(argv)
    chromium = shutil.which("chromium") or shutil.which("chromium-browser")
    if chromium is None:
        sys.exit("measure_page: error: no chromium on PATH (apt install chromium)")
    for page in args.pages:
        if not page.is_file():
            sys.exit(f"measure_page: error: {page}: no such file")
        print(json.dumps(measure_page(page, chromium)), flush=True)
    return 0


if __name__ == "__main__":
    sys.exit(main())
