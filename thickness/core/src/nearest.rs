//! The point of a mesh nearest to a point, for the inscribed sphere's shrinking rounds:
//! Embree visits the facets whose bounds come near it, and each facet's closest point is
//! computed in float64 in the mesh's own units, as libigl's `AABB::squared_distance` does.

use crate::caster::along;
use crate::embree::Scene;
use crate::facets::sub;
use rayon::prelude::*;

/// Queries per work item.
const QUERIES_PER_ITEM: usize = 64;
/// The query ball's margin beyond the nearest distance found, in local units: relative, and
/// absolute over the float32 rounding of Embree's triangles and of the query point (a few
/// 1e-8 in a unit-diagonal box), so that no facet that could be nearer is pruned.
const RELATIVE_MARGIN: f64 = 1e-6;
const ABSOLUTE_MARGIN: f64 = 4e-7;

/// A float64 dot product summed `(x0 y0 + x1 y1) + x2 y2`, the order libigl's (Eigen's)
/// squared distances come out of on this project's machines, where [`crate::caster::dot64`]
/// follows numpy's: the distances are then libigl's bit for bit (the tests).
#[inline]
fn dot(a: &[f64; 3], b: &[f64; 3]) -> f64 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}

/// The point of triangle `(a, b, c)` nearest to `p`: the Voronoi regions of its corners,
/// then of its edges, then its face (Ericson, Real-Time Collision Detection, 5.1.5).
pub fn closest_on_triangle(p: &[f64; 3], a: &[f64; 3], b: &[f64; 3], c: &[f64; 3]) -> [f64; 3] {
    let ab = sub(b, a);
    let ac = sub(c, a);
    let ap = sub(p, a);
    let (d1, d2) = (dot(&ab, &ap), dot(&ac, &ap));
    if d1 <= 0.0 && d2 <= 0.0 {
        return *a;
    }
    let bp = sub(p, b);
    let (d3, d4) = (dot(&ab, &bp), dot(&ac, &bp));
    if d3 >= 0.0 && d4 <= d3 {
        return *b;
    }
    let vc = d1 * d4 - d3 * d2;
    if vc <= 0.0 && d1 >= 0.0 && d3 <= 0.0 {
        return along(a, &ab, d1 / (d1 - d3));
    }
    let cp = sub(p, c);
    let (d5, d6) = (dot(&ab, &cp), dot(&ac, &cp));
    if d6 >= 0.0 && d5 <= d6 {
        return *c;
    }
    let vb = d5 * d2 - d1 * d6;
    if vb <= 0.0 && d2 >= 0.0 && d6 <= 0.0 {
        return along(a, &ac, d2 / (d2 - d6));
    }
    let va = d3 * d6 - d5 * d4;
    if va <= 0.0 && (d4 - d3) >= 0.0 && (d5 - d6) >= 0.0 {
        return along(b, &sub(c, b), (d4 - d3) / ((d4 - d3) + (d5 - d6)));
    }
    let denom = 1.0 / (va + vb + vc);
    let (v, w) = (vb * denom, vc * denom);
    along(&along(a, &ab, v), &ac, w)
}

/// A mesh in its own units, with the map to the local coordinates of its Embree scene:
/// `local = (x - centre) / diagonal`.
pub struct Mesh<'a> {
    pub vertices: &'a [[f64; 3]],
    pub triangles: &'a [[u32; 3]],
    pub centre: [f64; 3],
    pub diagonal: f64,
}

/// The nearest point found so far.
#[derive(Clone, Copy)]
pub struct Nearest {
    pub squared: f64,
    pub facet: i64,
    pub point: [f64; 3],
}

impl Mesh<'_> {
    /// The query ball, in local units, around a nearest distance `distance` (mesh units).
    fn ball(&self, distance: f64) -> f32 {
        let local = distance / self.diagonal * (1.0 + RELATIVE_MARGIN) + ABSOLUTE_MARGIN;
        (local as f32).next_up()
    }

    /// The point of the mesh nearest to `point` (mesh units), looked for within `bound` of
    /// it (every facet when none is that near). A tie in distance goes to the lower facet,
    /// so the answer does not depend on the order Embree visits the facets in.
    ///
    /// Embree visits the facets whose bounding boxes meet the ball and prunes by the ball's
    /// radius as it shrinks; a facet it visits may lie outside the ball, and the ball never
    /// grows, so a nearest point found beyond `bound` is looked for again over every facet.
    pub fn nearest(&self, scene: &Scene, point: &[f64; 3], bound: f64) -> Nearest {
        let local = std::array::from_fn(|a| ((point[a] - self.centre[a]) / self.diagonal) as f32);
        let within = |mut radius: f32| {
            let mut best = Nearest {
                squared: f64::INFINITY,
                facet: -1,
                point: [f64::NAN; 3],
            };
            scene.visit_near(local, radius, &mut |facet: u32| {
                let [a, b, c] = self.triangles[facet as usize].map(|v| &self.vertices[v as usize]);
                let closest = closest_on_triangle(point, a, b, c);
                let offset = sub(point, &closest);
                let squared = dot(&offset, &offset);
                let facet = facet as i64;
                if !(squared < best.squared || (squared == best.squared && facet < best.facet)) {
                    return None;
                }
                best = Nearest {
                    squared,
                    facet,
                    point: closest,
                };
                let shrunk = self.ball(squared.sqrt());
                (shrunk < radius).then(|| {
                    radius = shrunk;
                    shrunk
                })
            });
            best
        };
        let ball = self.ball(bound);
        let best = within(ball);
        if best.facet >= 0 && self.ball(best.squared.sqrt()) <= ball {
            best
        } else {
            // the bound was too small: every facet
            within(f32::INFINITY)
        }
    }
}

/// [`Mesh::nearest`] of every point, `bounds[i]` for `points[i]`, in parallel.
pub fn nearest_points(
    scene: &Scene,
    mesh: &Mesh,
    points: &[[f64; 3]],
    bounds: &[f64],
) -> Vec<Nearest> {
    points
        .par_iter()
        .zip(bounds)
        .with_min_len(QUERIES_PER_ITEM)
        .map(|(point, &bound)| mesh.nearest(scene, point, bound))
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn each_region_of_the_triangle_gives_its_nearest_point() {
        let [a, b, c] = [[0.0, 0.0, 0.0], [2.0, 0.0, 0.0], [0.0, 2.0, 0.0]];
        let cases = [
            ([-1.0, -1.0, 1.0], a),
            ([3.0, -0.5, 0.0], b),
            ([-0.5, 3.0, 2.0], c),
            ([1.0, -1.0, 0.5], [1.0, 0.0, 0.0]),
            ([-1.0, 0.5, 0.0], [0.0, 0.5, 0.0]),
            ([2.0, 2.0, -1.0], [1.0, 1.0, 0.0]),
            ([0.5, 0.25, 3.0], [0.5, 0.25, 0.0]),
        ];
        for (p, expected) in cases {
            assert_eq!(closest_on_triangle(&p, &a, &b, &c), expected, "{p:?}");
        }
    }
}
