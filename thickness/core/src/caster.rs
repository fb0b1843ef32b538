//! First hits and segment visibility against one mesh: the arithmetic of
//! `thickness.rays.ray_caster.RayCaster` (float32 rays, float64 distances from the facets'
//! planes that `facets.rs` sets up), one ray at a time, so that both give the same bits.

use crate::embree::{Ray, Ray16, RayHit16, Scene, Valid16, INVALID_ID};
use std::cell::Cell;
use std::cmp::Ordering;

/// Embree's "no limit" ray length, in local (unit-diagonal) coordinates: a sentinel, not a
/// tolerance (no length of a unit-diagonal mesh comes near it), the same as
/// `thickness.rays.ray_caster.UNLIMITED`.
pub const UNLIMITED: f64 = 1e30;

/// The tolerances of `thickness/rays/tolerances.py`, one field per constant of the same
/// name (lower case), passed in so that they live in one place. Lengths are relative to the
/// bounding-box diagonal, as the caster's local coordinates are.
#[derive(Clone, Copy)]
pub struct Tolerances {
    /// `RAY_EPSILON`: hits closer than this to a ray's origin (or to a segment's ends) are
    /// ignored, and rays start this far along.
    pub ray_epsilon: f64,
    /// `GRAZING_COSINE`: below this cosine to a facet's plane normal a ray's hit length is
    /// Embree's own; an occluded segment that does not leave its own facet's plane at a
    /// cosine above it is re-cast.
    pub grazing_cosine: f64,
    /// `MAX_RECASTS`: re-casts of a ray that hit its own facet.
    pub max_recasts: usize,
    /// `OWN_PLANE_CLEARANCE`: the least own-facet clearance, in units of `ray_epsilon`.
    pub own_plane_clearance: f64,
    /// `FLOAT32_ERROR`: the bound on Embree's float32 error in a distance to a facet's
    /// plane, per unit of the facet's longest edge.
    pub float32_error: f64,
}

impl Tolerances {
    /// The least own-facet clearance as a length: `own_plane_clearance * ray_epsilon`.
    #[inline]
    pub fn min_clearance(&self) -> f64 {
        self.own_plane_clearance * self.ray_epsilon
    }
}

/// What a first hit reads of the facet it hits, in one 64-byte record, a cache line: the hit
/// facets of neighbouring rays lie all over the facet arrays of a large mesh, and one
/// record costs one cache miss per ray where three arrays cost three.
#[repr(C, align(64))]
#[derive(Clone, Copy)]
pub struct HitFacet {
    /// Unit normal and offset of the facet's float64 plane (local coordinates).
    pub normal: [f64; 3],
    pub offset: f64,
    /// The facet's unit inward normal (mesh frame), which δ_SDF checks its hits against;
    /// zero when the caster was built without them.
    pub inward: [f64; 3],
}

const _: () = assert!(std::mem::size_of::<HitFacet>() == 64);

/// Per-facet data the caster needs besides the scene.
pub struct Facets {
    pub hit: Vec<HitFacet>,
    /// Whether `hit[f].inward` holds the inward normals.
    pub has_inward: bool,
    /// Unit normal and first corner of the float32 triangle Embree holds.
    pub normal32: Vec<[f32; 3]>,
    pub corner32: Vec<[f32; 3]>,
    /// Height above its own facet's plane beyond which a start cannot hit that facet.
    pub clearance: Vec<f32>,
}

pub struct Caster {
    pub scene: Scene,
    pub facets: Facets,
    pub tolerances: Tolerances,
    /// Cast the rays of the cone stages and the searches in Morton order of their origins
    /// (`morton.rs`), else in the callers' order; the values are the same.
    pub coherent: bool,
}

thread_local! {
    /// Rays and occlusion rays this thread has cast since [`take_ray_counts`]: counted per
    /// thread, as a shared atomic counter would bounce between the cores on every ray.
    static RAY_COUNTS: Cell<[u64; 2]> = const { Cell::new([0, 0]) };
}

#[inline]
fn count_rays(rays: u64, occlusion_rays: u64) {
    RAY_COUNTS.with(|counts| {
        let [r, o] = counts.get();
        counts.set([r + rays, o + occlusion_rays]);
    });
}

/// `[rays, occlusion rays]` this thread has cast since the last call.
pub fn take_ray_counts() -> [u64; 2] {
    RAY_COUNTS.with(|counts| counts.replace([0, 0]))
}

/// One visibility segment, set up in float32 as Embree will see it.
#[derive(Clone, Copy, Default)]
pub struct Segment {
    pub ray: Ray,
    /// The segment's float32 length.
    pub length: f32,
}

/// A float64 dot product summed as numpy's `einsum("ij,ij->i")` sums three terms on this
/// project's machines (two-lane SIMD: `(x0 + x2) + x1`), so that the core reproduces the
/// numpy implementation it replaced bit for bit.
#[inline]
pub fn dot64(a: &[f64; 3], b: &[f64; 3]) -> f64 {
    (a[0] * b[0] + a[2] * b[2]) + a[1] * b[1]
}

/// `numpy.linalg.norm` of a float64 3-vector: the squares summed `(x0 + x1) + x2`, as
/// `numpy.add.reduce` sums them.
#[inline]
pub fn norm64(a: &[f64; 3]) -> f64 {
    ((a[0] * a[0] + a[1] * a[1]) + a[2] * a[2]).sqrt()
}

/// A float32 dot product summed as numpy's float32 `einsum` sums three terms (four-lane
/// SIMD: `(x0 + x1) + x2`).
#[inline]
fn dot32(a: &[f32; 3], b: &[f32; 3]) -> f32 {
    (a[0] * b[0] + a[1] * b[1]) + a[2] * b[2]
}

/// `origin + length * direction`, as numpy computes it (no fused multiply-add).
#[inline]
pub fn along(origin: &[f64; 3], direction: &[f64; 3], length: f64) -> [f64; 3] {
    [
        origin[0] + length * direction[0],
        origin[1] + length * direction[1],
        origin[2] + length * direction[2],
    ]
}

/// The float32 ray Embree casts for a float64 start, direction and length limit.
#[inline]
fn embree_ray(origin: &[f64; 3], direction: &[f64; 3], limit: f64) -> Ray {
    Ray::new(
        [origin[0] as f32, origin[1] as f32, origin[2] as f32],
        [
            direction[0] as f32,
            direction[1] as f32,
            direction[2] as f32,
        ],
        limit.min(UNLIMITED) as f32,
    )
}

#[inline]
fn sign32(x: f32) -> f32 {
    if x > 0.0 {
        1.0
    } else if x < 0.0 {
        -1.0
    } else {
        x // 0 stays 0, NaN stays NaN, as numpy.sign
    }
}

impl Caster {
    /// `RayCaster._intersect` for one ray: the facet hit and its distance along the ray, from
    /// that facet's float64 plane (Embree's own float32 distance where the ray grazes it).
    #[inline]
    fn intersect(&self, origin: &[f64; 3], direction: &[f64; 3], limit: f64) -> (f64, i64) {
        let ray = embree_ray(origin, direction, limit);
        count_rays(1, 0);
        let (facet, tfar) = self.scene.intersect(&ray);
        self.hit_length(origin, direction, limit, facet, tfar)
    }

    /// The length of a hit Embree reported (`facet`, at its distance `tfar`).
    #[inline]
    fn hit_length(
        &self,
        origin: &[f64; 3],
        direction: &[f64; 3],
        limit: f64,
        facet: u32,
        tfar: f32,
    ) -> (f64, i64) {
        if facet == INVALID_ID {
            return (f64::INFINITY, -1);
        }
        let plane = &self.facets.hit[facet as usize];
        let along = dot64(direction, &plane.normal);
        if along.abs() < self.tolerances.grazing_cosine {
            return (tfar as f64, facet as i64);
        }
        let towards = plane.offset - dot64(origin, &plane.normal);
        ((towards / along).max(0.0).min(limit), facet as i64)
    }

    /// Start loading the record of facet `facet` (none for `INVALID_ID`) into the cache.
    #[inline]
    fn prefetch_facet(&self, facet: u32) {
        if let Some(record) = self.facets.hit.get(facet as usize) {
            #[cfg(target_arch = "x86_64")]
            // SAFETY: a prefetch is a hint; it reads nothing and cannot fault.
            unsafe {
                use std::arch::x86_64::{_mm_prefetch, _MM_HINT_T0};
                _mm_prefetch::<_MM_HINT_T0>(record as *const HitFacet as *const i8);
            }
        }
    }

    /// Whether facet `facet` faces a ray of `direction`: its inward normal points against it.
    #[inline]
    pub fn faces(&self, facet: i64, direction: &[f64; 3]) -> bool {
        -dot64(&self.facets.hit[facet as usize].inward, direction) > 0.0
    }

    /// [`Caster::first_hit`] of up to 16 unlimited rays cast as one packet: ray `lane` leaves
    /// `origin(lane)` along `directions[lane]`, skipping the facet `ignore(lane)`, and
    /// `hits[lane]` receives its `(length, facet)`. A ray whose first hit is its own facet is
    /// settled by [`Caster::first_hit`] alone, so every ray's answer is the single ray's.
    pub fn first_hits16(
        &self,
        directions: &[[f64; 3]],
        origin: impl Fn(usize) -> [f64; 3],
        ignore: impl Fn(usize) -> i64,
        hits: &mut [(f64, i64)],
    ) {
        debug_assert!(directions.len() <= 16 && hits.len() == directions.len());
        let eps = self.tolerances.ray_epsilon;
        let limit = UNLIMITED - eps;
        let mut starts = [[0.0; 3]; 16];
        let (valid, mut packet) =
            RayHit16::new(directions.iter().zip(&mut starts).enumerate().map(
                |(lane, (direction, start))| {
                    *start = along(&origin(lane), direction, eps);
                    embree_ray(start, direction, limit)
                },
            ));
        count_rays(directions.len() as u64, 0);
        self.scene.intersect16(&valid, &mut packet);
        for &facet in &packet.hit.prim_id[..directions.len()] {
            self.prefetch_facet(facet);
        }
        for (lane, (direction, start)) in directions.iter().zip(&starts).enumerate() {
            let (hit_at, facet) = self.hit_length(
                start,
                direction,
                limit,
                packet.hit.prim_id[lane],
                packet.ray.tfar[lane],
            );
            let own = ignore(lane);
            hits[lane] = if facet < 0 {
                (f64::INFINITY, -1)
            } else if facet != own {
                (eps + hit_at, facet)
            } else {
                self.first_hit(&origin(lane), direction, own, UNLIMITED)
            };
        }
    }

    /// `RayCaster.first_hit_local` for one ray: distance and facet of the first hit past
    /// `ray_epsilon`, skipping the facet `ignore` (re-cast past it), within `limit`.
    pub fn first_hit(
        &self,
        origin: &[f64; 3],
        direction: &[f64; 3],
        ignore: i64,
        limit: f64,
    ) -> (f64, i64) {
        let eps = self.tolerances.ray_epsilon;
        if limit <= eps {
            return (f64::INFINITY, -1);
        }
        let (hit_at, facet) =
            self.intersect(&along(origin, direction, eps), direction, limit - eps);
        if facet < 0 {
            return (f64::INFINITY, -1);
        }
        if facet != ignore {
            return (eps + hit_at, facet);
        }
        // a hit of the ray's own facet is a float32 rounding artefact: cast again past it
        let mut start = (eps + hit_at) + eps;
        for _ in 0..self.tolerances.max_recasts {
            // past the limit, or NaN
            if start.partial_cmp(&limit) != Some(Ordering::Less) {
                break;
            }
            let (hit_at, facet) =
                self.intersect(&along(origin, direction, start), direction, limit - start);
            if facet < 0 {
                break;
            }
            if facet != ignore {
                return (start + hit_at, facet);
            }
            start = start + hit_at + eps;
        }
        (f64::INFINITY, -1)
    }

    /// The float32 occlusion ray of the open segment `(origin, origin + offset)`, or `None`
    /// when the segment is too short to test (it is then clear).
    #[inline]
    pub fn segment(&self, origin: &[f64; 3], offset: &[f64; 3]) -> Option<Segment> {
        let eps32 = self.tolerances.ray_epsilon as f32;
        let two_eps32 = (2.0 * self.tolerances.ray_epsilon) as f32;
        let o = [offset[0] as f32, offset[1] as f32, offset[2] as f32];
        let length = dot32(&o, &o).sqrt();
        // too short, or NaN
        if length.partial_cmp(&two_eps32) != Some(Ordering::Greater) {
            return None;
        }
        let direction = [o[0] / length, o[1] / length, o[2] / length];
        let start = [
            origin[0] as f32 + eps32 * direction[0],
            origin[1] as f32 + eps32 * direction[1],
            origin[2] as f32 + eps32 * direction[2],
        ];
        let tfar = (length - two_eps32).min(UNLIMITED as f32);
        Some(Segment {
            ray: Ray::new(start, direction, tfar),
            length,
        })
    }

    /// Settle an occluded segment from `origin` whose origin lies on facet `own` (-1: none):
    /// only a start within rounding of its own facet's plane, or heading towards it, can be
    /// occluded by that facet alone, and is cast again as a first-hit ray skipping it.
    pub fn occluded_segment_clear(&self, origin: &[f64; 3], segment: &Segment, own: i64) -> bool {
        if own < 0 {
            return false;
        }
        let f = own as usize;
        let normal = &self.facets.normal32[f];
        let corner = &self.facets.corner32[f];
        let start = &segment.ray.org;
        let relative = [
            start[0] - corner[0],
            start[1] - corner[1],
            start[2] - corner[2],
        ];
        let height = dot32(&relative, normal);
        let rising = dot32(&segment.ray.dir, normal) * sign32(height);
        let grazing = self.tolerances.grazing_cosine as f32;
        if height.abs() > self.facets.clearance[f] && rising > grazing {
            return false;
        }
        let direction = segment.ray.dir.map(|x| x as f64);
        let limit = (segment.length - self.tolerances.ray_epsilon as f32) as f64;
        self.first_hit(origin, &direction, own, limit).1 < 0
    }

    /// `RayCaster.segments_clear_local` for one segment, with a single occlusion ray.
    pub fn segment_clear(&self, origin: &[f64; 3], offset: &[f64; 3], own: i64) -> bool {
        let Some(segment) = self.segment(origin, offset) else {
            return true;
        };
        count_rays(1, 1);
        if !self.scene.occluded(&segment.ray) {
            return true;
        }
        self.occluded_segment_clear(origin, &segment, own)
    }

    /// Visibility of segments that share their origin (one query's candidates): the
    /// segments are sorted by direction and cast 16 at a time. `clear[i]` receives the
    /// answer for `offsets[i]`. `scratch` holds buffers reused between calls.
    pub fn segments_clear_from(
        &self,
        origin: &[f64; 3],
        offsets: &[[f64; 3]],
        own: i64,
        clear: &mut Vec<bool>,
        scratch: &mut PacketScratch,
    ) {
        clear.clear();
        clear.resize(offsets.len(), true);
        let PacketScratch {
            segments,
            rows,
            buckets,
            order,
            counts,
        } = scratch;
        segments.clear();
        rows.clear();
        buckets.clear();
        for (row, offset) in offsets.iter().enumerate() {
            if let Some(segment) = self.segment(origin, offset) {
                buckets.push(direction_bucket(&segment.ray.dir));
                segments.push(segment);
                rows.push(row);
            }
        }
        sort_by_bucket(buckets, order, counts);
        count_rays(segments.len() as u64, segments.len() as u64);
        let mut packet = Ray16::default();
        for lanes in order.chunks(16) {
            let mut valid = Valid16::default();
            for (lane, &i) in lanes.iter().enumerate() {
                packet.set(lane, &segments[i].ray);
                valid.0[lane] = -1;
            }
            self.scene.occluded16(&valid, &mut packet);
            for (lane, &i) in lanes.iter().enumerate() {
                if packet.tfar[lane] < 0.0 {
                    clear[rows[i]] = self.occluded_segment_clear(origin, &segments[i], own);
                }
            }
        }
    }
}

/// Buffers of [`Caster::segments_clear_from`], kept per worker thread.
#[derive(Default)]
pub struct PacketScratch {
    segments: Vec<Segment>,
    rows: Vec<usize>,
    /// Each segment's [`direction_bucket`].
    buckets: Vec<u8>,
    order: Vec<usize>,
    counts: Vec<usize>,
}

/// Directions are bucketed by cube-map face and a 4 x 4 grid on it.
const DIRECTION_BUCKETS: usize = 6 * 16;

#[inline]
fn direction_bucket(d: &[f32; 3]) -> u8 {
    let a = [d[0].abs(), d[1].abs(), d[2].abs()];
    let axis = if a[0] >= a[1] && a[0] >= a[2] {
        0
    } else if a[1] >= a[2] {
        1
    } else {
        2
    };
    let (first, second) = ((axis + 1) % 3, (axis + 2) % 3);
    // the quarter of [-a, a] that x falls in, by comparisons (the divisions had 8% of
    // the samples of a profile of t's search on the paper's sphere); a bucket only groups rays into packets
    let half = 0.5 * a[axis];
    let cell = |x: f32| usize::from(x >= -half) + usize::from(x >= 0.0) + usize::from(x >= half);
    let face = 2 * axis + usize::from(d[axis] < 0.0);
    (16 * face + 4 * cell(d[first]) + cell(d[second])) as u8
}

/// `order`: the indices of `buckets` grouped by bucket (a counting sort, stable).
fn sort_by_bucket(buckets: &[u8], order: &mut Vec<usize>, counts: &mut Vec<usize>) {
    counts.clear();
    counts.resize(DIRECTION_BUCKETS + 1, 0);
    for &bucket in buckets {
        counts[bucket as usize + 1] += 1;
    }
    for bucket in 0..DIRECTION_BUCKETS {
        counts[bucket + 1] += counts[bucket];
    }
    order.clear();
    order.resize(buckets.len(), 0);
    for (i, &bucket) in buckets.iter().enumerate() {
        order[counts[bucket as usize]] = i;
        counts[bucket as usize] += 1;
    }
}
