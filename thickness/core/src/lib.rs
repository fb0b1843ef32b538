//! `thickness._core`: the ray stages of both estimators and Algorithm 3, on their own
//! threads with the GIL released.
//!
//! This file is the Python module: its functions and classes, and the marshalling of their
//! arguments (numpy arrays read in place as Rust slices, checked once here); it is the only
//! code that knows Python. Every computation is a kernel of another module, run on a worker
//! pool ([`Pool`]) with the GIL released:
//!
//! - `parallel.rs`: the worker pools, the cone rays built from their draws, the map in a
//!   chosen order; `stages.rs`: the caster's stages over many rays, built on them;
//! - `caster.rs`: first hits and segment visibility, one ray at a time, with the per-facet
//!   records of `facets.rs`, against Embree (`embree.rs`, loaded at run time);
//!   `replay.rs`: the benchmark's bare replay of the rays Embree was sent;
//! - `sdf.rs`: δ_SDF's robust means, neighbourhood, filling and smoothing;
//!   `point_tree.rs` and `robust_distance.rs`: Algorithm 3's k-d tree and one query;
//!   `morton.rs`: the Morton order rays are cast in; `nearest.rs`: the point of the mesh
//!   nearest to a point (the inscribed sphere).
//!
//! Its callers: `thickness/rays/ray_caster.py` (the caster), `thickness/estimators/t/
//! robust_distance.py` (the point tree and Algorithm 3), `thickness/estimators/sdf/`
//! (δ_SDF's stages after its rays), `thickness/bench/__main__.py` (the bare replay).

mod caster;
mod embree;
mod facets;
mod morton;
mod nearest;
mod parallel;
mod point_tree;
mod replay;
mod robust_distance;
mod sdf;
mod stages;

use caster::{Caster as CoreCaster, Tolerances};
use numpy::{PyArray1, PyReadonlyArray1, PyReadonlyArray2};
use parallel::Pool;
use pyo3::exceptions::{PyRuntimeError, PyValueError};
use pyo3::prelude::*;
use pyo3::pybacked::PyBackedStr;
use sdf::{MeanScratch, Outliers, Smoothing};
use stages::{Cones, Queries, Rays};
use std::sync::atomic::{AtomicU64, Ordering};
use std::sync::Arc;

// ---------------------------------------------------------------------------------------
// Marshalling

fn value_error(message: impl Into<String>) -> PyErr {
    PyValueError::new_err(message.into())
}

fn runtime_error(message: String) -> PyErr {
    PyRuntimeError::new_err(message)
}

/// The pool of `threads` threads.
fn pool(threads: usize) -> PyResult<Arc<Pool>> {
    Pool::with_threads(threads).map_err(runtime_error)
}

/// The rows of a C-contiguous `(n, 3)` float64 array, read in place.
fn rows3<'a>(array: &'a PyReadonlyArray2<'_, f64>, name: &str) -> PyResult<&'a [[f64; 3]]> {
    let shape = array.as_array().shape().to_vec();
    if shape[1] != 3 {
        return Err(value_error(format!(
            "{name} must have shape (n, 3), got {shape:?}"
        )));
    }
    let flat = array
        .as_slice()
        .map_err(|_| value_error(format!("{name} must be C-contiguous")))?;
    let (rows, rest) = flat.as_chunks::<3>();
    debug_assert!(rest.is_empty() && rows.len() == shape[0]);
    Ok(rows)
}

/// The `n` values of a C-contiguous 1-d array, read in place.
fn slice<'a, T: numpy::Element>(
    array: &'a PyReadonlyArray1<'_, T>,
    name: &str,
    n: usize,
) -> PyResult<&'a [T]> {
    let values = array
        .as_slice()
        .map_err(|_| value_error(format!("{name} must be C-contiguous")))?;
    if values.len() != n {
        return Err(value_error(format!(
            "{name} must hold {n} values, got {}",
            values.len()
        )));
    }
    Ok(values)
}

/// The values of a C-contiguous 1-d array, read in place.
fn contiguous<'a, T: numpy::Element>(
    array: &'a PyReadonlyArray1<'_, T>,
    name: &str,
) -> PyResult<&'a [T]> {
    array
        .as_slice()
        .map_err(|_| value_error(format!("{name} must be C-contiguous")))
}

/// The corners of an `(nf, 3)` int64 array of triangles, each checked to lie in
/// `[0, vertex_count)`.
fn triangles_of(array: &PyReadonlyArray2<'_, i64>, vertex_count: usize) -> PyResult<Vec<[u32; 3]>> {
    let view = array.as_array();
    if view.shape()[1] != 3 {
        return Err(value_error("triangles must have shape (nf, 3)"));
    }
    view.rows()
        .into_iter()
        .map(|r| {
            let corner = |c: usize| {
                u32::try_from(r[c])
                    .ok()
                    .filter(|&v| (v as usize) < vertex_count)
                    .ok_or_else(|| value_error("triangle corners must lie in [0, vertex_count)"))
            };
            Ok([corner(0)?, corner(1)?, corner(2)?])
        })
        .collect()
}

/// δ_SDF's outlier rule, named as `thickness.sdf`'s `outliers` argument names it.
impl<'py> FromPyObject<'py> for Outliers {
    fn extract_bound(object: &Bound<'py, PyAny>) -> PyResult<Self> {
        match &*object.extract::<PyBackedStr>()? {
            "deviation" => Ok(Outliers::Deviation),
            "mad" => Ok(Outliers::Mad),
            other => Err(value_error(format!(
                "outliers must be 'deviation' or 'mad', not '{other}'"
            ))),
        }
    }
}

/// δ_SDF's smoothing, `(iterations, spatial weight)`.
impl<'py> FromPyObject<'py> for Smoothing {
    fn extract_bound(object: &Bound<'py, PyAny>) -> PyResult<Self> {
        let (iterations, spatial) = object.extract()?;
        Ok(Smoothing {
            iterations,
            spatial,
        })
    }
}

/// The arrays of cones of rays, `(normals, x, y, lam, theta)`: the frames of the origins,
/// each `(n, 3)`, and the draws of the cones, both `(cones, rays)` ([`Cones`]).
#[derive(FromPyObject)]
struct ConeArrays<'py>(
    PyReadonlyArray2<'py, f64>,
    PyReadonlyArray2<'py, f64>,
    PyReadonlyArray2<'py, f64>,
    PyReadonlyArray2<'py, f64>,
    PyReadonlyArray2<'py, f64>,
);

impl ConeArrays<'_> {
    /// The cones, read in place: frames of `origins` origins, draws of `cones` cones.
    fn cones(&self, origins: usize, cones: usize) -> PyResult<Cones<'_>> {
        let ConeArrays(normals, x, y, lam, theta) = self;
        let frame = [rows3(normals, "normals")?, rows3(x, "x")?, rows3(y, "y")?];
        if frame.iter().any(|rows| rows.len() != origins) {
            return Err(value_error("normals, x and y must have one row per origin"));
        }
        let rays = lam.as_array().shape()[1];
        if rays == 0
            || theta.as_array().shape() != [cones, rays]
            || lam.as_array().shape()[0] != cones
        {
            return Err(value_error(format!(
                "lam and theta must both have shape ({cones}, rays), rays >= 1"
            )));
        }
        let contiguous = || value_error("lam and theta must be C-contiguous");
        let [normals, x, y] = frame;
        Ok(Cones {
            normals,
            x,
            y,
            rays,
            lam: lam.as_slice().map_err(|_| contiguous())?,
            theta: theta.as_slice().map_err(|_| contiguous())?,
        })
    }
}

/// The arrays of Algorithm 3's queries, `(points, normals, facets, bound)` ([`Queries`]).
#[derive(FromPyObject)]
struct QueryArrays<'py>(
    PyReadonlyArray2<'py, f64>,
    PyReadonlyArray2<'py, f64>,
    PyReadonlyArray1<'py, i64>,
    PyReadonlyArray1<'py, f64>,
);

impl QueryArrays<'_> {
    fn queries(&self) -> PyResult<Queries<'_>> {
        let QueryArrays(points, normals, facets, bound) = self;
        let points = rows3(points, "queries")?;
        let nq = points.len();
        let normals = rows3(normals, "normals")?;
        if normals.len() != nq {
            return Err(value_error("queries and normals must have the same length"));
        }
        Ok(Queries {
            points,
            normals,
            facets: slice(facets, "facets", nq)?,
            bound: slice(bound, "bound", nq)?,
        })
    }
}

// ---------------------------------------------------------------------------------------
// The caster and the point tree

/// The tolerances of `thickness/rays/tolerances.py`, one keyword per constant of the same
/// name, for the caster.
#[pyclass(frozen, name = "Tolerances", module = "thickness._core")]
struct PyTolerances(Tolerances);

#[pymethods]
impl PyTolerances {
    #[new]
    #[pyo3(signature = (*, ray_epsilon, grazing_cosine, max_recasts, own_plane_clearance, float32_error))]
    fn new(
        ray_epsilon: f64,
        grazing_cosine: f64,
        max_recasts: usize,
        own_plane_clearance: f64,
        float32_error: f64,
    ) -> PyTolerances {
        PyTolerances(Tolerances {
            ray_epsilon,
            grazing_cosine,
            max_recasts,
            own_plane_clearance,
            float32_error,
        })
    }
}

/// The ray caster of one mesh, in local (unit-diagonal) coordinates.
#[pyclass(frozen, module = "thickness._core")]
struct Caster {
    core: CoreCaster,
    pool: Arc<Pool>,
    rays: AtomicU64,
    occlusion_rays: AtomicU64,
}

/// Two arrays returned together.
type ArrayPair<'py, A, B> = (Bound<'py, PyArray1<A>>, Bound<'py, PyArray1<B>>);

/// The per-facet records of [`Caster::facet_records`].
type FacetRecords<'py> = (
    Bound<'py, PyArray1<f64>>,
    Bound<'py, PyArray1<f64>>,
    Bound<'py, PyArray1<f32>>,
    Bound<'py, PyArray1<f32>>,
    Bound<'py, PyArray1<f32>>,
);

impl Caster {
    /// Run `work` on the pool with the GIL released, then collect the threads' ray counts
    /// (and their ray logs, if recording).
    fn run<T: Send>(&self, py: Python<'_>, work: impl FnOnce(&CoreCaster) -> T + Send) -> T {
        py.allow_threads(|| {
            self.pool.exclusive(|threads| {
                let result = threads.install(|| work(&self.core));
                for [rays, occlusion_rays] in threads.broadcast(|_| caster::take_ray_counts()) {
                    self.rays.fetch_add(rays, Ordering::Relaxed);
                    self.occlusion_rays
                        .fetch_add(occlusion_rays, Ordering::Relaxed);
                }
                replay::collect(threads);
                result
            })
        })
    }
}

#[pymethods]
impl Caster {
    /// The caster of the mesh `(vertices, triangles)`, `vertices` in local coordinates:
    /// its per-facet records ([`facets::facet_records`]) and Embree's scene of its float32
    /// triangles. `tolerances`: a `Tolerances`; `coherent`: cast the rays of the cone
    /// stages and the searches in Morton order of their origins; `inward`: the facets'
    /// unit inward normals, for δ_SDF.
    #[new]
    #[pyo3(signature = (vertices, triangles, *, tolerances, threads, coherent = true, inward = None))]
    fn new(
        py: Python<'_>,
        vertices: PyReadonlyArray2<'_, f64>,
        triangles: PyReadonlyArray2<'_, i64>,
        tolerances: &Bound<'_, PyTolerances>,
        threads: usize,
        coherent: bool,
        inward: Option<PyReadonlyArray2<'_, f64>>,
    ) -> PyResult<Caster> {
        let tolerances = tolerances.get().0;
        let vertices = rows3(&vertices, "vertices")?;
        let triangles = triangles_of(&triangles, vertices.len())?;
        let inward = inward.as_ref().map(|i| rows3(i, "inward")).transpose()?;
        if inward.is_some_and(|i| i.len() != triangles.len()) {
            return Err(value_error("inward must have one row per triangle"));
        }
        let pool = pool(threads)?;
        let (facets, scene) = py.allow_threads(|| {
            pool.install(|| {
                let facets = facets::facet_records(vertices, &triangles, inward, &tolerances);
                // the float32 corners rounded again rather than kept: no array of the
                // mesh's size between the records and Embree's buffers
                let scene = embree::Scene::new(triangles.len(), |f| {
                    facets::corners32(vertices, &triangles[f])
                });
                (facets, scene)
            })
        });
        let core = CoreCaster {
            scene: scene.map_err(runtime_error)?,
            facets,
            tolerances,
            coherent,
        };
        Ok(Caster {
            core,
            pool,
            rays: AtomicU64::new(0),
            occlusion_rays: AtomicU64::new(0),
        })
    }

    /// The per-facet records, for the tests: `(plane_normal, plane_offset, normal32,
    /// corner32, clearance)`, flat (the vectors' three components in a row).
    fn facet_records<'py>(&self, py: Python<'py>) -> FacetRecords<'py> {
        let facets = &self.core.facets;
        (
            PyArray1::from_iter(py, facets.hit.iter().flat_map(|h| h.normal)),
            PyArray1::from_iter(py, facets.hit.iter().map(|h| h.offset)),
            PyArray1::from_iter(py, facets.normal32.iter().flatten().copied()),
            PyArray1::from_iter(py, facets.corner32.iter().flatten().copied()),
            PyArray1::from_slice(py, &facets.clearance),
        )
    }

    /// Rays sent to Embree so far (re-casts included), and the occlusion rays among them.
    #[getter]
    fn rays_cast(&self) -> u64 {
        self.rays.load(Ordering::Relaxed)
    }

    #[getter]
    fn occlusion_rays(&self) -> u64 {
        self.occlusion_rays.load(Ordering::Relaxed)
    }

    /// The order the stages cast from `points` in: their Morton order, or their own order
    /// when the caster is not coherent (`(n,) int64`, [`morton::cast_order`]).
    fn cast_order<'py>(
        &self,
        py: Python<'py>,
        points: PyReadonlyArray2<'py, f64>,
    ) -> PyResult<Bound<'py, PyArray1<i64>>> {
        let points = rows3(&points, "points")?;
        let order = self.run(py, |core| morton::cast_order(points, core.coherent));
        Ok(PyArray1::from_iter(py, order.into_iter().map(i64::from)))
    }

    /// First hit of every ray (local coordinates): `(length (n,) f64, facet (n,) i64)`
    /// ([`stages::first_hits`]).
    fn first_hit<'py>(
        &self,
        py: Python<'py>,
        origins: PyReadonlyArray2<'py, f64>,
        directions: PyReadonlyArray2<'py, f64>,
        ignore: PyReadonlyArray1<'py, i64>,
        limit: PyReadonlyArray1<'py, f64>,
    ) -> PyResult<ArrayPair<'py, f64, i64>> {
        let origins = rows3(&origins, "origins")?;
        let n = origins.len();
        let directions = rows3(&directions, "directions")?;
        if directions.len() != n {
            return Err(value_error(
                "origins and directions must have the same length",
            ));
        }
        let rays = Rays {
            origins,
            directions,
            ignore: slice(&ignore, "ignore", n)?,
            limit: slice(&limit, "limit", n)?,
        };
        let (length, facet) = self.run(py, |core| stages::first_hits(core, &rays));
        Ok((
            PyArray1::from_vec(py, length),
            PyArray1::from_vec(py, facet),
        ))
    }

    /// The shortest first hit (local length) of the cones of the samples `rows`, unlimited
    /// ([`stages::cone_minima`]).
    ///
    /// `cones`: `(normals, x, y, lam, theta)`, the frames of every origin and the draws of
    /// the samples' cones, `(len(rows), rays)` each. The samples' arrays are read where they
    /// are (the rounds of Algorithm 2 cast fewer and fewer of them), so no copy of them is
    /// made. `in_order`: cast the cones in the order of `rows` (the caller laid its samples
    /// out in [`Caster::cast_order`]), else in Morton order of their origins.
    #[pyo3(signature = (origins, cones, ignore, rows, in_order = false))]
    fn cone_minimum<'py>(
        &self,
        py: Python<'py>,
        origins: PyReadonlyArray2<'py, f64>,
        cones: ConeArrays<'py>,
        ignore: PyReadonlyArray1<'py, i64>,
        rows: PyReadonlyArray1<'py, i64>,
        in_order: bool,
    ) -> PyResult<Bound<'py, PyArray1<f64>>> {
        let origins = rows3(&origins, "origins")?;
        let n = origins.len();
        let ignore = slice(&ignore, "ignore", n)?;
        let rows = contiguous(&rows, "rows")?;
        if rows.iter().any(|&r| r < 0 || r as usize >= n) {
            return Err(value_error("rows must index the origins"));
        }
        let cones = cones.cones(n, rows.len())?;
        let minimum = self.run(py, |core| {
            stages::cone_minima(core, origins, &cones, ignore, rows, in_order)
        });
        Ok(PyArray1::from_vec(py, minimum))
    }

    /// δ_SDF's rays of a block of facets and the outlier-robust mean of each facet's lengths
    /// (in the mesh's units: local lengths times `diagonal`; [`stages::sdf_cone_means`]).
    ///
    /// `cones`: `(normals, x, y, lam, theta)`, the facets' inward normals with their
    /// tangents and the draws of their rays besides the normal one; `facets`: the facet of
    /// each origin; `outliers`: `"deviation"` (SPEC's rule) or `"mad"` (CGAL's). The caster
    /// must have been built with the inward normals.
    fn sdf_cone_means<'py>(
        &self,
        py: Python<'py>,
        origins: PyReadonlyArray2<'py, f64>,
        cones: ConeArrays<'py>,
        facets: PyReadonlyArray1<'py, i64>,
        diagonal: f64,
        outliers: Outliers,
    ) -> PyResult<Bound<'py, PyArray1<f64>>> {
        let origins = rows3(&origins, "origins")?;
        let n = origins.len();
        let cones = cones.cones(n, n)?;
        let facets = slice(&facets, "facets", n)?;
        if !self.core.facets.has_inward {
            return Err(value_error(
                "the caster was built without inward normals: pass inward= to build it",
            ));
        }
        if facets
            .iter()
            .any(|&f| f < 0 || f as usize >= self.core.facets.hit.len())
        {
            return Err(value_error("facets must index the mesh's facets"));
        }
        let means = self.run(py, |core| {
            stages::sdf_cone_means(core, origins, &cones, facets, diagonal, outliers)
        });
        Ok(PyArray1::from_vec(py, means))
    }

    /// Whether each open segment `(o, o + offset)` is clear of the surface, but for the
    /// facet `ignore[i]` and `ray_epsilon` at either end: one occlusion ray each.
    fn segments_clear<'py>(
        &self,
        py: Python<'py>,
        origins: PyReadonlyArray2<'py, f64>,
        offsets: PyReadonlyArray2<'py, f64>,
        ignore: PyReadonlyArray1<'py, i64>,
    ) -> PyResult<Bound<'py, PyArray1<bool>>> {
        let origins = rows3(&origins, "origins")?;
        let n = origins.len();
        let offsets = rows3(&offsets, "offsets")?;
        if offsets.len() != n {
            return Err(value_error("origins and offsets must have the same length"));
        }
        let ignore = slice(&ignore, "ignore", n)?;
        let clear = self.run(py, |core| {
            stages::segments_clear(core, origins, offsets, ignore)
        });
        Ok(PyArray1::from_vec(py, clear))
    }

    /// Algorithm 3 for every query (local coordinates): `(sums (nq,) f64, counts (nq,) i64)`,
    /// the sum of squared distances to the visible points counted and their number
    /// ([`stages::robust_distances`]). `queries`: `(points, normals, facets, bound)`.
    fn robust_distance<'py>(
        &self,
        py: Python<'py>,
        tree: &PointTree,
        queries: QueryArrays<'py>,
        k: usize,
        d_max: f64,
    ) -> PyResult<ArrayPair<'py, f64, i64>> {
        if k == 0 {
            return Err(value_error("k must be at least 1"));
        }
        let queries = queries.queries()?;
        let tree = &tree.tree;
        let (sums, counts) = self.run(py, |core| {
            stages::robust_distances(core, tree, &queries, k, d_max)
        });
        Ok((PyArray1::from_vec(py, sums), PyArray1::from_vec(py, counts)))
    }

    /// The point of the caster's mesh nearest to each of `points`, looked for within
    /// `bounds` of it ([`nearest::nearest_points`]), all in the mesh's own units:
    /// `(squared distances (n,) f64, facets (n,) i64, points (3 n,) f64)`. `vertices` and
    /// `triangles` are the mesh the caster was built from, in its own units; `centre` and
    /// `diagonal` map them to the caster's local coordinates.
    #[allow(clippy::too_many_arguments)]
    fn nearest_points<'py>(
        &self,
        py: Python<'py>,
        vertices: PyReadonlyArray2<'py, f64>,
        triangles: PyReadonlyArray2<'py, i64>,
        centre: [f64; 3],
        diagonal: f64,
        points: PyReadonlyArray2<'py, f64>,
        bounds: PyReadonlyArray1<'py, f64>,
    ) -> PyResult<NearestArrays<'py>> {
        let vertices = rows3(&vertices, "vertices")?;
        let triangles = triangles_of(&triangles, vertices.len())?;
        if triangles.len() != self.core.facets.hit.len() {
            return Err(value_error("triangles must be the caster's own mesh"));
        }
        let points = rows3(&points, "points")?;
        let bounds = slice(&bounds, "bounds", points.len())?;
        if diagonal.is_nan() || diagonal <= 0.0 {
            return Err(value_error("diagonal must be positive"));
        }
        let mesh = nearest::Mesh {
            vertices,
            triangles: &triangles,
            centre,
            diagonal,
        };
        let found = self.run(py, |core| {
            nearest::nearest_points(&core.scene, &mesh, points, bounds)
        });
        Ok((
            PyArray1::from_iter(py, found.iter().map(|n| n.squared)),
            PyArray1::from_iter(py, found.iter().map(|n| n.facet)),
            PyArray1::from_iter(py, found.iter().flat_map(|n| n.point)),
        ))
    }
}

/// What [`Caster::nearest_points`] returns.
type NearestArrays<'py> = (
    Bound<'py, PyArray1<f64>>,
    Bound<'py, PyArray1<i64>>,
    Bound<'py, PyArray1<f64>>,
);

/// A k-d tree over points (local coordinates), walked by `Caster.robust_distance`.
#[pyclass(frozen, module = "thickness._core")]
struct PointTree {
    tree: point_tree::PointTree,
}

#[pymethods]
impl PointTree {
    #[new]
    fn new(py: Python<'_>, points: PyReadonlyArray2<'_, f64>) -> PyResult<PointTree> {
        let points = rows3(&points, "points")?;
        if points.len() >= u32::MAX as usize {
            return Err(value_error("too many points for one tree"));
        }
        Ok(PointTree {
            tree: py.allow_threads(|| point_tree::PointTree::new(points)),
        })
    }

    fn __len__(&self) -> usize {
        self.tree.len()
    }

    /// The first `count` points of the walk from `query`, whose first shell holds
    /// `first_batch` points: `(indices, squared distances)`, in increasing squared
    /// distance, ties by index.
    #[pyo3(signature = (query, count, first_batch = 16))]
    fn walk<'py>(
        &self,
        py: Python<'py>,
        query: [f64; 3],
        count: usize,
        first_batch: usize,
    ) -> ArrayPair<'py, i64, f64> {
        let mut walk = point_tree::Walk::default();
        walk.start(query, first_batch);
        let (mut indices, mut squared) = (Vec::new(), Vec::new());
        while indices.len() < count {
            let Some(point) = walk.next(&self.tree) else {
                break;
            };
            indices.push(point.index as i64);
            squared.push(point.squared);
        }
        (
            PyArray1::from_vec(py, indices),
            PyArray1::from_vec(py, squared),
        )
    }
}

// ---------------------------------------------------------------------------------------
// δ_SDF's stages after its rays

/// The 1-ring facet neighbourhood (facets sharing a vertex) of the facets flagged in
/// `keep`, as compressed rows: `(offsets (nf + 1,) i64, neighbours i64)`.
#[pyfunction]
fn facet_neighbours<'py>(
    py: Python<'py>,
    triangles: PyReadonlyArray2<'py, i64>,
    vertex_count: usize,
    keep: PyReadonlyArray1<'py, bool>,
    threads: usize,
) -> PyResult<ArrayPair<'py, i64, i64>> {
    let triangles = triangles_of(&triangles, vertex_count)?;
    let keep = slice(&keep, "keep", triangles.len())?;
    let pool = pool(threads)?;
    let neighbours =
        py.allow_threads(|| pool.install(|| sdf::facet_neighbours(&triangles, vertex_count, keep)));
    Ok((
        PyArray1::from_vec(py, neighbours.offsets.iter().map(|&o| o as i64).collect()),
        PyArray1::from_vec(py, neighbours.facets.iter().map(|&f| f as i64).collect()),
    ))
}

/// δ_SDF after its rays ([`sdf::fill_and_smooth`]): facets with no value (NaN) filled from
/// their neighbours ring after ring, then the bilateral passes of `smoothing`,
/// `(iterations, spatial weight)`, over the 1-ring of the facets flagged in `keep`.
#[pyfunction]
fn sdf_fill_and_smooth<'py>(
    py: Python<'py>,
    raw: PyReadonlyArray1<'py, f64>,
    triangles: PyReadonlyArray2<'py, i64>,
    vertex_count: usize,
    keep: PyReadonlyArray1<'py, bool>,
    smoothing: Smoothing,
    threads: usize,
) -> PyResult<Bound<'py, PyArray1<f64>>> {
    let triangles = triangles_of(&triangles, vertex_count)?;
    let nf = triangles.len();
    let keep = slice(&keep, "keep", nf)?;
    let values = slice(&raw, "raw", nf)?.to_vec();
    let pool = pool(threads)?;
    let values = py.allow_threads(|| {
        pool.install(|| sdf::fill_and_smooth(values, triangles, vertex_count, keep, smoothing))
    });
    Ok(PyArray1::from_vec(py, values))
}

/// The outlier-robust mean of each row of `lengths` (NaN: an invalid ray), as δ_SDF takes
/// it (`outliers`: `"deviation"` or `"mad"`); for the tests of the rule itself.
#[pyfunction]
fn sdf_robust_means<'py>(
    py: Python<'py>,
    lengths: PyReadonlyArray2<'py, f64>,
    outliers: Outliers,
) -> PyResult<Bound<'py, PyArray1<f64>>> {
    let width = lengths.as_array().shape()[1].max(1);
    let lengths = lengths
        .as_slice()
        .map_err(|_| value_error("lengths must be C-contiguous"))?;
    let mut scratch = MeanScratch::default();
    let means = lengths
        .chunks(width)
        .map(|row| sdf::robust_mean(row, outliers, &mut scratch))
        .collect();
    Ok(PyArray1::from_vec(py, means))
}

// ---------------------------------------------------------------------------------------
// Embree, and the benchmark's replay

/// Load Embree 4 from the shared library at `path`.
#[pyfunction]
fn load_embree(path: &str) -> PyResult<()> {
    embree::load(path).map_err(runtime_error)
}

/// Start or stop logging every ray sent to Embree (for the benchmark's bare replay).
#[pyfunction]
fn set_recording(on: bool) {
    replay::set_recording(on);
}

/// Cast every ray logged since `set_recording(True)` again, bare, on a new scene of the
/// same `corners` (9 float32 a facet) and `threads` threads: `(rays, wall seconds)`
/// ([`replay::replay`]). The log is emptied.
#[pyfunction]
fn replay_recorded(
    py: Python<'_>,
    corners: PyReadonlyArray1<'_, f32>,
    threads: usize,
) -> PyResult<(usize, f64)> {
    let corners = contiguous(&corners, "corners")?;
    let logs = replay::take_recorded();
    if corners.len() % 9 != 0 {
        return Err(value_error("corners must hold 9 floats per facet"));
    }
    let pool = pool(threads)?;
    py.allow_threads(|| {
        pool.exclusive(|threads| {
            let scene = threads.install(|| {
                embree::Scene::new(corners.len() / 9, |f| {
                    std::array::from_fn(|k| {
                        std::array::from_fn(|axis| corners[9 * f + 3 * k + axis])
                    })
                })
            })?;
            Ok(replay::replay(&scene, logs, threads))
        })
    })
    .map_err(runtime_error)
}

#[pymodule]
fn _core(module: &Bound<'_, PyModule>) -> PyResult<()> {
    module.add_function(wrap_pyfunction!(load_embree, module)?)?;
    module.add_function(wrap_pyfunction!(set_recording, module)?)?;
    module.add_function(wrap_pyfunction!(replay_recorded, module)?)?;
    module.add_function(wrap_pyfunction!(facet_neighbours, module)?)?;
    module.add_function(wrap_pyfunction!(sdf_fill_and_smooth, module)?)?;
    module.add_function(wrap_pyfunction!(sdf_robust_means, module)?)?;
    module.add_class::<PyTolerances>()?;
    module.add_class::<Caster>()?;
    module.add_class::<PointTree>()?;
    // an editable install once built the core unoptimised, three to four times slower
    module.add("OPTIMIZED", !cfg!(debug_assertions))?;
    Ok(())
}
