//! A spatially coherent order of points: along the Morton (Z-order) curve.
//!
//! Rays cast in facet order start all over a mesh whose facet order is not spatially
//! coherent (a subdivided mesh, a scan), and each one walks a cold path of a BVH that no
//! longer fits the caches. Cast in Morton order of their origins, consecutive rays start
//! close together and share the BVH nodes they visit. Each ray's result is independent of
//! the order, so the values do not change.

use rayon::prelude::*;

/// Bits per axis of the code: 3 x 21 = 63 bits.
const BITS: u32 = 21;

/// Spread the low 21 bits of `v` so that bit `i` lands on bit `3 i`.
#[inline]
fn spread(v: u64) -> u64 {
    let mut x = v & 0x1f_ffff;
    x = (x | x << 32) & 0x1f_0000_0000_ffff;
    x = (x | x << 16) & 0x1f_0000_ff00_00ff;
    x = (x | x << 8) & 0x100f_00f0_0f00_f00f;
    x = (x | x << 4) & 0x10c3_0c30_c30c_30c3;
    x = (x | x << 2) & 0x1249_2492_4924_9249;
    x
}

/// The Morton code of `point` in the box `[lower, lower + extent]` (clamped into it).
#[inline]
pub fn morton_code(point: &[f64; 3], lower: &[f64; 3], extent: f64) -> u64 {
    let cells = (1u64 << BITS) as f64;
    let cell = |axis: usize| {
        let at = (point[axis] - lower[axis]) / extent * cells;
        // NaN and points outside the box go to the nearest cell of the box
        if at.is_nan() {
            0
        } else {
            at.clamp(0.0, cells - 1.0) as u64
        }
    };
    spread(cell(0)) | spread(cell(1)) << 1 | spread(cell(2)) << 2
}

/// The indices of `points` in Morton order of their cells (ties by index).
pub fn morton_order(points: &[[f64; 3]]) -> Vec<u32> {
    let mut lower = [f64::INFINITY; 3];
    let mut upper = [f64::NEG_INFINITY; 3];
    for p in points {
        for axis in 0..3 {
            if p[axis].is_finite() {
                lower[axis] = lower[axis].min(p[axis]);
                upper[axis] = upper[axis].max(p[axis]);
            }
        }
    }
    let extent = (0..3).map(|a| upper[a] - lower[a]).fold(0.0, f64::max);
    let extent = if extent > 0.0 && extent.is_finite() {
        extent
    } else {
        1.0
    };
    let mut keyed: Vec<(u64, u32)> = points
        .par_iter()
        .enumerate()
        .map(|(i, p)| (morton_code(p, &lower, extent), i as u32))
        .collect();
    keyed.par_sort_unstable();
    keyed.into_iter().map(|(_, i)| i).collect()
}

/// `0..n` in the order rays are cast: Morton order of `points` when `coherent`, else as given.
pub fn cast_order(points: &[[f64; 3]], coherent: bool) -> Vec<u32> {
    if coherent {
        morton_order(points)
    } else {
        (0..points.len() as u32).collect()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn spread_interleaves() {
        assert_eq!(spread(0b101), 0b1_000_001);
        assert_eq!(spread(0x1f_ffff).count_ones(), 21);
    }

    #[test]
    fn order_is_a_permutation_along_the_curve() {
        let points = [
            [1.0, 1.0, 1.0],
            [0.0, 0.0, 0.0],
            [0.9, 0.0, 0.0],
            [0.0, 0.0, 0.1],
        ];
        assert_eq!(morton_order(&points), vec![1, 3, 2, 0]);
    }
}
