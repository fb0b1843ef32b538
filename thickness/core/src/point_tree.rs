//! A k-d tree over the half-diameter points with an incremental nearest-neighbour walk:
//! points come out in increasing squared distance, ties by index, for as long as the
//! caller asks, shell after shell, never re-queried from the start.

use crate::caster::dot64;
use std::cmp::Ordering;
use std::collections::BinaryHeap;

/// At most this many points in a leaf.
const LEAF_SIZE: usize = 8;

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
        PointTree { points: order.iter().map(|&i| points[i as usize]).collect(), index: order, nodes }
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
    nodes.push(Node { lower, upper, start: offset as u32, end: end as u32, left: 0, right: 0 });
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

/// A point found by a shell query, ordered by squared distance, then index.
#[derive(Clone, Copy)]
struct Found {
    key: f64,
    /// The caller's index of the point.
    index: u32,
    /// Its tree-order position.
    position: u32,
}

impl Found {
    #[inline]
    fn after(&self, key: f64, index: u32) -> bool {
        self.key > key || (self.key == key && self.index > index)
    }
}

impl PartialEq for Found {
    fn eq(&self, other: &Self) -> bool {
        self.cmp(other) == Ordering::Equal
    }
}
impl Eq for Found {}
impl PartialOrd for Found {
    fn partial_cmp(&self, other: &Self) -> Option<Ordering> {
        Some(self.cmp(other))
    }
}
impl Ord for Found {
    fn cmp(&self, other: &Self) -> Ordering {
        self.key.total_cmp(&other.key).then(self.index.cmp(&other.index))
    }
}

/// One query's walk, reusable across queries (its buffers keep their allocations).
///
/// The points come in shells: each refill is a k-nearest query for the next `batch`
/// points after the last one given (by squared distance, then index), which skips every
/// node whose farthest corner is nearer than that last point, and the batch doubles
/// each time, so a long walk costs a few k-nearest queries, never a re-query from the start.
#[derive(Default)]
pub struct Walk {
    query: [f64; 3],
    shell: Vec<Found>,
    cursor: usize,
    last: Option<(f64, u32)>,
    batch: usize,
    exhausted: bool,
    best: BinaryHeap<Found>,
    stack: Vec<(u32, f64)>,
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
        self.cursor = 0;
        self.last = None;
        self.batch = first_batch.max(1);
        self.exhausted = false;
    }

    /// The next nearest point, `None` once every point has been given.
    pub fn next(&mut self, tree: &PointTree) -> Option<Neighbour> {
        if self.cursor == self.shell.len() {
            if self.exhausted {
                return None;
            }
            self.refill(tree);
            if self.shell.is_empty() {
                return None;
            }
        }
        let found = self.shell[self.cursor];
        self.cursor += 1;
        let p = &tree.points[found.position as usize];
        let q = &self.query;
        let offset = [p[0] - q[0], p[1] - q[1], p[2] - q[2]];
        Some(Neighbour { index: found.index as usize, offset, squared: found.key })
    }

    /// The next `batch` points after `last`, sorted, into `shell`.
    fn refill(&mut self, tree: &PointTree) {
        let q = self.query;
        let wanted = self.batch;
        self.batch = self.batch.saturating_mul(2);
        self.best.clear();
        self.stack.clear();
        if !tree.nodes.is_empty() {
            self.stack.push((0, box_distance(&tree.nodes[0], &q)));
        }
        while let Some((id, nearest)) = self.stack.pop() {
            if self.best.len() == wanted && nearest > self.best.peek().unwrap().key {
                continue;
            }
            let node = &tree.nodes[id as usize];
            if let Some((last_key, _)) = self.last {
                if farthest_distance(node, &q) < last_key {
                    continue; // every point of it has been given
                }
            }
            if node.left == 0 {
                for position in node.start..node.end {
                    let p = &tree.points[position as usize];
                    let offset = [p[0] - q[0], p[1] - q[1], p[2] - q[2]];
                    let found =
                        Found { key: squared(&offset), index: tree.index[position as usize], position };
                    if let Some((last_key, last_index)) = self.last {
                        if !found.after(last_key, last_index) {
                            continue;
                        }
                    }
                    if self.best.len() < wanted {
                        self.best.push(found);
                    } else if found < *self.best.peek().unwrap() {
                        *self.best.peek_mut().unwrap() = found;
                    }
                }
            } else {
                let left = box_distance(&tree.nodes[node.left as usize], &q);
                let right = box_distance(&tree.nodes[node.right as usize], &q);
                // the nearer child on top of the stack, visited first
                if left <= right {
                    self.stack.push((node.right, right));
                    self.stack.push((node.left, left));
                } else {
                    self.stack.push((node.left, left));
                    self.stack.push((node.right, right));
                }
            }
        }
        self.shell.clear();
        self.shell.extend(self.best.drain());
        self.shell.sort_unstable();
        self.cursor = 0;
        self.exhausted = self.shell.len() < wanted;
        if let Some(last) = self.shell.last() {
            self.last = Some((last.key, last.index));
        }
    }
}

/// Squared distance from `q` to the node's box, never above that of any point inside it
/// (float subtraction, squaring and addition are monotone).
#[inline]
fn box_distance(node: &Node, q: &[f64; 3]) -> f64 {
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
    squared(&gap)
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
