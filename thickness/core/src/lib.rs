//! `thickness._core`: the ray stages of both estimators and Algorithm 3, on their own
//! threads with the GIL released. `thickness/ray_caster.py` and
//! `thickness/robust_distance.py` are its only callers.

mod caster;
mod embree;
mod point_tree;
mod robust_distance;

use caster::{Caster as CoreCaster, Facets, Tolerances};
use embree::Log;
use numpy::{PyArray1, PyReadonlyArray1, PyReadonlyArray2};
use pyo3::exceptions::{PyRuntimeError, PyValueError};
use pyo3::prelude::*;
use rayon::prelude::*;
use robust_distance::{robust_distance_one, Query, Scratch};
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

fn rows3_f32<'a>(array: &'a PyReadonlyArray2<'_, f32>, name: &str) -> PyResult<Vec<[f32; 3]>> {
    let shape = array.as_array().shape().to_vec();
    if shape[1] != 3 {
        return Err(PyValueError::new_err(format!(
            "{name} must have shape (n, 3), got {shape:?}"
        )));
    }
    let view = array.as_array();
    Ok(view
        .rows()
        .into_iter()
        .map(|r| [r[0], r[1], r[2]])
        .collect())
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
    let norm = ((d[0] * d[0] + d[1] * d[1]) + d[2] * d[2]).sqrt();
    d.map(|v| v / norm)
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
    #[new]
    #[pyo3(signature = (corners, plane_normal, plane_offset, normal32, corner32, clearance, *, ray_epsilon, grazing_cosine, max_recasts, threads))]
    #[allow(clippy::too_many_arguments)]
    fn new(
        corners: PyReadonlyArray1<'_, f32>,
        plane_normal: PyReadonlyArray2<'_, f64>,
        plane_offset: PyReadonlyArray1<'_, f64>,
        normal32: PyReadonlyArray2<'_, f32>,
        corner32: PyReadonlyArray2<'_, f32>,
        clearance: PyReadonlyArray1<'_, f32>,
        ray_epsilon: f64,
        grazing_cosine: f64,
        max_recasts: usize,
        threads: usize,
    ) -> PyResult<Caster> {
        let corners = corners
            .as_slice()
            .map_err(|_| PyValueError::new_err("corners must be C-contiguous"))?;
        if corners.len() % 9 != 0 {
            return Err(PyValueError::new_err(
                "corners must hold 9 floats per facet",
            ));
        }
        let nf = corners.len() / 9;
        let facets = Facets {
            plane_normal: rows3(&plane_normal, "plane_normal")?.to_vec(),
            plane_offset: slice(&plane_offset, "plane_offset", nf)?.to_vec(),
            normal32: rows3_f32(&normal32, "normal32")?,
            corner32: rows3_f32(&corner32, "corner32")?,
            clearance: slice(&clearance, "clearance", nf)?.to_vec(),
        };
        if facets.plane_normal.len() != nf
            || facets.normal32.len() != nf
            || facets.corner32.len() != nf
        {
            return Err(PyValueError::new_err(
                "every facet array must have one row per facet",
            ));
        }
        let scene = embree::Scene::new(corners).map_err(PyRuntimeError::new_err)?;
        let pool = rayon::ThreadPoolBuilder::new()
            .num_threads(threads.max(1))
            .build()
            .map_err(|error| PyRuntimeError::new_err(error.to_string()))?;
        let core = CoreCaster {
            scene,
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
            rays: AtomicU64::new(0),
            occlusion_rays: AtomicU64::new(0),
        })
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

    /// The shortest first hit (local length) of each sample's cone of rays, no length limit.
    ///
    /// Ray `j` of sample `i` is `n + lam (cos(theta) x + sin(theta) y)`, normalised, with
    /// `lam[i, j]`, `theta[i, j]` and the frame `(n, x, y)` of sample `i`: the arithmetic of
    /// `thickness.cone_directions.directions_from_draws`, step for step.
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
    ) -> PyResult<Bound<'py, PyArray1<f64>>> {
        let origins = rows3(&origins, "origins")?;
        let n = origins.len();
        let frame = [
            rows3(&normals, "normals")?,
            rows3(&x, "x")?,
            rows3(&y, "y")?,
        ];
        if frame.iter().any(|rows| rows.len() != n) {
            return Err(PyValueError::new_err(
                "normals, x and y must have one row per origin",
            ));
        }
        let rays = lam.as_array().shape()[1];
        if rays == 0 || theta.as_array().shape() != [n, rays] || lam.as_array().shape()[0] != n {
            return Err(PyValueError::new_err(
                "lam and theta must both have shape (n, rays), rays >= 1",
            ));
        }
        let contiguous = || PyValueError::new_err("lam and theta must be C-contiguous");
        let lam = lam.as_slice().map_err(|_| contiguous())?;
        let theta = theta.as_slice().map_err(|_| contiguous())?;
        let ignore = slice(&ignore, "ignore", n)?;
        let mut minimum = vec![0.0; n];
        let per_item = (RAYS_PER_ITEM / rays).max(1);
        self.run(py, |core| {
            minimum
                .par_chunks_mut(per_item)
                .enumerate()
                .for_each(|(item, values)| {
                    for (i, value) in values.iter_mut().enumerate() {
                        let sample = item * per_item + i;
                        let [normal, x, y] = [frame[0][sample], frame[1][sample], frame[2][sample]];
                        *value = (sample * rays..(sample + 1) * rays)
                            .map(|ray| {
                                let d = cone_direction(&normal, &x, &y, lam[ray], theta[ray]);
                                core.first_hit(&origins[sample], &d, ignore[sample], 1e30).0
                            })
                            .fold(f64::INFINITY, f64::min);
                    }
                });
        });
        Ok(PyArray1::from_vec(py, minimum))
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
        let mut sums = vec![0.0; nq];
        let mut counts = vec![0i64; nq];
        self.run(py, |core| {
            sums.par_iter_mut()
                .zip(counts.par_iter_mut())
                .enumerate()
                .with_max_len(64)
                .for_each_init(Scratch::default, |scratch, (i, (sum, count))| {
                    let query = Query {
                        point: points[i],
                        normal: normals[i],
                        facet: facets[i],
                        bound_squared: bound[i] * bound[i],
                    };
                    let (total, visible) =
                        robust_distance_one(core, tree, &query, k, d_max * d_max, scratch);
                    (*sum, *count) = (total, visible as i64);
                });
        });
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
    let scene = embree::Scene::new(corners).map_err(PyRuntimeError::new_err)?;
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
    module.add_class::<Caster>()?;
    module.add_class::<PointTree>()?;
    // an editable install once built the core unoptimised, three to four times slower
    module.add("OPTIMIZED", !cfg!(debug_assertions))?;
    Ok(())
}
