"""The viewer page (meshes/viewer): its data, its vendored three.js, and the page itself in
headless Chromium (Playwright driving the system's Chromium): it loads from file:// with no
console error, draws, switches layers, links its cameras and picks the right facet."""

import hashlib
import io
import os
import shutil
from pathlib import Path

import numpy as np
import pytest

from analytic import make_shape
from meshes.viewer import Layer, display_mesh, write_viewer_page
from meshes.viewer.write_viewer_page import THREE

CHROMIUM = shutil.which("chromium") or shutil.which("chromium-browser")
#: Set to a folder (docs/images) to have the browser test write the docs' screenshots there.
SCREENSHOTS = os.environ.get("THICKNESS_VIEWER_SCREENSHOTS")


def test_the_vendored_three_js_is_the_pinned_build():
    digest = hashlib.sha256(THREE.read_bytes()).hexdigest()
    assert digest == "0b6021c4f3cff52778e68b5057d014f071742c4c058f99e85e3c2117f68389b8"


def test_a_small_mesh_is_drawn_whole_and_a_large_one_decimated_with_its_nearest_facets():
    V, F = make_shape("sphere", radius=1.0, n_lon=60, n_lat=60)
    _, same_F, original = display_mesh(V, F, max_facets=len(F))
    assert np.array_equal(same_F, F) and np.array_equal(original, np.arange(len(F)))
    small_V, small_F, original = display_mesh(V, F, max_facets=1000)
    assert len(small_F) <= 1000 and original.shape == (len(small_F),)
    # each drawn facet shows a facet of the mesh near it: within two facet sizes
    gap = np.linalg.norm(small_V[small_F].mean(axis=1) - V[F[original]].mean(axis=1), axis=1)
    assert gap.max() < 2 * 2 * np.pi / 60


def test_layers_are_checked_where_they_enter(tmp_path):
    V, F = make_shape("sphere", radius=1.0, n_lon=8, n_lat=8)
    with pytest.raises(ValueError, match="one per facet"):
        write_viewer_page(tmp_path / "p.html", V, F, [Layer("t", "thickness", np.ones(3))], title="x")
    with pytest.raises(ValueError, match="kind must be one of"):
        write_viewer_page(tmp_path / "p.html", V, F, [Layer("t", "width", np.ones(len(F)))], title="x")
    with pytest.raises(ValueError, match="at least one layer"):
        write_viewer_page(tmp_path / "p.html", V, F, [], title="x")


def _sphere_page(tmp_path):
    V, F = make_shape("sphere", radius=1.0, n_lon=30, n_lat=30)
    rng = np.random.default_rng(0)
    layers = [Layer("δ_SDF", "thickness", 0.6 + 0.1 * rng.random(len(F))),
              Layer("t", "thickness", 1.0 - 0.2 * (V[F].mean(axis=1)[:, 2] > 0)),
              Layer("segments: t", "segments", (V[F].mean(axis=1)[:, 0] > 0).astype(int))]
    info = write_viewer_page(tmp_path / "sphere.html", V, F, layers, title="sphere",
                             exact=np.ones(len(F)))
    return tmp_path / "sphere.html", V, F, layers, info


def test_the_page_holds_the_data_compactly(tmp_path):
    _, _, F, _, info = _sphere_page(tmp_path)
    assert info["facets"] == len(F) == 1740
    # three.js (770 kB) and about 40 bytes a facet for the mesh and four float32 layers
    assert info["bytes"] - THREE.stat().st_size < 60 * len(F) + 40_000


@pytest.fixture(scope="module")
def browser():
    playwright = pytest.importorskip("playwright.sync_api")
    if CHROMIUM is None:
        pytest.skip("no system Chromium (apt install chromium) for the browser test")
    with playwright.sync_playwright() as driver:
        chromium = driver.chromium.launch(executable_path=CHROMIUM, args=[
            "--no-sandbox", "--use-angle=swiftshader", "--enable-unsafe-swiftshader"])
        yield chromium
        chromium.close()


def _open(browser, page_path, width=1400, height=800):
    page = browser.new_page(viewport={"width": width, "height": height})
    problems = []
    page.on("console", lambda m: problems.append(m.text) if m.type == "error" else None)
    page.on("pageerror", lambda e: problems.append(str(e)))
    page.goto(Path(page_path).resolve().as_uri())
    page.wait_for_function("window.thicknessViewer && window.thicknessViewer.ready", timeout=60000)
    return page, problems


def _pixels(page, index):
    from matplotlib.image import imread

    png = page.locator("canvas.view").nth(index).screenshot()
    return imread(io.BytesIO(png))[..., :3]


def test_the_page_in_chromium(tmp_path, browser):
    path, V, F, layers, _ = _sphere_page(tmp_path)
    page, problems = _open(browser, path)
    assert problems == []
    first, second = _pixels(page, 0), _pixels(page, 1)
    # not blank: the sphere covers a good part of the canvas, in more than one colour
    drawn = np.any(first < 0.95, axis=2)
    assert 0.05 < drawn.mean() < 0.9
    assert len(np.unique((first[drawn] * 16).astype(int), axis=0)) > 5
    # another layer in panel 0 changes its pixels and not panel 1's
    page.evaluate("window.thicknessViewer.setLayer(0, 'segments: t')")
    assert np.abs(_pixels(page, 0) - first).mean() > 0.01
    assert np.array_equal(_pixels(page, 1), second)
    # the cameras are linked: a drag in panel 0 turns panel 1 too
    box = page.locator("canvas.view").nth(0).bounding_box()
    x, y = box["x"] + box["width"] / 2, box["y"] + box["height"] / 2
    page.mouse.move(x, y)
    page.mouse.down()
    page.mouse.move(x + 150, y + 40, steps=8)
    page.mouse.up()
    turned = _pixels(page, 1)
    assert np.abs(turned - second).mean() > 0.005
    page.evaluate("window.thicknessViewer.setLayer(0, 't')")
    assert np.abs(_pixels(page, 0) - turned).mean() < 0.002  # the same view, the same layer
    # the facet under the centre of the view is the one a ray from the camera meets first
    page.click("#reset-view")
    picked = page.evaluate(f"window.thicknessViewer.pick(1, {_centre(page, 1)})")
    expected = _facet_under_centre(page, V, F)
    assert picked["facet"] == expected
    assert picked["values"]["t"] == pytest.approx(layers[1].values[expected], rel=1e-6)
    assert f"facet {expected}" in picked["text"] and "exact thickness 1.000" in picked["text"]
    page.close()


def _centre(page, index):
    box = page.locator("canvas.view").nth(index).bounding_box()
    return f"{box['x'] + box['width'] / 2}, {box['y'] + box['height'] / 2}"


def _facet_under_centre(page, V, F):
    """The facet the ray from the page's camera through its target meets first."""
    import trimesh

    camera = page.evaluate("window.thicknessViewer.camera.position.toArray()")
    centre = (V.max(axis=0) + V.min(axis=0)) / 2
    mesh = trimesh.Trimesh(V - centre, F, process=False)
    origin = np.array(camera)
    facet = int(mesh.ray.intersects_first([origin], [-origin / np.linalg.norm(origin)])[0])
    assert facet >= 0
    return facet


@pytest.mark.skipif(not os.environ.get("THICKNESS_SMOKE_RUN"), reason="needs a finished smoke "
                    "run (THICKNESS_SMOKE_RUN) for the workflow's viewer pages")
def test_the_workflows_page_reports_what_the_runs_hold(browser):
    results = Path(os.environ["THICKNESS_SMOKE_RUN"]) / "results"
    page, problems = _open(browser, results / "viewer" / "figure.html", width=1500, height=820)
    assert problems == []
    picked = page.evaluate(f"window.thicknessViewer.pick(0, {_centre(page, 0)})")
    runs = np.load(results / "runs" / "figure" / "reference" / "t.npy")
    assert picked["values"]["t"] == pytest.approx(np.nanmean(runs[:, picked["facet"]]), rel=1e-6)
    parts = np.load(results / "truth" / "figure.parts.npy")
    assert picked["values"]["ground-truth parts"] == parts[picked["facet"]]
    assert np.any(_pixels(page, 0) < 0.95)
    if SCREENSHOTS:
        page.select_option("#panel-count", "3")
        for panel, layer in enumerate(["segments: t", "ground-truth parts", "t"]):
            page.evaluate(f"window.thicknessViewer.setLayer({panel}, {layer!r})")
        page.screenshot(path=str(Path(SCREENSHOTS) / "viewer_figure_segments.png"))
    page.close()


SHARED = Path(__file__).resolve().parents[2] / "shared" / "meshes"


@pytest.mark.skipif(not SCREENSHOTS or not (SHARED / "armadillo.obj").is_file(),
                    reason="writes the docs' armadillo screenshot: set THICKNESS_VIEWER_SCREENSHOTS "
                    "and have ../shared/meshes")
def test_the_armadillo_side_by_side(tmp_path, browser):
    from thickness import cli

    page_path = tmp_path / "armadillo.html"
    assert cli.main([str(SHARED / "armadillo.obj"), "--method", "sdf,t,cgal_sdf",
                     "--view", str(page_path)]) == 0
    page, problems = _open(browser, page_path, width=1500, height=820)
    assert problems == []
    page.select_option("#panel-count", "3")
    for panel, layer in enumerate(["δ_SDF", "t", "CGAL SDF"]):
        page.evaluate(f"window.thicknessViewer.setLayer({panel}, {layer!r})")
    page.screenshot(path=str(Path(SCREENSHOTS) / "viewer_armadillo.png"))
    page.close()
