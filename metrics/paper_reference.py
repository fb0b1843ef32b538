"""What the paper measured, on which meshes, and which of our mesh families are like them.

The reference the summary table and the report compare with (SPEC section 9 and the paper's
text): the paper's values per quantity and the meshes behind them, the families of our
meshes (:class:`Families`, from ``meshes.csv``), and the rows of ``robustness.csv`` that
enter a comparison (the methods sdf and t, without the floor rows).
"""

import re
from pathlib import Path

import pandas as pd

from pipeline.read_table import read_table

METHODS = ("sdf", "t")
#: The robustness rows of two independent seed sets of the undistorted mesh.
FLOOR = "floor"

#: Section 5.4 (Figure 17): the segments of delta_SDF and t on the paper's noisy Elephant, the
#: Elephant's facets and its noise amplitude.
PAPER_SEGMENTATION = {"segments": (44, 8), "facets": "89k", "noise": 0.03}
#: SPEC section 9: quantity -> (paper's delta_SDF, paper's t). Text, as the paper states it.
PAPER = {
    "sphere": ("~0.65", "~1"),
    "torus": ("~0.48, scattered", "~0.5"),
    "sphere_instability": ("~2.5%", "~1.6%"),
    "torus_instability": ("~3.0%", "~0.03%"),
    "database_instability": ("3.4%", "0.58%"),
    "grid_mean": ("worse on average", "better on average"),
    "grid_diagonal": ("better on the cigar diagonal", ""),
    "grid_sphere": ("", "better near the sphere"),
    "pose": ("16% (upper bound)", "11% (upper bound)"),
    "pose_median": ("~10% (mean over facets of one pose, Figure 11b; no median given)",
                    "~10% (mean over facets of one pose, Figure 11b; no median given)"),
    "noise": ("", "~0.5% (articulated), ~2% (U part)"),
    "smoothing": ("", "~3% (articulated), <0.2% (fish), >10% after 1 iteration (U)"),
    "soup": ("", "<=5% (articulated)"),
    "simplification": ("", "robust down to 5% of the edges"),
    "remeshing": ("", "0.23%"),
    "remeshing_local": ("", "~2%"),
    "scaling": ("", "<0.01%"),
    "segmentation": tuple(f"{n} segments" for n in PAPER_SEGMENTATION["segments"]),
    "time": ("~10 s", "~30 s"),
}
#: The paper's database, as its text names it.
DATABASE = "392-mesh database"
#: The levels of SPEC section 9's distortion rows: the noise amplitude s and the soup's shrink
#: ratio r they go up to, the fraction of the edges simplification goes down to, and the
#: Taubin iterations of the smoothing row.
PAPER_LEVELS = {"noise": 0.001, "soup": 0.3, "simplification": 0.05, "smoothing": 20}
#: What the paper says around its figures beyond SPEC section 9's quantities (the captions
#: quote it): the k sweep of Figure 5 (at sampling density n_tilde), the bound of t's
#: instability over the database (Figure 9a), the noise amplitude beyond which t's error grows
#: fast (Figure 12), the change of t's segment count under smoothing (Figure 18), and the
#: machine behind the times and how much slower t is.
PAPER_FIGURES = {
    "k_sweep": {"n": "1e5", "small_k": "5", "large_k": "5,000"},
    "instability_bound": "<3%",
    "noise_growth": ">0.5%",
    "segment_change": {"change": "~2%", "iterations": 50},
    "hardware": "8 cores, 2.93 GHz",
    "slowdown": "2 to 5 times",
}

_TABLE2_ARTICULATED = "Table 2 articulated meshes: Elephant, Fish, Giraffe, Armadillo"
_TABLE2_U = "Table 2 mechanical part: the U"
_DATABASE = f"its {DATABASE} (articulated, non-articulated and mechanical shapes)"
_ELEPHANT_POSES = "a pose series of the Elephant (85k facets)"
_FACE = "a face with a hat (one organic mesh)"
_GRID = "81 ellipsoids (lambda, mu, 1), lambda and mu in 0.2 ... 1"

#: Quantity -> the paper's meshes behind it, per family: family -> ((delta_SDF, t), meshes).
#: A family's values are the part of PAPER that the paper states for that family.
PAPER_SOURCES = {
    "sphere": {"analytic": (PAPER["sphere"], "unit sphere, 1,740 facets")},
    "torus": {"analytic": (PAPER["torus"], "torus (2.0, 0.5), 3,200 facets")},
    "sphere_instability": {"analytic": (PAPER["sphere_instability"],
                                        "unit sphere, 1,740 facets")},
    "torus_instability": {"analytic": (PAPER["torus_instability"],
                                       "torus (2.0, 0.5), 3,200 facets")},
    "database_instability": {
        "database": (PAPER["database_instability"], _DATABASE),
        "articulated": (("~3%", "~0.5%"), ("the articulated meshes of its database (Figure 9a: "
                                           "all around t 0.5%, delta_SDF 3%)")),
        "mechanical": (("close to t's (near the diagonal)", ">2% (an outlier)"),
                       "the U part in its database (Figure 9a)")},
    "grid_mean": {"analytic": (PAPER["grid_mean"], _GRID)},
    "grid_diagonal": {"analytic": (PAPER["grid_diagonal"], _GRID)},
    "grid_sphere": {"analytic": (PAPER["grid_sphere"], _GRID)},
    "pose": {"articulated": (PAPER["pose"], _ELEPHANT_POSES)},
    "pose_median": {"articulated": (PAPER["pose_median"], _ELEPHANT_POSES)},
    "noise": {"articulated": (("", "~0.5%"), _TABLE2_ARTICULATED),
              "mechanical": (("", "~2%"), _TABLE2_U)},
    "smoothing": {"articulated": (("", "~3% (Elephant, Armadillo, Giraffe), <0.2% (Fish)"),
                                  _TABLE2_ARTICULATED),
                  "mechanical": (("", ">10% after 1 iteration"), _TABLE2_U)},
    "soup": {"articulated": (("", "<=5%"), _TABLE2_ARTICULATED),
             "mechanical": (("", ""), _TABLE2_U + " (its curve is inconsistent; no figure)")},
    "simplification": {
        "articulated": (("", "robust down to 5% of the edges"),
                        "Table 2: Armadillo, Fish, Giraffe (the Elephant breaks down earlier)"),
        "mechanical": (("", "breaks down before 5% of the edges"), _TABLE2_U)},
    "remeshing": {"organic": (PAPER["remeshing"], _FACE)},
    "remeshing_local": {"organic": (PAPER["remeshing_local"], _FACE)},
    "scaling": {"database": (PAPER["scaling"], _DATABASE)},
    "segmentation": {"articulated": (
        PAPER["segmentation"], (f"the Elephant ({PAPER_SEGMENTATION['facets']} facets) with "
                                f"{PAPER_SEGMENTATION['noise']:.0%} noise"))},
}

#: Our family -> the paper's families it is like. Our organic meshes (fish, armadillo, the
#: lion's poses) stand for the paper's articulated ones; "real" (unclassified) is like none.
MATCHES = {"analytic": ("analytic",), "organic": ("articulated", "organic"),
           "articulated": ("articulated",), "mechanical": ("mechanical",)}
#: Group labels in the order rows are written; other families follow in order of appearance.
GROUP_ORDER = ("analytic", "organic", "articulated", "U part", "mechanical", "real")
#: Our meshes that are the paper's own (SOURCES.md: u.off is the U of the paper's Table 2).
PAPER_OWN = {"u": "U part"}


class Families:
    """The family of each of our meshes, from ``meshes.csv``.

    Parameters
    ----------
    meshes : pandas.DataFrame or str or Path, optional
        ``meshes.csv``: its ``family`` column ("analytic", or what the config's
        ``mesh_families`` says of a real mesh, default "real"). Without the column a mesh is
        analytic if its ``kind`` is, else "real".
    analytic : iterable of str
        Meshes known to be analytic, for meshes ``meshes`` does not name (without it: the
        meshes of ``accuracy.csv``, which has rows for analytic meshes only).
    """

    def __init__(self, meshes=None, analytic=()):
        if meshes is not None and not isinstance(meshes, pd.DataFrame):
            meshes = read_table(meshes)
        self._family, self._group = {}, {}
        self._analytic = set(analytic)
        if meshes is None:
            return
        for row in meshes.to_dict("records"):
            family = row.get("family")
            if not isinstance(family, str) or not family:
                family = "analytic" if row.get("kind") == "analytic" else "real"
            name = str(row["mesh"])
            self._family[name] = family
            source = row.get("source")
            stem = Path(source).stem.lower() if isinstance(source, str) and source else ""
            own = PAPER_OWN.get(name.lower()) or PAPER_OWN.get(stem)
            self._group[name] = own if own and family == "mechanical" else family

    def family(self, mesh):
        """"analytic", "organic", "mechanical", "real"... of ``mesh``."""
        if mesh in self._family:
            return self._family[mesh]
        return "analytic" if mesh in self._analytic else "real"

    def group(self, mesh):
        """The label of the rows ``mesh`` counts in: its family, or "U part" for the U."""
        return self._group.get(mesh) or self.family(mesh)

    def split(self, frame):
        """``[(label, family, meshes, rows)]``: the rows of ``frame`` per group of meshes, in
        GROUP_ORDER (meshes in order of appearance)."""
        if frame is None or not len(frame):
            return []
        meshes = list(dict.fromkeys(frame["mesh"]))
        seen = list(dict.fromkeys(self.group(m) for m in meshes))
        labels = sorted(seen, key=lambda g: (GROUP_ORDER.index(g) if g in GROUP_ORDER
                                             else len(GROUP_ORDER), seen.index(g)))
        out = []
        for label in labels:
            members = [m for m in meshes if self.group(m) == label]
            out.append((label, self.family(members[0]), members,
                        frame[frame["mesh"].isin(members)]))
        return out


def in_words(value):
    """A value of :data:`PAPER` in words: "~2%" -> "about 2%", "<0.2%" -> "below 0.2%",
    "<=5%" -> "at most 5%", ">10%" -> "above 10%"."""
    for sign, word in (("~", "about "), ("<=", "at most "), ("<", "below "), (">", "above ")):
        value = re.sub(rf"(?<![\w.]){re.escape(sign)}(?=\d)", word, value)
    return value


def benchmark_rows(robustness):
    """The rows of ``robustness.csv`` behind the summary: methods sdf and t, no floor rows."""
    rob = robustness
    return rob[rob["method"].isin(METHODS) & (rob["distortion"] != FLOOR)]


def floor_rows(robustness):
    """The floor rows (two independent seed sets of the undistorted mesh) of sdf and t."""
    rob = robustness
    return rob[rob["method"].isin(METHODS) & (rob["distortion"] == FLOOR)]


def floors(floor, meshes):
    """Method -> mean floor R (fraction) over ``meshes`` (absent if not measured)."""
    part = floor[floor["mesh"].isin(list(meshes))]
    out = {}
    for method in METHODS:
        values = part.loc[part["method"] == method, "value"].dropna()
        if len(values):
            out[method] = float(values.mean())
    return out


def paper_source(key, family):
    """``(paper family, (delta_SDF, t), meshes)`` the paper states for our ``family``, or
    None when the paper has no meshes of that family behind ``key``."""
    sources = PAPER_SOURCES.get(key, {})
    for paper_family in MATCHES.get(family, ()):
        if paper_family in sources:
            return (paper_family, *sources[paper_family])
    return None


def _headline(key):
    """The paper's sources of ``key`` as a whole: its database when it has one (the families
    are then parts of it), else every family's."""
    sources = PAPER_SOURCES.get(key, {})
    return {"database": sources["database"]} if "database" in sources else sources


def paper_meshes(key):
    """All the paper's meshes behind ``key``, one line."""
    return "; ".join(meshes for _, meshes in _headline(key).values())


def paper_families(key):
    """What the paper measured ``key`` on, e.g. "articulated and mechanical meshes"."""
    names = list(_headline(key))
    if names == ["database"]:
        return f"its {DATABASE}"
    return " and ".join(names) + " meshes" if names else "no meshes"


def mesh_list(meshes, limit=12):
    """Mesh names, one line; long lists as a count and their ends."""
    meshes = list(meshes)
    if len(meshes) <= limit:
        return ", ".join(meshes)
    return f"{len(meshes)} meshes: {', '.join(meshes[:3])}, ..., {meshes[-1]}"
