"""CGAL's SDF through the CGAL tool: facet order, the radius convention, and bad meshes as
exceptions with CGAL's reason, never a crash. The tests that run CGAL skip when the tool was
not built (no CGAL headers at install time); those of the runner itself always run."""

import os
import stat
import warnings

import numpy as np
import pytest

import analytic
from thickness.cgal import run as cgal_run
from thickness.cgal.run import CGALError, run_cgal
from thickness.estimators.cgal_sdf import cgal_sdf

needs_cgal = pytest.mark.skipif(
    not cgal_run.CGAL_TOOL.exists(),
    reason="the CGAL tool is not built (no CGAL >= 5.5 headers at install time: docs/cgal.md)",
)


@pytest.fixture(scope="module")
def sphere():
    return analytic.sphere(1.0, 40, 30)


@needs_cgal
def test_cgal_s_face_i_is_input_row_i(sphere):
    V, F = sphere
    faces = np.frombuffer(run_cgal("faces", V, F), "<i8").reshape(-1, 3)
    np.testing.assert_array_equal(faces, F)
    # rows shuffled and rotated: still row for row
    rng = np.random.default_rng(0)
    G = np.roll(F[rng.permutation(len(F))], 1, axis=1)
    np.testing.assert_array_equal(np.frombuffer(run_cgal("faces", V, G), "<i8").reshape(-1, 3), G)


@needs_cgal
def test_the_radius_is_half_cgal_s_denormalised_sdf(sphere):
    V, F = sphere
    radius, info = cgal_sdf(V, F, return_info=True)
    low, high = info["cgal_range"]
    np.testing.assert_allclose(radius, 0.5 * (low + info["cgal_values"] * (high - low)))
    assert info["cgal_values"].min() == 0.0 and info["cgal_values"].max() == 1.0
    # the unit sphere's diameter is 2; CGAL's cone of 120 degrees and its outlier removal
    # give a typical chord of about 1.5, a radius of about 0.75
    assert 0.6 < np.median(radius) < 1.0
    assert {"n", "k", "rays", "seconds", "seconds_rays", "degenerate",
            "filled_from_neighbours", "unfilled"} <= set(info)
    assert info["n"] is None and info["k"] is None and info["rays"] == 25 * len(F)
    raw = cgal_sdf(V, F, postprocess=False)
    assert np.all(np.isfinite(raw)) and 0.6 < np.median(raw) < 1.0
    # the post-processing smooths: it narrows the spread of the raw values
    assert np.std(radius) < np.std(raw)


@needs_cgal
def test_an_inside_out_mesh_is_reoriented_first(sphere):
    V, F = sphere
    with pytest.warns(UserWarning, match="inside-out"):
        flipped = cgal_sdf(V, F[:, ::-1])
    np.testing.assert_allclose(flipped, cgal_sdf(V, F))


def _square():
    V = np.array([[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0]], dtype=float)
    return V, np.array([[0, 1, 2], [0, 2, 3]])


@needs_cgal
@pytest.mark.parametrize(
    "case, message",
    [
        ("three facets on one edge", "is_polygon_soup_a_polygon_mesh"),
        ("a duplicate facet", "used by facets 0 and"),
        ("a flat open mesh", "gave no facet a value"),
    ],
)
def test_a_mesh_cgal_cannot_take_is_a_python_exception_with_cgal_s_reason(sphere, case, message):
    V, F = sphere
    if case == "three facets on one edge":
        a, b = F[0, 0], F[0, 1]
        V = np.vstack([V, [[5.0, 5.0, 5.0]]])
        F = np.vstack([F, [[b, a, len(V) - 1]]])
    elif case == "a duplicate facet":
        F = np.vstack([F, F[:1]])
    else:
        V, F = _square()
    with pytest.raises(CGALError, match=message) as caught:
        cgal_sdf(V, F)
    assert "\n" not in str(caught.value)


@needs_cgal
def test_an_open_mesh_gives_values_where_rays_meet_it(sphere):
    V, F = sphere
    # a cap of the sphere: the rays of facets near its top leave through the opening
    keep = V[F].mean(axis=1)[:, 2] > 0.6
    radius, info = cgal_sdf(V, F[keep], postprocess=False, return_info=True)
    assert info["no_value"] == np.count_nonzero(np.isnan(radius)) > 0
    assert np.count_nonzero(np.isfinite(radius)) > 0
    filled, info = cgal_sdf(V, F[keep], return_info=True)
    assert np.count_nonzero(np.isnan(filled)) == info["unfilled"]
    assert info["filled_from_neighbours"] + info["unfilled"] == info["no_value"]


@pytest.mark.parametrize(
    "kwargs, message",
    [({"rays": 0}, "rays must be an integer >= 1"), ({"cone_angle": 180.0}, "cone_angle"),
     ({"postprocess": "yes"}, "postprocess must be True or False")],
)
def test_bad_arguments_are_refused_with_one_line(sphere, kwargs, message):
    V, F = sphere
    with pytest.raises(ValueError, match=message):
        cgal_sdf(V, F, **kwargs)


def test_without_the_tool_the_error_says_what_to_install(sphere, monkeypatch, tmp_path):
    monkeypatch.setattr(cgal_run, "CGAL_TOOL", tmp_path / "absent")
    with pytest.raises(RuntimeError, match="apt-get install libcgal-dev") as caught:
        cgal_sdf(*sphere)
    assert "\n" not in str(caught.value)


def _fake_tool(tmp_path, body):
    tool = tmp_path / "tool"
    tool.write_text("#!/bin/sh\ncat > /dev/null\n" + body + "\n")
    tool.chmod(tool.stat().st_mode | stat.S_IEXEC)
    return tool


@pytest.mark.skipif(os.name != "posix", reason="a shell script stands in for the tool")
@pytest.mark.parametrize(
    "body, message",
    [
        ("echo 'warning: noise' >&2; echo 'error: CGAL precondition violated' >&2; exit 2",
         "^CGAL precondition violated$"),
        ("echo 'CGAL: terminate called' >&2; kill -SEGV $$", "died with SIGSEGV.*terminate"),
        ("exit 3", "exit status 3"),
    ],
)
def test_a_failing_or_crashing_tool_is_a_cgal_error(sphere, monkeypatch, tmp_path, body, message):
    monkeypatch.setattr(cgal_run, "CGAL_TOOL", _fake_tool(tmp_path, body))
    with warnings.catch_warnings(record=True) as seen, pytest.raises(CGALError, match=message):
        warnings.simplefilter("always")
        run_cgal("sdf", *sphere, (25, 2.0, 1))
    # CGAL's warnings are Python warnings
    assert [str(w.message) for w in seen] == (["noise"] if "warning:" in body else [])


@needs_cgal
@pytest.mark.parametrize("postprocess", [True, False])
def test_the_threads_give_cgal_s_one_thread_values_bit_for_bit(monkeypatch, postprocess):
    # an ellipsoid with an odd facet count, so the ranges of 2 and 3 threads are uneven, and its
    # shallow bottom cap, a dish whose facets cast their rays out of the opening: no value
    V, F = analytic.ellipsoid(0.5, 0.8, 1.0, 31, 23)
    bowl = F[V[F].mean(axis=1)[:, 2] < -0.85]
    for mesh in ((V, F), (V, bowl)):
        outputs = []
        for threads in (1, 2, 3, 64):
            monkeypatch.setenv("THICKNESS_THREADS", str(threads))
            values, info = cgal_sdf(*mesh, postprocess=postprocess, return_info=True)
            outputs.append((values, info["cgal_values"], info["cgal_range"], info["no_value"]))
        for values, cgal_values, cgal_range, no_value in outputs[1:]:
            np.testing.assert_array_equal(values, outputs[0][0])
            np.testing.assert_array_equal(cgal_values, outputs[0][1])
            assert cgal_range == outputs[0][2] and no_value == outputs[0][3]
    assert outputs[0][3] > 0  # the open copy did leave facets without a value
