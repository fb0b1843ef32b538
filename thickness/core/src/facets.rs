//! The caster's per-facet records, computed from the mesh in parallel: the float64 planes
//! hit lengths are measured from, and the float32 triangles Embree holds with what the
//! own-facet test needs of them. Each step is the numpy expression it replaced, in numpy's
//! order of operations (`tests/test_thickness_ray_caster.py` checks the bits against it),
//! so no per-facet temporary array of the mesh's size is ever held.

use crate::caster::{dot64, norm64 as norm, Facets, HitFacet, Tolerances};
use rayon::prelude::*;

/// `numpy.cross(a, b)` of two 3-vectors (no fused multiply-add, as numpy).
#[inline]
fn cross(a: &[f64; 3], b: &[f64; 3]) -> [f64; 3] {
    [
        a[1] * b[2] - a[2] * b[1],
        a[2] * b[0] - a[0] * b[2],
        a[0] * b[1] - a[1] * b[0],
    ]
}

/// `a / norm` where `norm > 0`, else zero (`numpy.divide(..., where=norm > 0)` into zeros).
#[inline]
fn unit(a: &[f64; 3], norm: f64) -> [f64; 3] {
    if norm > 0.0 {
        a.map(|x| x / norm)
    } else {
        [0.0; 3]
    }
}

/// `a - b`, component by component.
#[inline]
pub fn sub(a: &[f64; 3], b: &[f64; 3]) -> [f64; 3] {
    [a[0] - b[0], a[1] - b[1], a[2] - b[2]]
}

/// The three float32 corners Embree holds of facet `triangle` (local coordinates).
#[inline]
pub fn corners32(vertices: &[[f64; 3]], triangle: &[u32; 3]) -> [[f32; 3]; 3] {
    triangle.map(|v| vertices[v as usize].map(|x| x as f32))
}

/// The records of every facet of `triangles` over `vertices` (local coordinates).
///
/// `inward`: the facets' unit inward normals, kept beside their planes. The own-facet
/// clearance of a facet is `max(min_clearance, float32_error * longest float32 edge)`
/// ([`Tolerances`]), infinite where its float32 triangle is degenerate.
pub fn facet_records(
    vertices: &[[f64; 3]],
    triangles: &[[u32; 3]],
    inward: Option<&[[f64; 3]]>,
    tolerances: &Tolerances,
) -> Facets {
    let (min_clearance, float32_error) = (tolerances.min_clearance(), tolerances.float32_error);
    let nf = triangles.len();
    let zero_hit = HitFacet {
        normal: [0.0; 3],
        offset: 0.0,
        inward: [0.0; 3],
    };
    let mut facets = Facets {
        hit: vec![zero_hit; nf],
        has_inward: inward.is_some(),
        normal32: vec![[0.0; 3]; nf],
        corner32: vec![[0.0; 3]; nf],
        clearance: vec![0.0; nf],
    };
    facets
        .hit
        .par_iter_mut()
        .zip(facets.normal32.par_iter_mut())
        .zip(facets.corner32.par_iter_mut())
        .zip(facets.clearance.par_iter_mut())
        .enumerate()
        .for_each(|(f, (((hit, normal32), corner32), clearance))| {
            let c = triangles[f].map(|v| vertices[v as usize]);
            // the float64 plane
            let normal = cross(&sub(&c[1], &c[0]), &sub(&c[2], &c[0]));
            let plane_normal = unit(&normal, norm(&normal));
            *hit = HitFacet {
                normal: plane_normal,
                offset: dot64(&plane_normal, &c[0]),
                inward: inward.map_or([0.0; 3], |i| i[f]),
            };
            // the float32 triangle: its edges corner k - corner k-1, in float64
            let c32 = corners32(vertices, &triangles[f]).map(|p| p.map(f64::from));
            let edges = [
                sub(&c32[0], &c32[2]),
                sub(&c32[1], &c32[0]),
                sub(&c32[2], &c32[1]),
            ];
            let n32 = cross(&edges[1], &edges[2]);
            let n32_norm = norm(&n32);
            *normal32 = unit(&n32, n32_norm).map(|x| x as f32);
            *corner32 = c32[0].map(|x| x as f32);
            let longest = edges.iter().map(norm).fold(f64::NEG_INFINITY, f64::max);
            *clearance = if n32_norm == 0.0 {
                f32::INFINITY
            } else {
                min_clearance.max(float32_error * longest) as f32
            };
        });
    facets
}

#[cfg(test)]
mod tests {
    use super::*;

    /// `own_plane_clearance * ray_epsilon` = 1e-9 (to rounding), float32 error 1e-6.
    const TOLERANCES: Tolerances = Tolerances {
        ray_epsilon: 1e-6,
        grazing_cosine: 1e-3,
        max_recasts: 64,
        own_plane_clearance: 1e-3,
        float32_error: 1e-6,
    };

    #[test]
    fn a_right_triangle_has_its_plane_and_clearance() {
        let vertices = [[0.0, 0.0, 0.5], [0.25, 0.0, 0.5], [0.0, 0.25, 0.5]];
        let facets = facet_records(&vertices, &[[0, 1, 2]], None, &TOLERANCES);
        let hit = facets.hit[0];
        assert_eq!(hit.normal, [0.0, 0.0, 1.0]);
        assert_eq!(hit.offset, 0.5);
        assert_eq!(facets.normal32[0], [0.0, 0.0, 1.0]);
        // the longest edge is the hypotenuse, 0.25 sqrt 2
        let expected = (1e-6 * (0.25f64 * 0.25 + 0.25 * 0.25).sqrt()) as f32;
        assert_eq!(facets.clearance[0], expected);
        assert!(!facets.has_inward);
    }

    #[test]
    fn a_degenerate_triangle_has_no_plane_and_infinite_clearance() {
        let vertices = [[0.0, 0.0, 0.0], [0.5, 0.0, 0.0], [1.0, 0.0, 0.0]];
        let facets = facet_records(&vertices, &[[0, 1, 2]], None, &TOLERANCES);
        assert_eq!(facets.hit[0].normal, [0.0; 3]);
        assert_eq!(facets.normal32[0], [0.0; 3]);
        assert_eq!(facets.clearance[0], f32::INFINITY);
    }
}
