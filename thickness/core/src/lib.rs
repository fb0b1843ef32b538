//! `thickness._core`: the ray stages of both estimators and Algorithm 3, on their own
//! threads with the GIL released. `thickness/ray_caster.py` and
//! `thickness/robust_distance.py` are its only callers.

mod caster;
mod embree;
mod facets;
mod morton;
mod point_tree;
mod robust_distance;
mod sdf;

use caster::{Caster as CoreCaster, Tolerances};
use embree::Log;
use numpy::{PyArray1, PyReadonlyArray1, PyReadonlyArray2};
use pyo3::exceptions::{PyRuntimeError, PyValueError};
use pyo3::prelude::*;
use rayon::prelude::*;
use robust_distance::{robust_distance_one, Query, Scratch};
use sdf::{MeanScratch, Outliers};
use std::sync::atomic::{AtomicU64, Ordering};
use std::sync::Mutex;
use std::time::Instant;

/// Rays per work item of the parallel first-hit loops.
const RAYS_PER_ITEM: usize = 4096;

fn rows3<'a>(array: &'a PyReadonlyArray2<'_, f64>, name: &str) -> PyResult<&'a [[f64; 3]]> {
    let shape = array.as_array().shape().to_vec();
    if shape[1] != 3 {
        return Err(PyValueError::new_err(format!(
            "{name} must have shape (n, 3), got {shape:?}"
        )));
    }
    let flat = array
        .as_slice()
        .map_err(|_| PyValueError::new_err(format!("{name} must be C-contiguous")))?;
    // SAFETY: [f64; 3] has the alignment of f64 and no padding; `flat` holds 3 n values.
    Ok(unsafe { std::slice::from_raw_parts(flat.as_ptr() as *const [f64; 3], shape[0]) })
}

fn slice<'a, T: numpy::Element>(
    array: &'a PyReadonlyArray1<'_, T>,
    name: &str,
    n: usize,
) -> PyResult<&'a [T]> {
    let values = array
        .as_slice()
        .map_err(|_| PyValueError::new_err(format!("{name} must be C-contiguous")))?;
    if values.len() != n {
        return Err(PyValueError::new_err(format!(
            "{name} must hold {n} values, got {}",
            values.len()
        )));
    }
    Ok(values)
}

/// `n + lam (cos(theta) x + sin(theta) y)` divided by its norm, in numpy's order of
/// operations (the norm's squares summed `(x0 + x1) + x2`, as `numpy.add.reduce` does).
#[inline]
fn cone_direction(n: &[f64; 3], x: &[f64; 3], y: &[f64; 3], lam: f64, theta: f64) -> [f64; 3] {
    let (c, s) = (theta.cos(), theta.sin());
    let d: [f64; 3] = std::array::from_fn(|a| n[a] + lam * (c * x[a] + s * y[a]));
    let norm = caster::norm64(&d);
    d.map(|v| v / norm)
}

/// `f(i)` for every `i` of `order`, computed in that order (`per_item` at a time per worker)
/// and returned in index order: `result[i] = f(i)`.
fn map_in_order<T, S, F>(
    order: &[u32],
    per_item: usize,
    init: impl Fn() -> S + Sync + Send,
    f: F,
) -> Vec<T>
where
    T: Send + Copy + Default,
    F: Fn(usize, &mut S) -> T + Sync + Send,
{
    let mut ordered = vec![T::default(); order.len()];
    ordered
        .par_chunks_mut(per_item.max(1))
        .zip(order.par_chunks(per_item.max(1)))
        .for_each_init(&init, |scratch, (values, indices)| {
            for (value, &i) in values.iter_mut().zip(indices) {
                *value = f(i as usize, scratch);
            }
        });
    let mut result = vec![T::default(); order.len()];
    for (value, &i) in ordered.into_iter().zip(order) {
        result[i as usize] = value;
    }
    result
}

fn triangles_of(array: &PyReadonlyArray2<'_, i64>, vertex_count: usize) -> PyResult<Vec<[u32; 3]>> {
    let view = array.as_array();
    if view.shape()[1] != 3 {
        return Err(PyValueError::new_err("triangles must have shape (nf, 3)"));
    }
    view.rows()
        .into_iter()
        .map(|r| {
            let corner = |c: usize| {
                u32::try_from(r[c])
                    .ok()
                    .filter(|&v| (v as usize) < vertex_count)
                    .ok_or_else(|| {
                        PyValueError::new_err("triangle corners must lie in [0, vertex_count)")
                    })
            };
            Ok([corner(0)?, corner(1)?, corner(2)?])
        })
        .collect()
}

fn pool(threads: usize) -> PyResult<rayon::ThreadPool> {
    rayon::ThreadPoolBuilder::new()
        .num_threads(threads.max(1))
        .build()
        .map_err(|error| PyRuntimeError::new_err(error.to_string()))
}

/// The 1-ring facet neighbourhood (facets sharing a vertex) of the facets flagged in
/// `keep`, as compressed rows: `(offsets (nf + 1,) i64, neighbours i64)`.
#[pyfunction]
fn facet_neighbours<'py>(
    py: Python<'py>,
    triangles_: PyReadonlyArray2<'py, i64>,
    vertex_count: usize,
    keep: PyReadonlyArray1<'py, bool>,
    threads: usize,
) -> PyResult<(Bound<'py, PyArray1<i64>>, Bound<'py, PyArray1<i64>>)> {
    let triangles = triangles_of(&triangles_, vertex_count)?;
    let keep = slice(&keep, "keep", triangles.len())?;
    let pool = pool(threads)?;
    let neighbours =
        py.allow_threads(|| pool.install(|| sdf::facet_neighbours(&triangles, vertex_count, keep)));
    Ok((
        PyArray1::from_vec(py, neighbours.offsets.iter().map(|&o| o as i64).collect()),
        PyArray1::from_vec(py, neighbours.facets.iter().map(|&f| f as i64).collect()),
    ))
}

/// δ_SDF after its rays: facets with no value (NaN) filled from their neighbours ring after
/// ring, then `iterations` bilateral passes over the 1-ring of the facets flagged in `keep`.
#[pyfunction]
#[allow(clippy::too_many_arguments)]
fn sdf_fill_and_smooth<'py>(
    py: Python<'py>,
    raw: PyReadonlyArray1<'py, f64>,
    triangles_: PyReadonlyArray2<'py, i64>,
    vertex_count: usize,
    keep: PyReadonlyArray1<'py, bool>,
    iterations: usize,
    spatial: f64,
    threads: usize,
) -> PyResult<Bound<'py, PyArray1<f64>>> {
    let triangles = triangles_of(&triangles_, vertex_count)?;
    let nf = triangles.len();
    let keep = slice(&keep, "keep", nf)?;
    let mut values = slice(&raw, "raw", nf)?.to_vec();
    let pool = pool(threads)?;
    let values = py.allow_threads(|| {
        pool.install(|| {
            let neighbours = sdf::facet_neighbours(&triangles, vertex_count, keep);
            drop(triangles);
            sdf::fill_from_neighbours(&mut values, &neighbours);
            for _ in 0..iterations {
                values = sdf::bilateral_pass(&values, &neighbours, spatial);
            }
            values
        })
    });
    Ok(PyArray1::from_vec(py, values))
}

/// The outlier-robust mean of each row of `lengths` (NaN: an invalid ray), as δ_SDF takes
/// it (`mad`: CGAL's rule); for the tests of the rule itself.
#[pyfunction]
fn sdf_robust_means<'py>(
    py: Python<'py>,
    lengths: PyReadonlyArray2<'py, f64>,
    mad: bool,
) -> PyResult<Bound<'py, PyArray1<f64>>> {
    let width = lengths.as_array().shape()[1].max(1);
    let lengths = lengths
        .as_slice()
        .map_err(|_| PyValueError::new_err("lengths must be C-contiguous"))?;
    let rule = if mad {
        Outliers::Mad
    } else {
        Outliers::Deviation
    };
    let mut scratch = MeanScratch::default();
    let means = lengths
        .chunks(width)
        .map(|row| sdf::robust_mean(row, rule, &mut scratch))
        .collect();
    Ok(PyArray1::from_vec(py, means))
}

/// The frames `(normals, x, y)` of `n` origins, each `(n, 3)`.
fn frames<'a>(
    normals: &'a PyReadonlyArray2<'_, f64>,
    x: &'a PyReadonlyArray2<'_, f64>,
    y: &'a PyReadonlyArray2<'_, f64>,
    n: usize,
) -> PyResult<[&'a [[f64; 3]]; 3]> {
    let frame = [rows3(normals, "normals")?, rows3(x, "x")?, rows3(y, "y")?];
    if frame.iter().any(|rows| rows.len() != n) {
        return Err(PyValueError::new_err(
            "normals, x and y must have one row per origin",
        ));
    }
    Ok(frame)
}

/// The draws `(lam, theta)` of `cones` cones, both `(cones, rays)`: `(rays, lam, theta)`.
fn draws<'a>(
    lam: &'a PyReadonlyArray2<'_, f64>,
    theta: &'a PyReadonlyArray2<'_, f64>,
    cones: usize,
) -> PyResult<(usize, &'a [f64], &'a [f64])> {
    let rays = lam.as_array().shape()[1];
    if rays == 0 || theta.as_array().shape() != [cones, rays] || lam.as_array().shape()[0] != cones
    {
        return Err(PyValueError::new_err(format!(
            "lam and theta must both have shape ({cones}, rays), rays >= 1"
        )));
    }
    let contiguous = || PyValueError::new_err("lam and theta must be C-contiguous");
    Ok((
        rays,
        lam.as_slice().map_err(|_| contiguous())?,
        theta.as_slice().map_err(|_| contiguous())?,
    ))
}

/// Load Embree 4 from the shared library at `path`.
#[pyfunction]
fn load_embree(path: &str) -> PyResult<()> {
    embree::load(path).map_err(PyRuntimeError::new_err)
}

/// The ray caster of one mesh, in local (unit-diagonal) coordinates.
#[pyclass(frozen)]
struct Caster {
    core: CoreCaster,
    pool: rayon::ThreadPool,
    /// Cast the rays of the cone stages and the searches in Morton order of their origins.
    coherent: bool,
    rays: AtomicU64,
    occlusion_rays: AtomicU64,
}

static RECORDED: Mutex<Vec<Log>> = Mutex::new(Vec::new());

impl Caster {
    /// Run `work` on the pool with the GIL released, then collect the threads' ray counts
    /// (and their ray logs, if recording).
    fn run<T: Send>(&self, py: Python<'_>, work: impl FnOnce(&CoreCaster) -> T + Send) -> T {
        py.allow_threads(|| {
            let result = self.pool.install(|| work(&self.core));
            for [rays, occlusion_rays] in self.pool.broadcast(|_| caster::take_ray_counts()) {
                self.rays.fetch_add(rays, Ordering::Relaxed);
                self.occlusion_rays
                    .fetch_add(occlusion_rays, Ordering::Relaxed);
            }
            if embree::recording() {
                // every Embree call runs on the pool's threads
                let logs = self.pool.broadcast(|_| embree::take_log());
                RECORDED.lock().unwrap().extend(logs);
            }
            result
        })
    }
}

#[pymethods]
impl Caster {
    /// The caster of the mesh `(vertices, triangles)`, `vertices` in local coordinates:
    /// its per-facet records ([`facets::facet_records`]) and Embree's scene of its float32
    /// triangles. `inward`: the facets' unit inward normals, for δ_SDF.
    #[new]
    #[pyo3(signature = (vertices, triangles, *, ray_epsilon, grazing_cosine, max_recasts, min_clearance, float32_error, threads, coherent = true, inward = None))]
    #[allow(clippy::too_many_arguments)]
    fn new(
        py: Python<'_>,
        vertices: PyReadonlyArray2<'_, f64>,
        triangles: PyReadonlyArray2<'_, i64>,
        ray_epsilon: f64,
        grazing_cosine: f64,
        max_recasts: usize,
        min_clearance: f64,
        float32_error: f64,
        threads: usize,
        coherent: bool,
        inward: Option<PyReadonlyArray2<'_, f64>>,
    ) -> PyResult<Caster> {
        let vertices = rows3(&vertices, "vertices")?;
        let triangles = triangles_of(&triangles, vertices.len())?;
        let inward = inward.as_ref().map(|i| rows3(i, "inward")).transpose()?;
        if inward.is_some_and(|i| i.len() != triangles.len()) {
            return Err(PyValueError::new_err(
                "inward must have one row per triangle",
            ));
        }
        let pool = pool(threads)?;
        let (facets, scene) = py.allow_threads(|| {
            pool.install(|| {
                let facets = facets::facet_records(
                    vertices,
                    &triangles,
                    inward,
                    min_clearance,
                    float32_error,
                );
                // the float32 corners rounded again rather than kept: no array of the
                // mesh's size between the records and Embree's buffers
                let scene = embree::Scene::new(triangles.len(), |f| {
                    facets::corners32(vertices, &triangles[f])
                });
                (facets, scene)
            })
        });
        let core = CoreCaster {
            scene: scene.map_err(PyRuntimeError::new_err)?,
            facets,
            tolerances: Tolerances {
                ray_epsilon,
                grazing_cosine,
                max_recasts,
            },
        };
        Ok(Caster {
            core,
            pool,
            coherent,
            rays: AtomicU64::new(0),
            occlusion_rays: AtomicU64::new(0),
        })
    }

    /// The per-facet records, for the tests: `(plane_normal, plane_offset, normal32,
    /// corner32, clearance)`, flat (the vectors' three components in a row).
    #[allow(clippy::type_complexity)]
    fn facet_records<'py>(
        &self,
        py: Python<'py>,
    ) -> (
        Bound<'py, PyArray1<f64>>,
        Bound<'py, PyArray1<f64>>,
        Bound<'py, PyArray1<f32>>,
        Bound<'py, PyArray1<f32>>,
        Bound<'py, PyArray1<f32>>,
    ) {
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

    /// First hit of every ray (local coordinates): `(length (n,) f64, facet (n,) i64)`.
    fn first_hit<'py>(
        &self,
        py: Python<'py>,
        origins: PyReadonlyArray2<'py, f64>,
        directions: PyReadonlyArray2<'py, f64>,
        ignore: PyReadonlyArray1<'py, i64>,
        limit: PyReadonlyArray1<'py, f64>,
    ) -> PyResult<(Bound<'py, PyArray1<f64>>, Bound<'py, PyArray1<i64>>)> {
        let origins = rows3(&origins, "origins")?;
        let n = origins.len();
        let directions = rows3(&directions, "directions")?;
        if directions.len() != n {
            return Err(PyValueError::new_err(
                "origins and directions must have the same length",
            ));
        }
        let ignore = slice(&ignore, "ignore", n)?;
        let limit = slice(&limit, "limit", n)?;
        let mut length = vec![0.0; n];
        let mut facet = vec![0i64; n];
        self.run(py, |core| {
            length
                .par_chunks_mut(RAYS_PER_ITEM)
                .zip(facet.par_chunks_mut(RAYS_PER_ITEM))
                .enumerate()
                .for_each(|(item, (lengths, facets))| {
                    let first = item * RAYS_PER_ITEM;
                    for i in 0..lengths.len() {
                        let r = first + i;
                        (lengths[i], facets[i]) =
                            core.first_hit(&origins[r], &directions[r], ignore[r], limit[r]);
                    }
                });
        });
        Ok((
            PyArray1::from_vec(py, length),
            PyArray1::from_vec(py, facet),
        ))
    }

    /// The shortest first hit (local length) of the cones of the samples `rows`, unlimited.
    ///
    /// Ray `j` of sample `rows[i]` is `n + lam (cos(theta) x + sin(theta) y)`, normalised,
    /// with `lam[i, j]`, `theta[i, j]` and the frame `(n, x, y)` of that sample: the
    /// arithmetic of `thickness.cone_directions.directions_from_draws`, step for step. The
    /// samples' arrays are read where they are (the rounds of Algorithm 2 cast fewer and
    /// fewer of them), so no copy of them is made.
    #[allow(clippy::too_many_arguments)]
    fn cone_minimum<'py>(
        &self,
        py: Python<'py>,
        origins: PyReadonlyArray2<'py, f64>,
        normals: PyReadonlyArray2<'py, f64>,
        x: PyReadonlyArray2<'py, f64>,
        y: PyReadonlyArray2<'py, f64>,
        lam: PyReadonlyArray2<'py, f64>,
        theta: PyReadonlyArray2<'py, f64>,
        ignore: PyReadonlyArray1<'py, i64>,
        rows: PyReadonlyArray1<'py, i64>,
    ) -> PyResult<Bound<'py, PyArray1<f64>>> {
        let origins = rows3(&origins, "origins")?;
        let n = origins.len();
        let frame = frames(&normals, &x, &y, n)?;
        let ignore = slice(&ignore, "ignore", n)?;
        let rows = rows
            .as_slice()
            .map_err(|_| PyValueError::new_err("rows must be C-contiguous"))?;
        if rows.iter().any(|&r| r < 0 || r as usize >= n) {
            return Err(PyValueError::new_err("rows must index the origins"));
        }
        let (rays, lam, theta) = draws(&lam, &theta, rows.len())?;
        let per_item = (RAYS_PER_ITEM / rays).max(1);
        let minimum = self.run(py, |core| {
            let starts: Vec<[f64; 3]> = rows.iter().map(|&r| origins[r as usize]).collect();
            let order = morton::cast_order(&starts, self.coherent);
            drop(starts);
            map_in_order(
                &order,
                per_item,
                || (),
                |i, _| {
                    let sample = rows[i] as usize;
                    let [normal, x, y] = [frame[0][sample], frame[1][sample], frame[2][sample]];
                    (i * rays..(i + 1) * rays)
                        .map(|ray| {
                            let d = cone_direction(&normal, &x, &y, lam[ray], theta[ray]);
                            core.first_hit(&origins[sample], &d, ignore[sample], 1e30).0
                        })
                        .fold(f64::INFINITY, f64::min)
                },
            )
        });
        Ok(PyArray1::from_vec(py, minimum))
    }

    /// δ_SDF's rays of a block of facets and the outlier-robust mean of each facet's lengths
    /// (in the mesh's units: local lengths times `diagonal`).
    ///
    /// Facet `i` casts from `origins[i]` (local coordinates) its inward normal `normals[i]`,
    /// then `n + lam (cos(theta) x + sin(theta) y)`, normalised, for each of its draws
    /// `lam[i, j]`, `theta[i, j]` (`thickness.cone_directions.directions_from_draws`, step
    /// for step), skipping its own facet `facets[i]`. A ray counts when it hits a facet whose
    /// inward normal (given to the caster when it was built) points against it. `mad`:
    /// CGAL's outlier rule instead of SPEC's. No per-ray array is held: each facet's lengths live in
    /// a buffer of its worker.
    #[allow(clippy::too_many_arguments)]
    fn sdf_cone_means<'py>(
        &self,
        py: Python<'py>,
        origins: PyReadonlyArray2<'py, f64>,
        normals: PyReadonlyArray2<'py, f64>,
        x: PyReadonlyArray2<'py, f64>,
        y: PyReadonlyArray2<'py, f64>,
        lam: PyReadonlyArray2<'py, f64>,
        theta: PyReadonlyArray2<'py, f64>,
        facets: PyReadonlyArray1<'py, i64>,
        diagonal: f64,
        mad: bool,
    ) -> PyResult<Bound<'py, PyArray1<f64>>> {
        let origins = rows3(&origins, "origins")?;
        let n = origins.len();
        let frame = frames(&normals, &x, &y, n)?;
        let (rays, lam, theta) = draws(&lam, &theta, n)?;
        let facets = slice(&facets, "facets", n)?;
        if !self.core.facets.has_inward {
            return Err(PyValueError::new_err(
                "the caster was built without inward normals: pass inward= to build it",
            ));
        }
        if facets
            .iter()
            .any(|&f| f < 0 || f as usize >= self.core.facets.hit.len())
        {
            return Err(PyValueError::new_err("facets must index the mesh's facets"));
        }
        let rule = if mad {
            Outliers::Mad
        } else {
            Outliers::Deviation
        };
        let per_item = (RAYS_PER_ITEM / (rays + 1)).max(1);
        let means = self.run(py, |core| {
            let order = morton::cast_order(origins, self.coherent);
            let init = || (Vec::new(), Vec::new(), Vec::new(), MeanScratch::default());
            map_in_order(
                &order,
                per_item,
                init,
                |i, (directions, hits, lengths, scratch)| {
                    let [normal, x, y] = [frame[0][i], frame[1][i], frame[2][i]];
                    directions.clear();
                    directions.push(normal);
                    directions.extend(
                        (i * rays..(i + 1) * rays)
                            .map(|draw| cone_direction(&normal, &x, &y, lam[draw], theta[draw])),
                    );
                    // the rays of one origin go to Embree 16 at a time: they start together
                    hits.resize(directions.len(), (0.0, 0i64));
                    for (packet, out) in directions.chunks(16).zip(hits.chunks_mut(16)) {
                        core.first_hits16(&origins[i], packet, facets[i], out);
                    }
                    lengths.clear();
                    lengths.extend(directions.iter().zip(hits.iter()).map(
                        |(direction, &(length, hit))| {
                            if hit >= 0 && core.faces(hit, direction) {
                                length * diagonal
                            } else {
                                f64::NAN
                            }
                        },
                    ));
                    sdf::robust_mean(lengths, rule, scratch)
                },
            )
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
            return Err(PyValueError::new_err(
                "origins and offsets must have the same length",
            ));
        }
        let ignore = slice(&ignore, "ignore", n)?;
        let mut clear = vec![false; n];
        self.run(py, |core| {
            clear
                .par_iter_mut()
                .enumerate()
                .with_min_len(RAYS_PER_ITEM)
                .for_each(|(i, value)| {
                    *value = core.segment_clear(&origins[i], &offsets[i], ignore[i]);
                });
        });
        Ok(PyArray1::from_vec(py, clear))
    }

    /// Algorithm 3 for every query (local coordinates): `(sums (nq,) f64, counts (nq,) i64)`,
    /// the sum of squared distances to the visible points counted and their number.
    #[allow(clippy::too_many_arguments)]
    fn robust_distance<'py>(
        &self,
        py: Python<'py>,
        tree: &PointTree,
        queries: PyReadonlyArray2<'py, f64>,
        normals: PyReadonlyArray2<'py, f64>,
        facets: PyReadonlyArray1<'py, i64>,
        k: usize,
        d_max: f64,
        bound: PyReadonlyArray1<'py, f64>,
    ) -> PyResult<(Bound<'py, PyArray1<f64>>, Bound<'py, PyArray1<i64>>)> {
        if k == 0 {
            return Err(PyValueError::new_err("k must be at least 1"));
        }
        let points = rows3(&queries, "queries")?;
        let nq = points.len();
        let normals = rows3(&normals, "normals")?;
        if normals.len() != nq {
            return Err(PyValueError::new_err(
                "queries and normals must have the same length",
            ));
        }
        let facets = slice(&facets, "facets", nq)?;
        let bound = slice(&bound, "bound", nq)?;
        let tree = &tree.tree;
        let results = self.run(py, |core| {
            let order = morton::cast_order(points, self.coherent);
            map_in_order(&order, 64, Scratch::default, |i, scratch| {
                let query = Query {
                    point: points[i],
                    normal: normals[i],
                    facet: facets[i],
                    bound_squared: bound[i] * bound[i],
                };
                let (total, visible) =
                    robust_distance_one(core, tree, &query, k, d_max * d_max, scratch);
                (total, visible as i64)
            })
        });
        let (sums, counts): (Vec<f64>, Vec<i64>) = results.into_iter().unzip();
        Ok((PyArray1::from_vec(py, sums), PyArray1::from_vec(py, counts)))
    }
}

/// A k-d tree over points (local coordinates), walked by `Caster.robust_distance`.
#[pyclass(frozen)]
struct PointTree {
    tree: point_tree::PointTree,
}

#[pymethods]
impl PointTree {
    #[new]
    fn new(py: Python<'_>, points: PyReadonlyArray2<'_, f64>) -> PyResult<PointTree> {
        let points = rows3(&points, "points")?;
        if points.len() >= u32::MAX as usize {
            return Err(PyValueError::new_err("too many points for one tree"));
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
    ) -> (Bound<'py, PyArray1<i64>>, Bound<'py, PyArray1<f64>>) {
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

/// Start or stop logging every ray sent to Embree (for the benchmark's bare replay).
#[pyfunction]
fn set_recording(on: bool) {
    embree::set_recording(on);
    if on {
        RECORDED.lock().unwrap().clear();
    }
}

/// Cast every ray logged since `set_recording(True)` again, bare, on a new scene of the
/// same `corners` and `threads` threads: `(rays, wall seconds)`. The log is emptied.
#[pyfunction]
fn replay_recorded(
    py: Python<'_>,
    corners: PyReadonlyArray1<'_, f32>,
    threads: usize,
) -> PyResult<(usize, f64)> {
    let corners = corners
        .as_slice()
        .map_err(|_| PyValueError::new_err("corners must be C-contiguous"))?;
    let logs = std::mem::take(&mut *RECORDED.lock().unwrap());
    if corners.len() % 9 != 0 {
        return Err(PyValueError::new_err(
            "corners must hold 9 floats per facet",
        ));
    }
    let scene = embree::Scene::new(corners.len() / 9, |f| {
        std::array::from_fn(|k| std::array::from_fn(|axis| corners[9 * f + 3 * k + axis]))
    })
    .map_err(PyRuntimeError::new_err)?;
    let threads = threads.max(1);
    // deal the logs out to the threads, largest first, each to the least loaded
    let mut shares: Vec<(usize, Vec<Log>)> = (0..threads).map(|_| (0, Vec::new())).collect();
    let mut logs: Vec<Log> = logs.into_iter().filter(|log| log.rays() > 0).collect();
    logs.sort_by_key(|log| std::cmp::Reverse(log.rays()));
    let rays: usize = logs.iter().map(Log::rays).sum();
    for log in logs {
        let share = shares.iter_mut().min_by_key(|(load, _)| *load).unwrap();
        share.0 += log.rays();
        share.1.push(log);
    }
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(threads)
        .build()
        .map_err(|error| PyRuntimeError::new_err(error.to_string()))?;
    let seconds = py.allow_threads(|| {
        let began = Instant::now();
        pool.broadcast(|context| {
            for log in &shares[context.index()].1 {
                log.replay(&scene);
            }
        });
        began.elapsed().as_secs_f64()
    });
    Ok((rays, seconds))
}

#[pymodule]
fn _core(module: &Bound<'_, PyModule>) -> PyResult<()> {
    module.add_function(wrap_pyfunction!(load_embree, module)?)?;
    module.add_function(wrap_pyfunction!(set_recording, module)?)?;
    module.add_function(wrap_pyfunction!(replay_recorded, module)?)?;
    module.add_function(wrap_pyfunction!(facet_neighbours, module)?)?;
    module.add_function(wrap_pyfunction!(sdf_fill_and_smooth, module)?)?;
    module.add_function(wrap_pyfunction!(sdf_robust_means, module)?)?;
    module.add_class::<Caster>()?;
    module.add_class::<PointTree>()?;
    // an editable install once built the core unoptimised, three to four times slower
    module.add("OPTIMIZED", !cfg!(debug_assertions))?;
    Ok(())
}
