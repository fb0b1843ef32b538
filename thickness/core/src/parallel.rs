//! The core's parallelism: its worker pools (one per thread count, built once per process)
//! and the two patterns the ray stages share, a cone ray built from its draws and a map
//! computed in a chosen order.

use crate::caster;
use rayon::prelude::*;
use rayon::{ThreadPool, ThreadPoolBuilder};
use std::collections::BTreeMap;
use std::sync::{Arc, Mutex, MutexGuard, PoisonError};

/// Rays per work item of the parallel first-hit loops.
pub const RAYS_PER_ITEM: usize = 4096;

/// The worker threads of one thread count, built by the first call that asks for that count
/// and kept for every later one: the casters, δ_SDF's smoothing and the benchmark's replay
/// share them, and no call starts threads of its own.
pub struct Pool {
    threads: ThreadPool,
    /// Held by a call for as long as it uses the threads: what the threads count and log on
    /// their own (rays, Embree's calls) is then that call's alone, even when two Python
    /// threads call the core at once.
    turn: Mutex<()>,
}

impl Pool {
    /// The pool of `threads` threads (at least one), built at its first use.
    pub fn with_threads(threads: usize) -> Result<Arc<Pool>, String> {
        static POOLS: Mutex<BTreeMap<usize, Arc<Pool>>> = Mutex::new(BTreeMap::new());
        let threads = threads.max(1);
        let mut pools = lock(&POOLS);
        if let Some(pool) = pools.get(&threads) {
            return Ok(Arc::clone(pool));
        }
        let pool = Arc::new(Pool {
            threads: ThreadPoolBuilder::new()
                .num_threads(threads)
                .build()
                .map_err(|error| error.to_string())?,
            turn: Mutex::new(()),
        });
        pools.insert(threads, Arc::clone(&pool));
        Ok(pool)
    }

    /// `work` given the threads (to install work on them, or broadcast to each), which no
    /// other call uses meanwhile.
    pub fn exclusive<T>(&self, work: impl FnOnce(&ThreadPool) -> T) -> T {
        let _turn = lock(&self.turn);
        work(&self.threads)
    }

    /// `work` run on the threads, which no other call uses meanwhile.
    pub fn install<T: Send>(&self, work: impl FnOnce() -> T + Send) -> T {
        self.exclusive(|threads| threads.install(work))
    }
}

/// The lock of `mutex`, also after a panic elsewhere (what it guards stays consistent).
pub fn lock<T>(mutex: &Mutex<T>) -> MutexGuard<'_, T> {
    mutex.lock().unwrap_or_else(PoisonError::into_inner)
}

/// `n + lam (cos(theta) x + sin(theta) y)` divided by its norm, in numpy's order of
/// operations (the norm's squares summed `(x0 + x1) + x2`, as `numpy.add.reduce` does).
#[inline]
pub fn cone_direction(n: &[f64; 3], x: &[f64; 3], y: &[f64; 3], lam: f64, theta: f64) -> [f64; 3] {
    let (c, s) = (theta.cos(), theta.sin());
    let d: [f64; 3] = std::array::from_fn(|a| n[a] + lam * (c * x[a] + s * y[a]));
    let norm = caster::norm64(&d);
    d.map(|v| v / norm)
}

/// `f(i)` for every `i` of `order`, computed in that order (`per_item` at a time per worker)
/// and returned in index order: `result[i] = f(i)`.
pub fn map_in_order<T: Send + Copy + Default, S>(
    order: &[u32],
    per_item: usize,
    init: impl Fn() -> S + Sync + Send,
    f: impl Fn(usize, &mut S) -> T + Sync + Send,
) -> Vec<T> {
    let each = |indices: &[u32], values: &mut [T], scratch: &mut S| {
        for (value, &i) in values.iter_mut().zip(indices) {
            *value = f(i as usize, scratch);
        }
    };
    map_items_in_order(order, per_item, init, each)
}

/// [`map_in_order`] with the work item whole: `f(indices, values, scratch)` fills
/// `values[j]` with the result of `indices[j]`, for a stage that casts across its items'
/// indices (packets of several cones).
pub fn map_items_in_order<T, S, F>(
    order: &[u32],
    per_item: usize,
    init: impl Fn() -> S + Sync + Send,
    f: F,
) -> Vec<T>
where
    T: Send + Copy + Default,
    F: Fn(&[u32], &mut [T], &mut S) + Sync + Send,
{
    let mut ordered = vec![T::default(); order.len()];
    ordered
        .par_chunks_mut(per_item.max(1))
        .zip(order.par_chunks(per_item.max(1)))
        .for_each_init(&init, |scratch, (values, indices)| {
            f(indices, values, scratch)
        });
    let mut result = vec![T::default(); order.len()];
    for (value, &i) in ordered.into_iter().zip(order) {
        result[i as usize] = value;
    }
    result
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn one_pool_per_thread_count() {
        let two = Pool::with_threads(2).unwrap();
        assert!(Arc::ptr_eq(&two, &Pool::with_threads(2).unwrap()));
        assert!(Arc::ptr_eq(
            &Pool::with_threads(0).unwrap(),
            &Pool::with_threads(1).unwrap()
        ));
        assert_eq!(two.install(rayon::current_num_threads), 2);
    }

    #[test]
    fn map_in_order_returns_index_order() {
        let order = [3u32, 0, 2, 1];
        let squares = map_in_order(&order, 3, || (), |i, _| i * i);
        assert_eq!(squares, vec![0, 1, 4, 9]);
    }
}
