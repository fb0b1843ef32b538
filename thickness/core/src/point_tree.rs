//! A k-d tree over the half-diameter points with an incremental nearest-neighbour walk:
//! points come out in increasing squared distance, ties by index, for as long as the
//! caller asks, with no re-query from the start (Hjaltason and Samet's best-first search).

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

/// A node (`point == false`) or a point of the heap, keyed by squared distance; a node
/// comes before a point of the same key (it may hold a point of that key and a smaller
/// index), points of the same key by index.
#[derive(Clone, Copy)]
struct Entry {
    key: f64,
    point: bool,
    /// Node id, or the caller's index of the point.
    id: u32,
    /// Tree-order position of the point.
    position: u32,
}

impl PartialEq for Entry {
    fn eq(&self, other: &Self) -> bool {
        self.cmp(other) == Ordering::Equal
    }
}
impl Eq for Entry {}
impl PartialOrd for Entry {
    fn partial_cmp(&self, other: &Self) -> Option<Ordering> {
        Some(self.cmp(other))
    }
}
impl Ord for Entry {
    // reversed: BinaryHeap is a max-heap
    fn cmp(&self, other: &Self) -> Ordering {
        other
            .key
            .total_cmp(&self.key)
            .then(other.point.cmp(&self.point))
            .then(other.id.cmp(&self.id))
    }
}

/// One query's walk; reusable across queries (its heap keeps its allocation).
#[derive(Default)]
pub struct Walk {
    heap: BinaryHeap<Entry>,
    query: [f64; 3],
}

/// A point as the walk gives it: the caller's index, its offset from the query and the
/// squared length of that offset.
pub struct Neighbour {
    pub index: usize,
    pub offset: [f64; 3],
    pub squared: f64,
}

impl Walk {
    pub fn start(&mut self, tree: &PointTree, query: [f64; 3]) {
        self.heap.clear();
        self.query = query;
        if !tree.nodes.is_empty() {
            self.heap.push(Entry { key: 0.0, point: false, id: 0, position: 0 });
        }
    }

    /// The next nearest point, `None` once every point has been given.
    pub fn next(&mut self, tree: &PointTree) -> Option<Neighbour> {
        let q = self.query;
        while let Some(entry) = self.heap.pop() {
            if entry.point {
                let p = &tree.points[entry.position as usize];
                let offset = [p[0] - q[0], p[1] - q[1], p[2] - q[2]];
                return Some(Neighbour { index: entry.id as usize, offset, squared: entry.key });
            }
            let node = &tree.nodes[entry.id as usize];
            if node.left == 0 {
                for position in node.start..node.end {
                    let p = &tree.points[position as usize];
                    let offset = [p[0] - q[0], p[1] - q[1], p[2] - q[2]];
                    self.heap.push(Entry {
                        key: squared(&offset),
                        point: true,
                        id: tree.index[position as usize],
                        position,
                    });
                }
            } else {
                for child in [node.left, node.right] {
                    let box_key = box_distance(&tree.nodes[child as usize], &q);
                    self.heap.push(Entry { key: box_key, point: false, id: child, position: 0 });
                }
            }
        }
        None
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
