"""The figures lay out every method of a run: one colour each, deterministic ones noted.

Each figure is drawn from small synthetic tables and runs (written to tmp_path) with the
four registered estimators, or fewer; the drawn figure is caught before it is saved, and its
artists are read: which colours are plotted where, what the legends say.
"""

import matplotlib

matplotlib.use("Agg")
import matplotlib.colors as mcolors
import numpy as np
import pandas as pd
import pytest

from reports import fig09_instability as fig09
from reports.style import METHOD_COLOR, METHOD_LABEL

METHODS = ("sdf", "t", "libigl_sdf", "inscribed_sphere")
#: Global instability per mesh (fractions); inscribed_sphere is deterministic: 0 measured.
INSTABILITY = {"sdf": 0.03, "t": 0.002, "libigl_sdf": 0.01, "inscribed_sphere": 0.0}


@pytest.fixture
def caught(monkeypatch):
    """Patch a figure module's save_figure: the figures it would have saved, in order."""
    figures = []

    def catch(module):
        monkeypatch.setattr(module, "save_figure", lambda figure, png, pdf: figures.append(
            figure))
        return figures
    return catch


def _colours(collection):
    return {mcolors.to_hex(c) for c in collection.get_facecolors()}


def _legend_texts(figure):
    return [t.get_text() for ax in figure.axes if ax.get_legend()
            for t in ax.get_legend().get_texts()] + [
        t.get_text() for legend in figure.legends for t in legend.get_texts()]


def _instability_inputs(tmp_path, methods):
    rows, runs = [], {}
    rng = np.random.default_rng(1)
    for i, mesh in enumerate(("sphere", "torus", "cigar")):
        for method in methods:
            rows.append({"mesh": mesh, "distortion": "none", "level": np.nan, "method": method,
                         "value": INSTABILITY[method] * (1 + i), "mirror_of": ""})
    for method in methods:
        values = rng.uniform(0.9, 1.1, (2, 50))
        if method == "inscribed_sphere":
            values[1] = values[0]
        runs[method] = tmp_path / f"{method}.npy"
        np.save(runs[method], values)
    table = tmp_path / "instability.csv"
    pd.DataFrame(rows).to_csv(table, index=False)
    return table, runs


def test_figure_9_draws_every_seeded_method_and_names_the_deterministic_one(tmp_path, caught):
    figures = caught(fig09)
    table, runs = _instability_inputs(tmp_path, METHODS)
    fig09.fig09_instability(table, "cigar", runs, "x.png", "x.pdf")
    figure = figures[0]
    paper_a, _, every = figure.axes[:3]
    assert "global instability of $t$" in paper_a.get_xlabel()  # the paper's panels stay
    drawn = [c for c in every.collections if len(c.get_offsets())]
    colours = set().union(*(_colours(c) for c in drawn))
    seeded = {"sdf", "t", "libigl_sdf"}
    assert colours == {METHOD_COLOR[m] for m in seeded}  # one colour per seeded method
    assert METHOD_COLOR["inscribed_sphere"] not in colours  # no plotted zero
    assert [t.get_text() for t in every.get_xticklabels()] == [METHOD_LABEL[m] for m in
                                                               ("sdf", "t", "libigl_sdf")]
    assert every.get_yscale() == "log"
    legend = [t.get_text() for t in every.get_legend().get_texts()]
    assert any(text.startswith(METHOD_LABEL["inscribed_sphere"]) and "0 by construction" in text
               for text in legend)
    # libigl_sdf's points are its instability per mesh: 1%, 2%, 3%
    libigl = next(c for c in drawn if _colours(c) == {METHOD_COLOR["libigl_sdf"]})
    assert sorted(libigl.get_offsets()[:, 1]) == pytest.approx([1.0, 2.0, 3.0])


def test_figure_9_without_delta_sdf_draws_the_every_method_panel_alone(tmp_path, caught):
    figures = caught(fig09)
    table, runs = _instability_inputs(tmp_path, ("t", "inscribed_sphere"))
    fig09.fig09_instability(table, "cigar", runs, "x.png", "x.pdf")
    (every,) = figures[0].axes
    assert [t.get_text() for t in every.get_xticklabels()] == [METHOD_LABEL["t"]]


def _robustness_inputs(tmp_path, methods):
    """robustness.csv (noise on two meshes, floors) and the close-up's t runs and PLYs."""
    import analytic
    from meshes.write_ply import write_ply

    V, F = analytic.sphere()
    ply = tmp_path / "sphere.ply"
    write_ply(ply, V, F)
    rng = np.random.default_rng(2)
    rows = []
    for mesh in ("sphere", "cigar"):
        for method in methods:
            zero = method == "inscribed_sphere"
            rows.append({"mesh": mesh, "distortion": "floor", "level": np.nan, "method": method,
                         "value": 0.0 if zero else 0.002})
            for level, value in ((0.001, 0.01), (0.01, 0.05)):
                rows.append({"mesh": mesh, "distortion": "noise", "level": level,
                             "method": method, "value": value * (2 if zero else 1)})
    table = tmp_path / "robustness.csv"
    pd.DataFrame(rows).to_csv(table, index=False)
    levels = []
    for level in (0.001, 0.01):
        reference, distorted = tmp_path / f"ref_{level}.npy", tmp_path / f"dist_{level}.npy"
        np.save(reference, rng.uniform(0.9, 1.1, (2, len(F))))
        np.save(distorted, rng.uniform(0.9, 1.1, (2, len(F))))
        levels.append({"level": level, "ply": str(ply), "reference": str(reference),
                       "distorted": str(distorted), "mapping": None})
    return table, {"mesh": "sphere", "reference_ply": str(ply), "method": "t",
                   "levels": levels}


def test_distortion_figures_draw_every_method_once_and_no_deterministic_floor(tmp_path, caught):
    from reports import fig_distortion

    figures = caught(fig_distortion)
    table, closeup = _robustness_inputs(tmp_path, METHODS)
    fig_distortion.fig_distortion("Figure 12", "noise", table, closeup, "x.png", "x.pdf",
                                  tmp_path / "c.ply")
    a = figures[0].axes[0]
    curves = [line for line in a.lines if list(line.get_xdata()) == [0.001, 0.01]]
    assert len(curves) == 2 * len(METHODS)
    assert {mcolors.to_hex(line.get_color()) for line in curves} == {
        METHOD_COLOR[m] for m in METHODS}
    floors = [line for line in a.lines if list(line.get_xdata()) == [0, 1]]  # axhline
    assert {mcolors.to_hex(line.get_color()) for line in floors} == {
        METHOD_COLOR[m] for m in ("sdf", "t", "libigl_sdf")}  # no 0 floor drawn
    assert a.get_yscale() == "log"  # the deterministic 0 floor does not force a linear axis
    legend = [t.get_text() for t in a.get_legend().get_texts()]
    assert f"{METHOD_LABEL['inscribed_sphere']} (floor 0 by construction" in " ".join(legend)
    assert "mesh cigar" in legend and len(legend) == len(METHODS) + 2 + 1


def test_distortion_figures_of_a_run_of_t_alone(tmp_path, caught):
    from reports import fig_distortion

    figures = caught(fig_distortion)
    table, closeup = _robustness_inputs(tmp_path, ("t",))
    fig_distortion.fig_distortion("Figure 12", "noise", table, closeup, "x.png", "x.pdf",
                                  tmp_path / "c.ply")
    curves = [line for line in figures[0].axes[0].lines
              if list(line.get_xdata()) == [0.001, 0.01]]
    assert {mcolors.to_hex(line.get_color()) for line in curves} == {METHOD_COLOR["t"]}


def test_figure_8_maps_every_method_and_colours_each_cell_by_the_most_accurate(tmp_path,
                                                                             caught):
    from reports import fig08_ellipsoids as fig08

    figures = caught(fig08)
    cells = {"e1": (0.2, 0.2), "e2": (1.0, 0.2), "e3": (0.2, 1.0), "e4": (1.0, 1.0)}
    best = {"e1": "libigl_sdf", "e2": "t", "e3": "t", "e4": "inscribed_sphere"}
    rows = [{"mesh": mesh, "distortion": "none", "level": np.nan, "method": method,
             "value": 0.01 if best[mesh] == method else 0.1, "mirror_of": ""}
            for mesh in cells for method in METHODS]
    pd.DataFrame(rows).to_csv(tmp_path / "accuracy.csv", index=False)
    pd.DataFrame([{"mesh": m, "lambda": lam, "mu": mu} for m, (lam, mu) in cells.items()]
                 ).to_csv(tmp_path / "meshes.csv", index=False)
    fig08.fig08_ellipsoids(tmp_path / "accuracy.csv", tmp_path / "meshes.csv", "x.png",
                           "x.pdf", methods=[*METHODS, "cgal_sdf"])  # cgal_sdf did not run
    maps = [ax for ax in figures[0].axes if ax.images]
    assert [ax.get_title().split(":")[0] for ax in maps] == [
        *(METHOD_LABEL[m] for m in METHODS), "most accurate method per cell"]
    winners = maps[-1]
    legend = [t.get_text() for t in winners.get_legend().get_texts()]
    assert legend == [f"{METHOD_LABEL['sdf']}: 0 cells", f"{METHOD_LABEL['t']}: 2 cells",
                      f"{METHOD_LABEL['libigl_sdf']}: 1 cells",
                      f"{METHOD_LABEL['inscribed_sphere']}: 1 cells"]
    image = winners.images[0]
    colour = {mcolors.to_hex(image.cmap(image.norm(v))) for v in image.get_array().ravel()}
    assert colour == {METHOD_COLOR[m] for m in ("t", "libigl_sdf", "inscribed_sphere")}


def test_figure_9_colours_meshes_by_family_then_collection(tmp_path):
    from reports.fig09_instability import _groups

    pd.DataFrame({"mesh": ["sphere", "db-a", "db-b", "x"],
                  "family": ["analytic", "organic", "real", "real"],
                  "collection": ["", "db", "db", ""]}).to_csv(tmp_path / "m.csv", index=False)
    groups = _groups(tmp_path / "m.csv", ["sphere", "db-a", "db-b", "x"])
    assert groups == {"analytic": ["sphere"], "organic": ["db-a"], "collection db": ["db-b"],
                      "real": ["x"]}
