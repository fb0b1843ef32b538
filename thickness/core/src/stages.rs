//! The caster's stages over many rays, origins or queries, in parallel on the pool they are
//! installed on: first hits, the cones' shortest hits (the robust t's half-diameter
//! points), δ_SDF's rays and robust means, segment visibility and Algorithm 3. Each result
//! is that of its ray or query alone, so neither the threads nor the order change a bit.

use crate::caster::Caster;
use crate::morton;
use crate::parallel::{cone_direction, map_in_order, map_items_in_order, RAYS_PER_ITEM};
use crate::point_tree::PointTree;
use crate::robust_distance::{robust_distance_one, Query, Scratch};
use crate::sdf::{self, MeanScratch, Outliers};
use rayon::prelude::*;

/// Queries per work item of Algorithm 3.
const QUERIES_PER_ITEM: usize = 64;

/// Rays from `origins` along `directions`, each skipping the facet `ignore[i]` (-1: none)
/// and ending at `limit[i]`; all four of one length.
pub struct Rays<'a> {
    pub origins: &'a [[f64; 3]],
    pub directions: &'a [[f64; 3]],
    pub ignore: &'a [i64],
    pub limit: &'a [f64],
}

/// Cones of rays: ray `j` of cone `i` is `n + lam (cos(theta) x + sin(theta) y)`,
/// normalised, with `lam[i rays + j]`, `theta[i rays + j]` and the frame `(n, x, y)` of the
/// cone's origin (`thickness.rays.cone_directions.directions_from_draws`, step for step).
pub struct Cones<'a> {
    /// The frame of each origin: unit axis `n`, tangents `x` and `y`.
    pub normals: &'a [[f64; 3]],
    pub x: &'a [[f64; 3]],
    pub y: &'a [[f64; 3]],
    /// Rays per cone (at least one), and the draws of every cone's rays, `rays` a cone.
    pub rays: usize,
    pub lam: &'a [f64],
    pub theta: &'a [f64],
}

impl Cones<'_> {
    /// The direction of the ray of draw `draw` in the frame of origin `origin`.
    #[inline]
    fn direction(&self, origin: usize, draw: usize) -> [f64; 3] {
        let [n, x, y] = [self.normals[origin], self.x[origin], self.y[origin]];
        cone_direction(&n, &x, &y, self.lam[draw], self.theta[draw])
    }
}

/// Algorithm 3's queries: `points` with their unit `normals` and `facets` (-1: none), and
/// the local length `bound` at which a search that has seen nothing ends.
pub struct Queries<'a> {
    pub points: &'a [[f64; 3]],
    pub normals: &'a [[f64; 3]],
    pub facets: &'a [i64],
    pub bound: &'a [f64],
}

/// The first hit of every ray: `(length, facet)`, `(inf, -1)` where it hits nothing.
pub fn first_hits(caster: &Caster, rays: &Rays) -> (Vec<f64>, Vec<i64>) {
    let n = rays.origins.len();
    let mut length = vec![0.0; n];
    let mut facet = vec![0i64; n];
    length
        .par_chunks_mut(RAYS_PER_ITEM)
        .zip(facet.par_chunks_mut(RAYS_PER_ITEM))
        .enumerate()
        .for_each(|(item, (lengths, facets))| {
            let first = item * RAYS_PER_ITEM;
            for (i, (length, facet)) in lengths.iter_mut().zip(facets).enumerate() {
                let r = first + i;
                (*length, *facet) = caster.first_hit(
                    &rays.origins[r],
                    &rays.directions[r],
                    rays.ignore[r],
                    rays.limit[r],
                );
            }
        });
    (length, facet)
}

/// The shortest first hit (local length) of the cone of each origin `rows[i]`, unlimited,
/// skipping the origin's facet `ignore[rows[i]]`: cone `i` of `cones` holds its draws.
///
/// The rays of consecutive cones (neighbours in Morton order, so close in origin and
/// direction) go to Embree 16 at a time, a packet spanning cones where a cone has fewer
/// rays; each ray's answer is its single ray's ([`Caster::first_hits16`]). `in_order`: the
/// cones are cast in the order of `rows`, which the caller has put in Morton order with its
/// samples' arrays (so that they are read in sequence, not all over memory).
pub fn cone_minima(
    caster: &Caster,
    origins: &[[f64; 3]],
    cones: &Cones,
    ignore: &[i64],
    rows: &[i64],
    in_order: bool,
) -> Vec<f64> {
    let rays = cones.rays;
    let per_item = (RAYS_PER_ITEM / rays).max(1);
    let order = if in_order {
        (0..rows.len() as u32).collect()
    } else {
        let starts: Vec<[f64; 3]> = rows.iter().map(|&r| origins[r as usize]).collect();
        morton::cast_order(&starts, caster.coherent)
    };
    let init = || (Vec::new(), Vec::new(), Vec::new());
    map_items_in_order(
        &order,
        per_item,
        init,
        |indices, minima, (directions, samples, hits)| {
            directions.clear();
            samples.clear();
            for &i in indices {
                let i = i as usize;
                let sample = rows[i] as usize;
                directions
                    .extend((i * rays..(i + 1) * rays).map(|ray| cones.direction(sample, ray)));
                samples.extend(std::iter::repeat_n(sample, rays));
            }
            hits.resize(directions.len(), (0.0, 0i64));
            for ((packet, lanes), out) in directions
                .chunks(16)
                .zip(samples.chunks(16))
                .zip(hits.chunks_mut(16))
            {
                caster.first_hits16(
                    packet,
                    |lane| origins[lanes[lane]],
                    |lane| ignore[lanes[lane]],
                    out,
                );
            }
            for (minimum, cone) in minima.iter_mut().zip(hits.chunks(rays)) {
                *minimum = cone.iter().map(|hit| hit.0).fold(f64::INFINITY, f64::min);
            }
        },
    )
}

/// δ_SDF's rays of a block of facets and the outlier-robust mean (`rule`) of each facet's
/// lengths, in the mesh's units (local lengths times `diagonal`).
///
/// Facet `i` casts from `origins[i]` its inward normal (the axis of its cone), then the rays
/// of its cone, skipping its own facet `facets[i]`. A ray counts when it hits a facet
/// whose inward normal points against it. No per-ray array is held: each facet's lengths
/// live in a buffer of its worker.
pub fn sdf_cone_means(
    caster: &Caster,
    origins: &[[f64; 3]],
    cones: &Cones,
    facets: &[i64],
    diagonal: f64,
    rule: Outliers,
) -> Vec<f64> {
    let rays = cones.rays;
    let per_item = (RAYS_PER_ITEM / (rays + 1)).max(1);
    let order = morton::cast_order(origins, caster.coherent);
    let init = || (Vec::new(), Vec::new(), Vec::new(), MeanScratch::default());
    map_in_order(
        &order,
        per_item,
        init,
        |i, (directions, hits, lengths, scratch)| {
            directions.clear();
            directions.push(cones.normals[i]);
            directions.extend((i * rays..(i + 1) * rays).map(|draw| cones.direction(i, draw)));
            // the rays of one origin go to Embree 16 at a time: they start together
            hits.resize(directions.len(), (0.0, 0i64));
            for (packet, out) in directions.chunks(16).zip(hits.chunks_mut(16)) {
                caster.first_hits16(packet, |_| origins[i], |_| facets[i], out);
            }
            lengths.clear();
            lengths.extend(directions.iter().zip(hits.iter()).map(
                |(direction, &(length, hit))| {
                    if hit >= 0 && caster.faces(hit, direction) {
                        length * diagonal
                    } else {
                        f64::NAN
                    }
                },
            ));
            sdf::robust_mean(lengths, rule, scratch)
        },
    )
}

/// Whether each open segment `(origins[i], origins[i] + offsets[i])` is clear of the
/// surface, but for the facet `ignore[i]`: one occlusion ray each.
pub fn segments_clear(
    caster: &Caster,
    origins: &[[f64; 3]],
    offsets: &[[f64; 3]],
    ignore: &[i64],
) -> Vec<bool> {
    let mut clear = vec![false; origins.len()];
    clear
        .par_iter_mut()
        .enumerate()
        .with_min_len(RAYS_PER_ITEM)
        .for_each(|(i, value)| {
            *value = caster.segment_clear(&origins[i], &offsets[i], ignore[i]);
        });
    clear
}

/// Algorithm 3 for every query, the `k` nearest visible points of `tree` within `d_max`
/// (local length): `(sums, counts)`, the sum of squared distances to the visible points
/// counted and their number.
pub fn robust_distances(
    caster: &Caster,
    tree: &PointTree,
    queries: &Queries,
    k: usize,
    d_max: f64,
) -> (Vec<f64>, Vec<i64>) {
    let order = morton::cast_order(queries.points, caster.coherent);
    let results = map_in_order(&order, QUERIES_PER_ITEM, Scratch::default, |i, scratch| {
        let query = Query {
            point: queries.points[i],
            normal: queries.normals[i],
            facet: queries.facets[i],
            bound_squared: queries.bound[i] * queries.bound[i],
        };
        let (total, visible) = robust_distance_one(caster, tree, &query, k, d_max * d_max, scratch);
        (total, visible as i64)
    });
    results.into_iter().unzip()
}
