//! Embree 4, loaded at run time from the library embreex's wheel ships.
//!
//! Only the calls the estimators need are declared. The library is found by Python
//! (`importlib.metadata.files("embreex")`) and its path handed to [`load`], so no system
//! Embree and no build-time linking are needed.

use libloading::Library;
use rayon::prelude::*;
use std::cell::RefCell;
use std::ffi::{c_char, c_int, c_uint, c_void};
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::OnceLock;

pub const INVALID_ID: u32 = u32::MAX;
const SCENE_FLAG_ROBUST: c_int = 1 << 2;
const GEOMETRY_TYPE_TRIANGLE: c_int = 0;
const BUFFER_TYPE_INDEX: c_int = 0;
const BUFFER_TYPE_VERTEX: c_int = 1;
const FORMAT_UINT3: c_int = 0x5003;
const FORMAT_FLOAT3: c_int = 0x9003;

/// `RTCRay`, which Embree requires 16-byte aligned (its loads are aligned SSE loads: a
/// 4-byte-aligned ray on the stack crashes `rtcOccluded1` now and then).
#[repr(C, align(16))]
#[derive(Clone, Copy, Default)]
pub struct Ray {
    pub org: [f32; 3],
    pub tnear: f32,
    pub dir: [f32; 3],
    pub time: f32,
    pub tfar: f32,
    pub mask: u32,
    pub id: u32,
    pub flags: u32,
}

impl Ray {
    pub fn new(org: [f32; 3], dir: [f32; 3], tfar: f32) -> Ray {
        Ray {
            org,
            tnear: 0.0,
            dir,
            time: 0.0,
            tfar,
            mask: u32::MAX,
            id: 0,
            flags: 0,
        }
    }
}

const _: () = assert!(std::mem::size_of::<Ray>() == 48 && std::mem::align_of::<Ray>() == 16);

/// `RTCHit`, padded to 48 bytes: Embree 4.4 may append `instPrimID`, and the hit is
/// 16-byte aligned either way, so the fields read here sit at the same offsets.
#[repr(C)]
#[derive(Clone, Copy, Default)]
pub struct Hit {
    pub ng: [f32; 3],
    pub u: f32,
    pub v: f32,
    pub prim_id: u32,
    pub geom_id: u32,
    pub inst_id: u32,
    pub _rest: [u32; 4],
}

/// `RTCRayHit`, which Embree requires 16-byte aligned.
#[repr(C, align(16))]
#[derive(Clone, Copy, Default)]
pub struct RayHit {
    pub ray: Ray,
    pub hit: Hit,
}

const _: () = assert!(std::mem::size_of::<Hit>() == 48 && std::mem::size_of::<RayHit>() == 96);
const _: () = assert!(std::mem::size_of::<Ray16>() == 768 && std::mem::align_of::<Ray16>() == 64);

/// `RTCRay16`, structure of arrays, which Embree requires 64-byte aligned.
#[repr(C, align(64))]
#[derive(Clone, Copy)]
pub struct Ray16 {
    pub org_x: [f32; 16],
    pub org_y: [f32; 16],
    pub org_z: [f32; 16],
    pub tnear: [f32; 16],
    pub dir_x: [f32; 16],
    pub dir_y: [f32; 16],
    pub dir_z: [f32; 16],
    pub time: [f32; 16],
    pub tfar: [f32; 16],
    pub mask: [u32; 16],
    pub id: [u32; 16],
    pub flags: [u32; 16],
}

impl Default for Ray16 {
    fn default() -> Ray16 {
        Ray16 {
            org_x: [0.0; 16],
            org_y: [0.0; 16],
            org_z: [0.0; 16],
            tnear: [0.0; 16],
            dir_x: [0.0; 16],
            dir_y: [0.0; 16],
            dir_z: [0.0; 16],
            time: [0.0; 16],
            tfar: [0.0; 16],
            mask: [u32::MAX; 16],
            id: [0; 16],
            flags: [0; 16],
        }
    }
}

impl Ray16 {
    pub fn set(&mut self, lane: usize, ray: &Ray) {
        self.org_x[lane] = ray.org[0];
        self.org_y[lane] = ray.org[1];
        self.org_z[lane] = ray.org[2];
        self.dir_x[lane] = ray.dir[0];
        self.dir_y[lane] = ray.dir[1];
        self.dir_z[lane] = ray.dir[2];
        self.tfar[lane] = ray.tfar;
    }
}

/// `RTCHit16`, structure of arrays, with room for Embree 4.4's optional `instPrimID` at its
/// end (the fields read here sit at the same offsets either way).
#[repr(C, align(64))]
#[derive(Clone, Copy)]
pub struct Hit16 {
    pub ng_x: [f32; 16],
    pub ng_y: [f32; 16],
    pub ng_z: [f32; 16],
    pub u: [f32; 16],
    pub v: [f32; 16],
    pub prim_id: [u32; 16],
    pub geom_id: [u32; 16],
    pub inst_id: [u32; 16],
    pub _inst_prim_id: [u32; 16],
}

/// `RTCRayHit16`, which Embree requires 64-byte aligned.
#[repr(C, align(64))]
#[derive(Clone, Copy)]
pub struct RayHit16 {
    pub ray: Ray16,
    pub hit: Hit16,
}

impl RayHit16 {
    /// A packet of `rays` (at most 16), the other lanes invalid, every hit reset.
    pub fn new(rays: impl IntoIterator<Item = Ray>) -> (Valid16, RayHit16) {
        let mut valid = Valid16::default();
        let mut packet = RayHit16 {
            ray: Ray16::default(),
            hit: Hit16 {
                ng_x: [0.0; 16],
                ng_y: [0.0; 16],
                ng_z: [0.0; 16],
                u: [0.0; 16],
                v: [0.0; 16],
                prim_id: [INVALID_ID; 16],
                geom_id: [INVALID_ID; 16],
                inst_id: [INVALID_ID; 16],
                _inst_prim_id: [INVALID_ID; 16],
            },
        };
        for (lane, ray) in rays.into_iter().take(16).enumerate() {
            packet.ray.set(lane, &ray);
            valid.0[lane] = -1;
        }
        (valid, packet)
    }
}

/// `RTCPointQuery`: a ball Embree visits the facets near.
#[repr(C, align(16))]
struct PointQuery {
    x: f32,
    y: f32,
    z: f32,
    time: f32,
    radius: f32,
}

/// `RTCPointQueryContext`, zeroed: no instance on its stack (`instStackSize` 0), whatever
/// the instance levels and optional fields of the library's build (they fit in 1 KB).
#[repr(C, align(16))]
struct PointQueryContext([u32; 256]);

/// `RTCPointQueryFunctionArguments`.
#[repr(C)]
struct PointQueryArguments {
    query: *mut PointQuery,
    user: *mut c_void,
    prim_id: c_uint,
    geom_id: c_uint,
    context: *mut PointQueryContext,
    similarity_scale: f32,
}

type PointQueryFunction = unsafe extern "C" fn(*mut PointQueryArguments) -> bool;

/// The valid mask of a 16-ray packet (-1 valid, 0 not), 64-byte aligned as Embree requires.
#[repr(C, align(64))]
#[derive(Clone, Copy, Default)]
pub struct Valid16(pub [i32; 16]);

type Handle = *mut c_void;

struct Api {
    _library: Library,
    new_device: unsafe extern "C" fn(*const c_char) -> Handle,
    release_device: unsafe extern "C" fn(Handle),
    get_device_error: unsafe extern "C" fn(Handle) -> c_int,
    new_scene: unsafe extern "C" fn(Handle) -> Handle,
    set_scene_flags: unsafe extern "C" fn(Handle, c_int),
    new_geometry: unsafe extern "C" fn(Handle, c_int) -> Handle,
    set_new_geometry_buffer:
        unsafe extern "C" fn(Handle, c_int, c_uint, c_int, usize, usize) -> *mut c_void,
    commit_geometry: unsafe extern "C" fn(Handle),
    attach_geometry: unsafe extern "C" fn(Handle, Handle) -> c_uint,
    release_geometry: unsafe extern "C" fn(Handle),
    commit_scene: unsafe extern "C" fn(Handle),
    release_scene: unsafe extern "C" fn(Handle),
    intersect1: unsafe extern "C" fn(Handle, *mut RayHit, *mut c_void),
    occluded1: unsafe extern "C" fn(Handle, *mut Ray, *mut c_void),
    occluded16: unsafe extern "C" fn(*const Valid16, Handle, *mut Ray16, *mut c_void),
    intersect16: unsafe extern "C" fn(*const Valid16, Handle, *mut RayHit16, *mut c_void),
    point_query: unsafe extern "C" fn(
        Handle,
        *mut PointQuery,
        *mut PointQueryContext,
        Option<PointQueryFunction>,
        *mut c_void,
    ) -> bool,
}

static API: OnceLock<Api> = OnceLock::new();

/// Open the Embree 4 library at `path` (once per process) and resolve its functions.
pub fn load(path: &str) -> Result<(), String> {
    if API.get().is_some() {
        return Ok(());
    }
    // SAFETY: loading Embree runs its (TBB) initialisers, which have no preconditions.
    let library = unsafe { Library::new(path) }
        .map_err(|error| format!("cannot load Embree from {path}: {error}"))?;
    macro_rules! symbol {
        ($name:literal) => {
            // SAFETY: the declared type is the C signature of this Embree 4 function.
            *unsafe { library.get($name) }.map_err(|error| {
                format!("{path} lacks {}: {error}", String::from_utf8_lossy($name))
            })?
        };
    }
    let api = Api {
        new_device: symbol!(b"rtcNewDevice"),
        release_device: symbol!(b"rtcReleaseDevice"),
        get_device_error: symbol!(b"rtcGetDeviceError"),
        new_scene: symbol!(b"rtcNewScene"),
        set_scene_flags: symbol!(b"rtcSetSceneFlags"),
        new_geometry: symbol!(b"rtcNewGeometry"),
        set_new_geometry_buffer: symbol!(b"rtcSetNewGeometryBuffer"),
        commit_geometry: symbol!(b"rtcCommitGeometry"),
        attach_geometry: symbol!(b"rtcAttachGeometry"),
        release_geometry: symbol!(b"rtcReleaseGeometry"),
        commit_scene: symbol!(b"rtcCommitScene"),
        release_scene: symbol!(b"rtcReleaseScene"),
        intersect1: symbol!(b"rtcIntersect1"),
        occluded1: symbol!(b"rtcOccluded1"),
        occluded16: symbol!(b"rtcOccluded16"),
        intersect16: symbol!(b"rtcIntersect16"),
        point_query: symbol!(b"rtcPointQuery"),
        _library: library,
    };
    let _ = API.set(api);
    Ok(())
}

fn api() -> Result<&'static Api, String> {
    API.get()
        .ok_or_else(|| "Embree is not loaded: call load_embree first".to_string())
}

/// One committed, robust-mode triangle scene on its own device, as embreex builds it
/// (one float32 vertex triple per corner, no shared vertices), so that the same rays give
/// the same facets.
pub struct Scene {
    api: &'static Api,
    device: Handle,
    scene: Handle,
}

// SAFETY: Embree's ray queries on a committed scene are thread-safe; the scene is never
// modified after construction.
unsafe impl Send for Scene {}
unsafe impl Sync for Scene {}

impl Scene {
    /// A scene of `facets` triangles, `corners(f)` the three corners of facet `f` (local
    /// coordinates), written into Embree's buffers in parallel.
    pub fn new(
        facets: usize,
        corners: impl Fn(usize) -> [[f32; 3]; 3] + Sync,
    ) -> Result<Scene, String> {
        let api = api()?;
        // SAFETY: plain Embree calls on handles created here; the buffers returned by
        // rtcSetNewGeometryBuffer hold the requested number of items.
        unsafe {
            let device = (api.new_device)(std::ptr::null());
            if device.is_null() {
                return Err("Embree could not create a device".to_string());
            }
            let scene = (api.new_scene)(device);
            (api.set_scene_flags)(scene, SCENE_FLAG_ROBUST);
            let geometry = (api.new_geometry)(device, GEOMETRY_TYPE_TRIANGLE);
            let vertices = (api.set_new_geometry_buffer)(
                geometry,
                BUFFER_TYPE_VERTEX,
                0,
                FORMAT_FLOAT3,
                16,
                3 * facets,
            ) as *mut f32;
            let indices = (api.set_new_geometry_buffer)(
                geometry,
                BUFFER_TYPE_INDEX,
                0,
                FORMAT_UINT3,
                12,
                facets,
            ) as *mut u32;
            if vertices.is_null() || indices.is_null() {
                (api.release_geometry)(geometry);
                (api.release_scene)(scene);
                (api.release_device)(device);
                return Err("Embree could not allocate the mesh buffers".to_string());
            }
            // four floats a corner (Embree reads 16 bytes), three corners a facet
            std::slice::from_raw_parts_mut(vertices, 12 * facets)
                .par_chunks_mut(12)
                .zip(std::slice::from_raw_parts_mut(indices, 3 * facets).par_chunks_mut(3))
                .enumerate()
                .for_each(|(f, (slots, index))| {
                    for (k, corner) in corners(f).iter().enumerate() {
                        slots[4 * k..4 * k + 3].copy_from_slice(corner);
                        slots[4 * k + 3] = 0.0;
                        index[k] = (3 * f + k) as u32;
                    }
                });
            (api.commit_geometry)(geometry);
            (api.attach_geometry)(scene, geometry);
            (api.release_geometry)(geometry);
            (api.commit_scene)(scene);
            let error = (api.get_device_error)(device);
            let built = Scene { api, device, scene };
            if error != 0 {
                return Err(format!("Embree failed to build the scene (error {error})"));
            }
            Ok(built)
        }
    }

    /// The facet hit first and Embree's hit distance, `INVALID_ID` on a miss.
    #[inline]
    pub fn intersect(&self, ray: &Ray) -> (u32, f32) {
        record(|log| log.intersect.push(*ray));
        self.intersect_unrecorded(ray)
    }

    #[inline]
    fn intersect_unrecorded(&self, ray: &Ray) -> (u32, f32) {
        let mut query = RayHit {
            ray: *ray,
            hit: Hit::default(),
        };
        query.hit.geom_id = INVALID_ID;
        query.hit.prim_id = INVALID_ID;
        query.hit.inst_id = INVALID_ID;
        // SAFETY: `query` is a 16-byte-aligned RTCRayHit; NULL arguments are the defaults.
        unsafe { (self.api.intersect1)(self.scene, &mut query, std::ptr::null_mut()) };
        (query.hit.prim_id, query.ray.tfar)
    }

    /// Whether the ray meets any facet within `(tnear, tfar)`.
    #[inline]
    pub fn occluded(&self, ray: &Ray) -> bool {
        let mut query = *ray;
        record(|log| log.occluded.push(*ray));
        // SAFETY: `query` is an RTCRay; NULL arguments are the defaults.
        unsafe { (self.api.occluded1)(self.scene, &mut query, std::ptr::null_mut()) };
        query.tfar < 0.0
    }

    /// First hits of the valid lanes of a packet: afterwards `hit.prim_id` is the facet hit
    /// (`INVALID_ID` on a miss) and `ray.tfar` Embree's distance to it.
    #[inline]
    pub fn intersect16(&self, valid: &Valid16, packet: &mut RayHit16) {
        record(|log| log.intersect_packets.push((*valid, *packet)));
        // SAFETY: both are 64-byte aligned, as Embree requires; NULL arguments are defaults.
        unsafe { (self.api.intersect16)(valid, self.scene, packet, std::ptr::null_mut()) };
    }

    /// Occlusion of the valid lanes of a packet: afterwards `tfar` is `-inf` where occluded.
    #[inline]
    pub fn occluded16(&self, valid: &Valid16, rays: &mut Ray16) {
        record(|log| log.packets.push((*valid, *rays)));
        // SAFETY: both are 64-byte aligned, as Embree requires; NULL arguments are defaults.
        unsafe { (self.api.occluded16)(valid, self.scene, rays, std::ptr::null_mut()) };
    }
}

impl Scene {
    /// Embree's point query: `visit(facet)` for every facet whose bounds come within
    /// `radius` of `point` (local coordinates), nearest boxes first; `visit` returns a
    /// smaller radius when it found a nearer facet, which prunes the rest.
    pub fn visit_near<V: FnMut(u32) -> Option<f32>>(
        &self,
        point: [f32; 3],
        radius: f32,
        visit: &mut V,
    ) {
        unsafe extern "C" fn trampoline<W: FnMut(u32) -> Option<f32>>(
            arguments: *mut PointQueryArguments,
        ) -> bool {
            // SAFETY: Embree passes back the `user` pointer given below, a live `W`, and
            // its own query, which it lets the callback shrink.
            unsafe {
                let arguments = &mut *arguments;
                let visit = &mut *(arguments.user as *mut W);
                match visit(arguments.prim_id) {
                    Some(radius) => {
                        (*arguments.query).radius = radius;
                        true
                    }
                    None => false,
                }
            }
        }
        let mut query = PointQuery {
            x: point[0],
            y: point[1],
            z: point[2],
            time: 0.0,
            radius,
        };
        let mut context = PointQueryContext([0; 256]);
        // SAFETY: aligned query and context; the callback only runs during this call, while
        // `visit` is borrowed.
        unsafe {
            (self.api.point_query)(
                self.scene,
                &mut query,
                &mut context,
                Some(trampoline::<V>),
                visit as *mut V as *mut c_void,
            );
        }
    }
}

impl Drop for Scene {
    fn drop(&mut self) {
        // SAFETY: the handles were created in `new` and are released once.
        unsafe {
            (self.api.release_scene)(self.scene);
            (self.api.release_device)(self.device);
        }
    }
}

/// The rays one thread sent to Embree while recording was on, as they were sent.
#[derive(Default)]
pub struct Log {
    pub intersect: Vec<Ray>,
    pub occluded: Vec<Ray>,
    pub packets: Vec<(Valid16, Ray16)>,
    pub intersect_packets: Vec<(Valid16, RayHit16)>,
}

impl Log {
    pub fn rays(&self) -> usize {
        self.intersect.len()
            + self.occluded.len()
            + self
                .packets
                .iter()
                .map(|(valid, _)| valid.0.iter().filter(|&&v| v != 0).count())
                .sum::<usize>()
            + self
                .intersect_packets
                .iter()
                .map(|(valid, _)| valid.0.iter().filter(|&&v| v != 0).count())
                .sum::<usize>()
    }

    /// Cast every logged ray again, with nothing around the calls.
    pub fn replay(&self, scene: &Scene) {
        for ray in &self.intersect {
            scene.intersect_unrecorded(ray);
        }
        for ray in &self.occluded {
            let mut query = *ray;
            // SAFETY: as in `Scene::occluded`.
            unsafe { (scene.api.occluded1)(scene.scene, &mut query, std::ptr::null_mut()) };
        }
        for (valid, rays) in &self.packets {
            let mut query = *rays;
            // SAFETY: as in `Scene::occluded16`.
            unsafe { (scene.api.occluded16)(valid, scene.scene, &mut query, std::ptr::null_mut()) };
        }
        for (valid, packet) in &self.intersect_packets {
            let mut query = *packet;
            // SAFETY: as in `Scene::intersect16`.
            unsafe {
                (scene.api.intersect16)(valid, scene.scene, &mut query, std::ptr::null_mut())
            };
        }
    }
}

static RECORDING: AtomicBool = AtomicBool::new(false);

thread_local! {
    static LOG: RefCell<Log> = RefCell::new(Log::default());
}

/// Start or stop logging every ray on every thread (for the benchmark's bare-Embree replay).
pub fn set_recording(on: bool) {
    RECORDING.store(on, Ordering::SeqCst);
}

/// Whether rays are being logged.
pub fn recording() -> bool {
    RECORDING.load(Ordering::SeqCst)
}

/// The calling thread's log, emptied.
pub fn take_log() -> Log {
    LOG.with(|log| std::mem::take(&mut *log.borrow_mut()))
}

#[inline]
fn record(push: impl FnOnce(&mut Log)) {
    if RECORDING.load(Ordering::Relaxed) {
        LOG.with(|log| push(&mut log.borrow_mut()));
    }
}
