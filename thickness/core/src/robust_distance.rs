//! Algorithm 3 of the paper for one query: the k nearest visible points of the cloud.

use crate::caster::{dot64, Caster, PacketScratch};
use crate::point_tree::{PointTree, Walk};

/// Candidates whose visibility is tested together (at least, while more are needed).
const MIN_BATCH: usize = 16;
/// ... and at most.
const MAX_BATCH: usize = 4096;

/// The search of one query, as `thickness.robust_distance.robust_distance` defines it.
pub struct Query {
    pub point: [f64; 3],
    pub normal: [f64; 3],
    pub facet: i64,
    /// Squared local length where a search that has seen nothing ends.
    pub bound_squared: f64,
}

/// Per-thread buffers.
#[derive(Default)]
pub struct Scratch {
    walk: Walk,
    offsets: Vec<[f64; 3]>,
    squares: Vec<f64>,
    clear: Vec<bool>,
    packets: PacketScratch,
}

/// `(sum of squared distances, j)` over the visible points the sequential loop counts.
///
/// Candidates come in increasing distance (ties by index). A point behind the query is
/// skipped; a visible one is counted, up to `k`; an invisible one at squared distance
/// `>= d_max_squared` ends the search once a point is counted; while none is, the first
/// candidate at squared distance `>= bound_squared` ends it. The visibility of the next
/// front candidates (as many as points are still wanted, within `MIN_BATCH..MAX_BATCH`) is
/// tested in one packet batch; they are then taken in order exactly as the loop would.
pub fn robust_distance_one(
    caster: &Caster,
    tree: &PointTree,
    query: &Query,
    k: usize,
    d_max_squared: f64,
    scratch: &mut Scratch,
) -> (f64, usize) {
    let Scratch {
        walk,
        offsets,
        squares,
        clear,
        packets,
    } = scratch;
    // the front test drops some candidates: ask for a quarter more than k at first
    walk.start(query.point, k + k / 4 + MIN_BATCH);
    let mut held = None;
    let (mut visible, mut total) = (0usize, 0.0f64);
    loop {
        offsets.clear();
        squares.clear();
        let wanted = (k - visible).clamp(MIN_BATCH, MAX_BATCH);
        let (mut at_bound, mut exhausted) = (false, false);
        while offsets.len() < wanted {
            let Some(candidate) = held.take().or_else(|| walk.next(tree)) else {
                exhausted = true;
                break;
            };
            if visible == 0 && candidate.squared >= query.bound_squared {
                held = Some(candidate);
                at_bound = true;
                break;
            }
            if dot64(&candidate.offset, &query.normal) >= 0.0 {
                offsets.push(candidate.offset);
                squares.push(candidate.squared);
            }
        }
        caster.segments_clear_from(&query.point, offsets, query.facet, clear, packets);
        for (&seen, &square) in clear.iter().zip(squares.iter()) {
            if seen {
                visible += 1;
                total += square;
                if visible == k {
                    return (total, visible);
                }
            } else if square >= d_max_squared && visible > 0 {
                return (total, visible);
            }
        }
        if exhausted || (at_bound && visible == 0) {
            return (total, visible);
        }
    }
}
