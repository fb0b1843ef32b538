//! A k-d tree over the half-diameter points with an incremental nearest-neighbour walk:
//! points come out in increasing squared distance, ties by index, for as long as the
//! caller asks, shell after shell, never re-queried from the start.

use crate::caster::dot64;

/// At most this many points in a leaf. Larger leaves mean fewer nodes to visit and more
/// points to measure in each; the walk's order and values do not depend on it. t's searches
/// take about 0.9 of the time of 8-point leaves with 24 to 48 (docs/results.md, "t's
/// samples in the cones' order, and larger leaves").
const LEAF_SIZE: usize = 32;

struct Node {
    lower: [f64; 3],
    upper: [f64; 3],
    start: u32,
    end: u32,
    /// Children, or 0 for a leaf (the root is node 0, never a child).
    left: u32,
    right: u32,
}

pub struct PointTree {
    /// The points, in tree order.
    points: Vec<[f64; 3]>,
    /// `index[i]`: the caller's index of `points[i]`.
    index: Vec<u32>,
    nodes: Vec<Node>,
}

/// Squared length, summed as [`dot64`] sums.
#[inline]
pub fn squared(v: &[f64; 3]) -> f64 {
    dot64(v, v)
}

impl PointTree {
    pub fn new(points: &[[f64; 3]]) -> PointTree {
        let mut order: Vec<u32> = (0..points.len() as u32).collect();
        let mut nodes = Vec::new();
        if !points.is_empty() {
            build(points, &mut order, 0, &mut nodes);
        }
        PointTree {
            points: order.iter().map(|&i| points[i as usize]).collect(),
            index: order,
            nodes,
        }
    }

    pub fn len(&self) -> usize {
        self.points.len()
    }
}

fn bounds(points: &[[f64; 3]], order: &[u32]) -> ([f64; 3], [f64; 3]) {
    let mut lower = [f64::INFINITY; 3];
    let mut upper = [f64::NEG_INFINITY; 3];
    for &i in order {
        for axis in 0..3 {
            lower[axis] = lower[axis].min(points[i as usize][axis]);
            upper[axis] = upper[axis].max(points[i as usize][axis]);
        }
    }
    (lower, upper)
}

/// Build the subtree over `order` (whose first element sits at `offset` of the whole
/// order) and return its node's id.
fn build(points: &[[f64; 3]], order: &mut [u32], offset: usize, nodes: &mut Vec<Node>) -> u32 {
    let (lower, upper) = bounds(points, order);
    let id = nodes.len() as u32;
    let end = offset + order.len();
    nodes.push(Node {
        lower,
        upper,
        start: offset as u32,
        end: end as u32,
        left: 0,
        right: 0,
    });
    if order.len() <= LEAF_SIZE {
        return id;
    }
    let axis = (0..3)
        .max_by(|&a, &b| (upper[a] - lower[a]).total_cmp(&(upper[b] - lower[b])))
        .unwrap();
    let middle = order.len() / 2;
    order.select_nth_unstable_by(middle, |&a, &b| {
        points[a as usize][axis].total_cmp(&points[b as usize][axis])
    });
    let (low, high) = order.split_at_mut(middle);
    let left = build(points, low, offset, nodes);
    let right = build(points, high, offset + middle, nodes);
    nodes[id as usize].left = left;
    nodes[id as usize].right = right;
    id
}

/// A point found by the walk, ordered by squared distance, then index. The squared
/// distance is held as its bits: for floats >= 0 their order is the integers' order.
#[derive(Clone, Copy, PartialEq, Eq, PartialOrd, Ord)]
struct Found {
    key: u64,
    /// The caller's index of the point.
    index: u32,
    /// Its tree-order position.
    position: u32,
}

/// Every point with a key above this (key, index) pair is still to be collected.
#[derive(Clone, Copy)]
struct Lower {
    key: u64,
    index: u32,
}

impl Found {
    #[inline]
    fn after(&self, lower: Lower) -> bool {
        self.key > lower.key || (self.key == lower.key && self.index > lower.index)
    }
}

/// One query's walk, reusable across queries (its buffers keep their allocations).
///
/// The first shell is the exact `first_batch` nearest points (a k-nearest query). Every
/// later one collects the points of a spherical shell beyond all points collected so far,
/// its outer radius extrapolated from the count inside the inner one (grown until it holds
/// enough), and hands them out sorted, the surplus kept for the next shell; nodes outside
/// the shell are skipped, so a long walk never repeats a query from the start. Each shell
/// asks for twice the points of the one before.
#[derive(Default)]
pub struct Walk {
    query: [f64; 3],
    shell: Vec<Found>,
    cursor: usize,
    /// Collected but not yet handed out, unsorted; all after `shell`.
    pending: Vec<Found>,
    /// Points collected: handed out, in `shell` or in `pending`.
    collected: usize,
    /// Every point with a key up to this one has been collected (`None`: only the first
    /// shell has, up to its last point).
    covered: Option<u64>,
    last: Option<Lower>,
    /// The key of the nearest point.
    nearest: u64,
    batch: usize,
    exhausted: bool,
    stack: Vec<(u32, u64)>,
    /// The buffers of [`sort_nearest`].
    sorting: SortScratch,
}

/// A point as the walk gives it: the caller's index, its offset from the query and the
/// squared length of that offset.
pub struct Neighbour {
    pub index: usize,
    pub offset: [f64; 3],
    pub squared: f64,
}

impl Walk {
    /// Start a walk from `query` whose first shell holds `first_batch` points.
    pub fn start(&mut self, query: [f64; 3], first_batch: usize) {
        self.query = query;
        self.shell.clear();
        self.pending.clear();
        self.cursor = 0;
        self.collected = 0;
        self.covered = None;
        self.last = None;
        self.batch = first_batch.max(1);
        self.exhausted = false;
    }

    /// The next nearest point, `None` once every point has been given.
    pub fn next(&mut self, tree: &PointTree) -> Option<Neighbour> {
        if self.cursor == self.shell.len() {
            if self.last.is_none() {
                self.first_shell(tree);
            } else {
                self.next_shell(tree);
            }
            if self.shell.is_empty() {
                return None;
            }
        }
        let found = self.shell[self.cursor];
        self.cursor += 1;
        self.last = Some(Lower {
            key: found.key,
            index: found.index,
        });
        let p = &tree.points[found.position as usize];
        let q = &self.query;
        let offset = [p[0] - q[0], p[1] - q[1], p[2] - q[2]];
        Some(Neighbour {
            index: found.index as usize,
            offset,
            squared: f64::from_bits(found.key),
        })
    }

    /// The exact `batch` nearest points (a k-nearest query), sorted, into `shell`.
    ///
    /// Candidates nearer than the current `batch`-th are gathered unsorted; whenever twice
    /// `batch` have gathered, a selection keeps the `batch` nearest and tightens the bound
    /// (cheaper than a heap at the k of the paper, which run to thousands).
    fn first_shell(&mut self, tree: &PointTree) {
        let q = self.query;
        let wanted = self.batch;
        self.batch = self.batch.saturating_mul(2);
        let shell = &mut self.shell;
        shell.clear();
        let mut bound: Option<Found> = None;
        self.stack.clear();
        if !tree.nodes.is_empty() {
            self.stack.push((0, box_distance(&tree.nodes[0], &q)));
        }
        while let Some((id, nearest)) = self.stack.pop() {
            if bound.is_some_and(|bound| nearest > bound.key) {
                continue;
            }
            let node = &tree.nodes[id as usize];
            if node.left == 0 {
                for position in node.start..node.end {
                    let found = tree.found(position, &q);
                    if bound.is_none_or(|bound| found < bound) {
                        shell.push(found);
                    }
                }
                if shell.len() >= 2 * wanted {
                    keep_nearest(shell, wanted);
                    bound = Some(shell[wanted - 1]);
                }
            } else {
                let (left, right) = (node.left, node.right);
                push_children(&mut self.stack, tree, left, right, &q);
            }
        }
        sort_nearest(shell, wanted, &mut self.sorting);
        shell.truncate(wanted);
        self.cursor = 0;
        self.collected = shell.len();
        self.nearest = shell.first().map_or(0, |found| found.key);
        self.exhausted = shell.len() < wanted;
        if shell.is_empty() {
            self.last = Some(Lower { key: 0, index: 0 });
        }
    }

    /// The next `batch` points after those handed out, sorted, into `shell`.
    fn next_shell(&mut self, tree: &PointTree) {
        let wanted = self.batch;
        self.batch = self.batch.saturating_mul(2);
        while self.pending.len() < wanted && !self.exhausted {
            let lower = match self.covered {
                Some(key) => Lower {
                    key,
                    index: u32::MAX,
                },
                None => self.last.unwrap(),
            };
            let upper = self.outer_radius(tree, lower, wanted - self.pending.len());
            self.collect(tree, lower, upper);
            self.covered = Some(upper);
            self.exhausted = self.collected == tree.len();
        }
        self.shell.clear();
        sort_nearest(&mut self.pending, wanted, &mut self.sorting);
        let taken = wanted.min(self.pending.len());
        self.shell.extend(self.pending.drain(..taken));
        self.cursor = 0;
    }

    /// Squared radius (as bits) of a shell beyond `lower` expected to hold `more` points.
    ///
    /// The cloud lies at some depth below the query: on a sheet at distance `r0`, the
    /// count within `r` grows as `r^2 - r0^2`, extrapolated from the count inside the inner
    /// radius (with a quarter to spare); the squared radius grows by at least a tenth.
    fn outer_radius(&self, tree: &PointTree, lower: Lower, more: usize) -> u64 {
        let inner = f64::from_bits(lower.key);
        let nearest = f64::from_bits(self.nearest);
        let target = (self.collected + more) as f64 * 1.25;
        let outer = if inner > nearest {
            nearest + (inner - nearest) * (target / self.collected.max(1) as f64)
        } else {
            // every point so far at one distance: start from the cloud's extent
            let extent = farthest_distance(&tree.nodes[0], &self.query);
            inner + (extent - inner) * (more as f64 / tree.len() as f64).min(1.0)
        };
        // always outwards
        outer
            .max(inner * 1.1)
            .to_bits()
            .max(lower.key.saturating_add(1))
    }

    /// Push every point with a key after `lower` and at most `upper` into `pending`.
    fn collect(&mut self, tree: &PointTree, lower: Lower, upper: u64) {
        let q = self.query;
        self.stack.clear();
        self.stack.push((0, box_distance(&tree.nodes[0], &q)));
        while let Some((id, nearest)) = self.stack.pop() {
            let node = &tree.nodes[id as usize];
            if nearest > upper || farthest_distance(node, &q).to_bits() < lower.key {
                continue; // outside the shell
            }
            if node.left == 0 {
                for position in node.start..node.end {
                    let found = tree.found(position, &q);
                    if found.key <= upper && found.after(lower) {
                        self.pending.push(found);
                        self.collected += 1;
                    }
                }
            } else {
                let (left, right) = (node.left, node.right);
                push_children(&mut self.stack, tree, left, right, &q);
            }
        }
    }
}

/// The buffers of [`sort_nearest`], kept between calls.
#[derive(Default)]
struct SortScratch {
    spare: Vec<Found>,
    ends: Vec<u32>,
}

/// Below this many points a shell is sorted by comparisons alone.
const BUCKET_SORT_FROM: usize = 64;

/// Move the `count` nearest of `found` (by key, then index, as `sort_unstable` orders them)
/// to its front, sorted; the others follow in no particular order.
///
/// The points are distributed over the range of their keys into buckets, a power of two of
/// them and at least as many as the points, and the buckets sorted by comparisons, in order,
/// until `count` points are sorted. A shell's squared distances spread fairly evenly over their range (on a sheet of
/// points, the count within `r` grows as `r^2`, and the keys are the squares' bits), so a
/// bucket holds one or two points, and distributing them takes a few passes where a
/// comparison sort takes `log2 n` rounds of unpredictable branches. The comparison sort, after
/// a selection of the nearest, was 39 to 52% of t's search on the paper's sphere (k = 4,327)
/// and 17 to 23% on the 19,800-facet ellipsoid, on one thread (docs/results.md, "t's shells
/// sorted in buckets"). The order is total (indices are distinct), so the front is the
/// comparison sort's, whatever the spread.
fn sort_nearest(found: &mut Vec<Found>, count: usize, scratch: &mut SortScratch) {
    let n = found.len();
    if n < BUCKET_SORT_FROM {
        found.sort_unstable();
        return;
    }
    let (low, high) = found.iter().fold((u64::MAX, 0), |(low, high), f| {
        (low.min(f.key), high.max(f.key))
    });
    let bucket_bits = n.next_power_of_two().trailing_zeros();
    let span_bits = u64::BITS - (high - low).leading_zeros();
    let shift = span_bits.saturating_sub(bucket_bits);
    let bucket = |f: &Found| ((f.key - low) >> shift) as usize;
    let SortScratch { spare, ends } = scratch;
    ends.clear();
    ends.resize((1 << bucket_bits) + 1, 0);
    for f in found.iter() {
        ends[bucket(f) + 1] += 1;
    }
    for b in 1..ends.len() {
        ends[b] += ends[b - 1];
    }
    // `ends[b]` is where bucket `b` starts; after the scatter, where it ends
    spare.clear();
    spare.resize(n, found[0]);
    for f in found.iter() {
        let slot = &mut ends[bucket(f)];
        spare[*slot as usize] = *f;
        *slot += 1;
    }
    let mut start = 0;
    for &end in &ends[..ends.len() - 1] {
        if start >= count {
            break;
        }
        let end = end as usize;
        if end - start > 1 {
            spare[start..end].sort_unstable();
        }
        start = end;
    }
    std::mem::swap(found, spare);
}

/// Keep the `count` nearest of `found` (unsorted, the `count`-th last), drop the rest.
#[inline]
fn keep_nearest(found: &mut Vec<Found>, count: usize) {
    if found.len() > count {
        found.select_nth_unstable(count - 1);
        found.truncate(count);
    }
}

/// Push a node's children on `stack`, the nearer on top (visited first).
#[inline]
fn push_children(
    stack: &mut Vec<(u32, u64)>,
    tree: &PointTree,
    left: u32,
    right: u32,
    q: &[f64; 3],
) {
    let left_distance = box_distance(&tree.nodes[left as usize], q);
    let right_distance = box_distance(&tree.nodes[right as usize], q);
    if left_distance <= right_distance {
        stack.push((right, right_distance));
        stack.push((left, left_distance));
    } else {
        stack.push((left, left_distance));
        stack.push((right, right_distance));
    }
}

impl PointTree {
    #[inline]
    fn found(&self, position: u32, q: &[f64; 3]) -> Found {
        let p = &self.points[position as usize];
        let offset = [p[0] - q[0], p[1] - q[1], p[2] - q[2]];
        Found {
            key: squared(&offset).to_bits(),
            index: self.index[position as usize],
            position,
        }
    }
}

/// Squared distance from `q` to the node's box (as bits), never above that of any point
/// inside it (float subtraction, squaring and addition are monotone).
#[inline]
fn box_distance(node: &Node, q: &[f64; 3]) -> u64 {
    let mut gap = [0.0; 3];
    for axis in 0..3 {
        gap[axis] = if q[axis] < node.lower[axis] {
            node.lower[axis] - q[axis]
        } else if q[axis] > node.upper[axis] {
            q[axis] - node.upper[axis]
        } else {
            0.0
        };
    }
    squared(&gap).to_bits()
}

/// Squared distance from `q` to the node's farthest corner, never below that of any point
/// inside it (for the same reason).
#[inline]
fn farthest_distance(node: &Node, q: &[f64; 3]) -> f64 {
    let mut reach = [0.0; 3];
    for axis in 0..3 {
        reach[axis] = (q[axis] - node.lower[axis]).max(node.upper[axis] - q[axis]);
    }
    squared(&reach)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A small deterministic generator (SplitMix64), so the tests need no crate.
    fn numbers(seed: u64) -> impl FnMut() -> u64 {
        let mut state = seed;
        move || {
            state = state.wrapping_add(0x9E37_79B9_7F4A_7C15);
            let mut z = state;
            z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
            z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
            z ^ (z >> 31)
        }
    }

    fn shell(keys: impl Iterator<Item = u64>) -> Vec<Found> {
        let keys: Vec<u64> = keys.collect();
        // distinct indices in a shuffled order, positions as the walk would give them
        let mut next = numbers(7);
        let mut indices: Vec<u32> = (0..keys.len() as u32).collect();
        for i in (1..indices.len()).rev() {
            indices.swap(i, (next() % (i as u64 + 1)) as usize);
        }
        keys.iter()
            .zip(indices)
            .enumerate()
            .map(|(position, (&key, index))| Found {
                key,
                index,
                position: position as u32,
            })
            .collect()
    }

    /// `sort_nearest` against a full comparison sort, for several counts: the front sorted
    /// alike, the rest the same points.
    fn sorts_as_comparisons(found: Vec<Found>) {
        let mut expected = found.clone();
        expected.sort_unstable();
        let n = found.len();
        for count in [1, n / 3, n.saturating_sub(1), n, n + 5] {
            let mut sorted = found.clone();
            sort_nearest(&mut sorted, count, &mut SortScratch::default());
            let front = count.min(n);
            assert!(sorted[..front] == expected[..front], "n {n}, count {count}");
            sorted.sort_unstable();
            assert!(sorted == expected, "n {n}, count {count}: points lost");
        }
    }

    #[test]
    fn bucket_sort_is_the_comparison_sort() {
        for n in [0, 1, 2, 63, 64, 65, 454, 1000, 5424] {
            let mut next = numbers(n as u64);
            // squared distances spread over a shell, as the walk sees them
            sorts_as_comparisons(shell((0..n).map(|_| {
                (0.25 + 0.5 * (next() >> 11) as f64 / (1u64 << 53) as f64).to_bits()
            })));
            // every key equal: one bucket, ties by index
            sorts_as_comparisons(shell((0..n).map(|_| 0.5f64.to_bits())));
            // few distinct keys, many ties
            sorts_as_comparisons(shell((0..n).map(|_| (1.0 + (next() % 3) as f64).to_bits())));
            // the whole range of keys, and all in one bucket but one
            sorts_as_comparisons(shell((0..n).map(|_| next())));
            sorts_as_comparisons(shell((0..n).map(|i| if i == 0 { u64::MAX } else { 3 })));
            // zero, subnormal, infinite and NaN squares
            let odd = [0.0, f64::MIN_POSITIVE / 4.0, 1e300, f64::INFINITY, f64::NAN];
            sorts_as_comparisons(shell((0..n).map(|i| odd[i % odd.len()].to_bits())));
        }
    }
}
