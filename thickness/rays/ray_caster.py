"""First-hit and occlusion ray casting with Embree, shared by both estimators.

The rays run in the compiled core (``thickness/core``, Rust), on its own threads with the
GIL released; it loads the Embree 4 library of embreex's wheel (``embree_library``).
"""

import numpy as np

from thickness.rays.embree_library import embree_library
from thickness.rays.thread_count import thread_count
from thickness.rays.tolerances import (
    FLOAT32_ERROR,
    GRAZING_COSINE,
    MAX_RECASTS,
    OWN_PLANE_CLEARANCE,
    RAY_EPSILON,
)

#: Embree's "no limit" ray length, in the caster's unit-diagonal coordinates: a sentinel, not a
#: tolerance, the same as the core's ``UNLIMITED`` (``thickness/core/src/caster.rs``).
UNLIMITED = 1e30


def _compiled_core():
    """The compiled core, with Embree loaded: imported at the first caster, so that importing
    this module (and the estimators' registry) loads no compiled code."""
    from thickness import _core

    _core.load_embree(embree_library())
    return _core


class RayCaster:
    """First hits and occlusion of rays against one triangle mesh.

    Embree works in float32, so rays are cast in *local* coordinates: centred on the
    bounding box and divided by its diagonal ``b``. The relative precision is then the same
    at every scale and position, which keeps the estimators scale- and
    translation-equivariant. Methods named ``*_local`` take and return local coordinates
    and lengths (in units of ``b``).

    Parameters
    ----------
    V : (nv, 3) float
    F : (nf, 3) int
    threads : int, optional
        Worker threads of the core. Default: :func:`thickness.rays.thread_count.thread_count`.
    coherent : bool
        Cast the cone stages' rays and run the searches in Morton order of their origins
        (the default; same values, faster on meshes whose facet order is not spatially
        coherent). False keeps the callers' order (for the benchmark).
    inward : (nf, 3) float, optional
        The facets' unit inward normals, which :meth:`sdf_cone_means_local` checks its hits
        against. The core keeps each beside its facet's plane, so a hit reads both from one
        cache line.

    Attributes
    ----------
    diagonal : float
        ``b``, the bounding-box diagonal.
    core : thickness._core.Caster
        The compiled caster (``robust_distance`` calls it directly).
    """

    def __init__(self, V, F, threads=None, coherent=True, inward=None):
        core = _compiled_core()
        V = np.asarray(V, dtype=np.float64)
        lower, upper = V.min(axis=0), V.max(axis=0)
        self.centre = 0.5 * (lower + upper)
        self.diagonal = float(np.linalg.norm(upper - lower))
        if not self.diagonal > 0:
            raise ValueError("the mesh has a zero bounding box: all vertices coincide")
        self._vertices = np.ascontiguousarray(V)
        self._local_vertices = np.ascontiguousarray(self.local(V))
        self._triangles = np.ascontiguousarray(F, dtype=np.int64)
        self.threads = threads or thread_count()
        # The core sets up, per facet and in parallel, the float64 planes hit distances come
        # from (not Embree's float32 ones) and the float32 triangles Embree holds, with their
        # planes and a corner each: enough to tell a ray start's height above its own facet
        # to a few 1e-9 of b.
        self.core = core.Caster(
            self._local_vertices,
            self._triangles,
            tolerances=core.Tolerances(
                ray_epsilon=RAY_EPSILON,
                grazing_cosine=GRAZING_COSINE,
                max_recasts=MAX_RECASTS,
                own_plane_clearance=OWN_PLANE_CLEARANCE,
                float32_error=FLOAT32_ERROR,
            ),
            threads=self.threads,
            coherent=bool(coherent),
            inward=None if inward is None else _rows(inward),
        )

    @property
    def corners(self):
        """``(nf * 9,) float32``: the float32 triangles Embree holds, in local coordinates."""
        return np.ascontiguousarray(
            self._local_vertices[self._triangles].astype(np.float32).reshape(-1))

    @property
    def rays_cast(self):
        """Rays sent to Embree so far, re-casts included."""
        return self.core.rays_cast

    @property
    def occlusion_rays(self):
        """How many of them were occlusion (any-hit) queries."""
        return self.core.occlusion_rays

    def close(self):
        """Release the core's caster (its scene; the core keeps its threads for the next)."""
        self.core = None

    def __enter__(self):
        return self

    def __exit__(self, *exc_info):
        self.close()

    def local(self, points):
        """Points in local coordinates, ``(P - centre) / b``."""
        return (np.asarray(points, dtype=np.float64) - self.centre) / self.diagonal

    def first_hit(self, origins, directions, ignore=None, max_length=None):
        """Length and facet of the first hit of every ray, in the mesh's own units.

        Hits closer than ``RAY_EPSILON * b`` to the origin, and hits of the facet
        ``ignore[i]`` (the facet the origin lies on), are skipped.

        Parameters
        ----------
        origins : (n, 3) float
        directions : (n, 3) float
            Unit directions.
        ignore : (n,) int, optional
            Facet to skip for each ray (-1 for none).
        max_length : (n,) float, optional
            Hits beyond this length do not count.

        Returns
        -------
        length : (n,) float64
            Distance to the first hit, ``inf`` where the ray hits nothing.
        facet : (n,) int64
            Index of the facet hit, -1 where nothing is hit.
        """
        limit = None if max_length is None else np.asarray(max_length) / self.diagonal
        length, facet = self.first_hit_local(self.local(origins), directions, ignore, limit)
        return length * self.diagonal, facet

    def first_hit_local(self, origins, directions, ignore=None, limit=None):
        """:meth:`first_hit` in local coordinates (``limit`` too)."""
        origins, directions = _rows(origins), _rows(directions)
        count = len(origins)
        ignore = _facets(ignore, count)
        limit = np.full(count, UNLIMITED) if limit is None else _values(limit, count)
        return self.core.first_hit(origins, directions, ignore, limit)

    def cast_order(self, origins):
        """The order the cone stages and searches cast from ``origins`` in.

        Parameters
        ----------
        origins : (n, 3) float
            In local coordinates.

        Returns
        -------
        (n,) int64
            Their Morton order (ties by index), or ``arange(n)`` when the caster was built
            with ``coherent=False``.
        """
        return self.core.cast_order(_rows(origins))

    def cone_minimum_local(self, origins, normals, frames, lam, theta, ignore, rows=None,
                           in_order=False):
        """Shortest first hit (local length) of each origin's cone of rays, unlimited.

        The rays are those :func:`thickness.rays.cone_directions.directions_from_draws` makes of
        the same arguments, built in the core one by one with the same arithmetic.

        Parameters
        ----------
        origins : (n, 3) float
        normals : (n, 3) float
            Unit cone axes.
        frames : tuple of two (n, 3) float
            Their tangents ``(x, y)``.
        lam, theta : (m, r) float
            The draws of :func:`thickness.rays.cone_directions.cone_draws`, ``r`` rays per cone.
        ignore : (n,) int
        rows : (m,) int, optional
            The origins to cast from (default: all, ``m = n``), read in place.
        in_order : bool
            Cast the cones in the order of ``rows`` (origins laid out in :meth:`cast_order`,
            ``rows`` increasing, so the core reads them in sequence), instead of in Morton
            order of their origins. The values are the same.

        Returns
        -------
        (m,) float64
            ``inf`` where every ray of the cone misses.
        """
        origins = _rows(origins)
        rows = np.arange(len(origins)) if rows is None else rows
        return self.core.cone_minimum(
            origins, _cones(normals, frames, lam, theta), _facets(ignore, len(origins)),
            np.ascontiguousarray(rows, dtype=np.int64), bool(in_order),
        )

    def sdf_cone_means_local(self, origins, normals, frames, lam, theta, facets, outliers):
        """The outlier-robust mean length (mesh units) of each facet's δ_SDF rays.

        Facet ``i`` casts its normal ray and the rays :func:`thickness.rays.cone_directions.
        directions_from_draws` makes of its draws, built in the core one by one with the
        same arithmetic; a ray counts when the facet it hits faces it (its inward normal,
        given to the caster as ``inward``, points against the ray).

        Parameters
        ----------
        origins : (n, 3) float
            In local coordinates.
        normals : (n, 3) float
            Unit inward normals, the cone axes.
        frames : tuple of two (n, 3) float
        lam, theta : (n, r) float
            The draws of the rays besides the normal one.
        facets : (n,) int
            The facet of each origin (its own hits are skipped).
        outliers : {"deviation", "mad"}

        Returns
        -------
        (n,) float64
            NaN where no ray counts.
        """
        return self.core.sdf_cone_means(
            _rows(origins), _cones(normals, frames, lam, theta), _facets(facets, len(origins)),
            self.diagonal, outliers,
        )

    def segments_clear_local(self, origins, offsets, ignore=None):
        """Whether each open segment ``(o, o + offset)`` meets the surface nowhere.

        Hits of the facet ``ignore[i]`` and hits within ``RAY_EPSILON * b`` of either end
        do not count. A cheap occlusion query settles most segments. An occluded one is
        cast again as a first-hit ray, to skip the origin's own facet, only when its float32
        start lies within ``OWN_PLANE_CLEARANCE`` of that facet's plane or heads towards it;
        anywhere else Embree cannot have hit the own facet.

        Parameters
        ----------
        origins, offsets : (n, 3) float
            In local coordinates.
        ignore : (n,) int, optional

        Returns
        -------
        (n,) bool
        """
        origins = _rows(origins)
        return self.core.segments_clear(origins, _rows(offsets), _facets(ignore, len(origins)))

    def nearest_points(self, points, bounds):
        """The point of the mesh nearest to each point, in the mesh's own units.

        Embree visits the facets whose bounds come within ``bounds[i]`` (with a margin over
        its float32 rounding) of ``points[i]``, nearest first, and each facet's closest point
        is computed in float64 from the mesh's own vertices; where no facet is that near,
        every facet is looked at. A tie in distance goes to the lower facet.

        Parameters
        ----------
        points : (n, 3) float
        bounds : (n,) float
            A distance within which the nearest point lies (an upper bound that prunes).

        Returns
        -------
        distance : (n,) float64
        facet : (n,) int64
            The facet of the nearest point.
        nearest : (n, 3) float64
        """
        points = _rows(points)
        squared, facet, nearest = self.core.nearest_points(
            self._vertices, self._triangles, tuple(self.centre), self.diagonal, points,
            _values(bounds, len(points)))
        return np.sqrt(squared), facet, nearest.reshape(-1, 3)


def _rows(points):
    return np.ascontiguousarray(points, dtype=np.float64).reshape(-1, 3)


def _cones(normals, frames, lam, theta):
    """The core's cones of rays: ``(normals, x, y, lam, theta)``, contiguous float64."""
    x, y = frames
    return (_rows(normals), _rows(x), _rows(y), np.ascontiguousarray(lam, dtype=np.float64),
            np.ascontiguousarray(theta, dtype=np.float64))


def _facets(facets, count):
    if facets is None:
        return np.full(count, -1, dtype=np.int64)
    return np.ascontiguousarray(facets, dtype=np.int64)


def _values(values, count):
    values = np.ascontiguousarray(values, dtype=np.float64)
    return np.full(count, values) if values.ndim == 0 else values
