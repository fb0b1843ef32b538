$schema: "https://json-schema.org/draft/2020-12/schema"
description: >
  Configuration of the thickness-bench workflow (Snakefile). Every key has a default, so a
  config file only states what it changes; a key that is not listed here stops the run
  before any job, naming the key.
type: object
additionalProperties: false
definitions:
  resolution:
    type: object
    description: Mesh resolution keywords of the shape's builder (sphere/ellipsoid n_lon, n_lat; torus n_u, n_v; articulated_figure n_torso, n_tail, iterations).
    additionalProperties: {type: integer, minimum: 3}
    default: {}
  mesh_name:
    type: string
    pattern: "^[A-Za-z0-9_][A-Za-z0-9_.-]*$"
    description: A mesh or collection name (a path component of results/); letters, digits, _ . -
  mesh_file:
    oneOf:
      - {type: string, minLength: 1, description: "A mesh file: absolute, or relative to the repository root."}
      - type: object
        description: A public mesh file, downloaded once and checked against its sha256.
        additionalProperties: false
        required: [url, sha256]
        properties:
          url: {type: string, pattern: "^(https?|file)://", description: "http(s) or file URL of the mesh file; its extension names the format."}
          sha256: {type: string, pattern: "^[0-9a-fA-F]{64}$", description: "The file's sha256 (sha256sum FILE)."}
          local: {type: string, minLength: 1, description: "A path where a copy may already be (relative to the repository root), used instead of downloading when present and checked the same way."}
properties:
  q:
    type: integer
    minimum: 2
    default: 4
    description: Seeded runs per (mesh, distortion, level, method); reference run i uses seed i (SPEC 1, 7), distorted runs see robustness_seeds.
  methods:
    type: array
    items: {type: string}
    minItems: 1
    uniqueItems: true
    default: [sdf, t]
    description: 'Estimators to run in every experiment: a registered one (thickness/estimators/: "sdf" is delta_SDF, "t" the robust thickness, "libigl_sdf" libigl''s SDF, "inscribed_sphere" the largest inscribed sphere, "cgal_sdf" CGAL''s SDF, "meshlab_sdf" MeshLab''s, "trimesh_ray" trimesh''s ray, "local_thickness" the voxel local thickness), or a variant of variants.'
  variants:
    type: object
    description: >
      Named estimator variants: a base method with some of its parameters overridden. A
      variant runs wherever its name is listed (methods, ablation.variants) exactly as a
      method does, and figures give it a colour and a label of its own.
    default: {}
    propertyNames: {pattern: "^[A-Za-z][A-Za-z0-9_]*$", not: {enum: [floor, reference, none]}}
    additionalProperties:
      type: object
      additionalProperties: false
      required: [base]
      properties:
        base: {type: string, description: "The registered estimator whose settings (its config block, e.g. sdf or t) the variant starts from."}
        parameters: {type: object, default: {}, description: "Settings of the base method to override, e.g. {normals: vertex}; checked against the base's settings."}
        label: {type: string, description: "Legend label (default: the base's label and the overrides)."}
  robustness_seeds:
    enum: [independent, shared]
    default: independent
    description: >
      Seeds of the runs of a distorted mesh in the robustness benchmarks. independent (SPEC 1,
      the paper's protocol): q .. 2q-1, so R contains each estimator's own instability, whose
      floor robustness.csv reports (distortion floor). shared: 0 .. q-1, the reference's
      seeds, so one-to-one distortions share the random draws of the reference and R measures
      little but the distortion. Scaling always shares seeds: it tests t(aS) = a t(S).
  ablation:
    type: object
    description: The ablation experiment (fig_ablation, ablation.csv) - R of each variant against distortions beside its base method and delta_SDF and all their floors, and the accuracy of each variant on analytic meshes.
    additionalProperties: false
    default: {}
    properties:
      variants: {type: array, items: {type: string}, uniqueItems: true, default: [], description: Variants of variants to measure (none - no ablation experiment).}
      meshes: {type: array, items: {type: string}, description: "Meshes to distort (default: benchmark_meshes)."}
      distortions:
        type: object
        default: {}
        description: Distortion name -> levels.
        additionalProperties: {type: array, items: {type: number}, minItems: 1}
      accuracy_meshes: {type: array, items: {type: string}, description: "Analytic meshes of the accuracy panel (default: the figures' sphere and torus and the ellipsoid grid's diagonal lambda = mu)."}
  mesh_families:
    type: object
    description: "Family name -> real meshes (files, pose sets) of that family, e.g. {mechanical: [u], organic: [fish]}; the summary compares a family with the paper's meshes of the same kind. Analytic meshes are family analytic; unlisted real meshes are family real."
    default: {}
    additionalProperties: {type: array, items: {type: string}}
  sdf:
    type: object
    description: Keyword arguments of thickness.sdf (Table 3).
    additionalProperties: false
    default: {}
    properties:
      rays: {type: integer, minimum: 1, default: 30, description: Random rays per facet besides the normal ray.}
      cone_angle: {type: number, exclusiveMinimum: 0, maximum: 90, default: 60.0, description: Cone half-opening in degrees.}
      smoothing_iterations: {type: integer, minimum: 0, default: 3, description: Bilateral smoothing passes.}
      sampling: {enum: [cone, vogel], default: cone, description: "The rays: uniform random ones in the cone (Eq. 3, SPEC), or CGAL's Vogel disk pattern of rays + 1 rays (the first the normal, radius i/(rays+1) of the disk, so they crowd the axis) turned by a random angle per facet (an ablation)."}
      outliers: {enum: [deviation, mad], default: deviation, description: "The lengths averaged: those within one standard deviation of their median (SPEC), or CGAL's rule, those within 1.5 median absolute deviations of it, unweighted (an ablation)."}
  t:
    type: object
    description: Keyword arguments of thickness.robust (Table 3). k follows Eq. 12 on a reference mesh; on its distorted versions k/n is held at the reference's value.
    additionalProperties: false
    default: {}
    properties:
      n_tilde: {type: number, exclusiveMinimum: 0, default: 100000, description: Normalised sampling size (Eq. 10).}
      m: {type: number, exclusiveMinimum: 0, default: 72, description: Patch size in facets that sets k (Eq. 12).}
      rays: {type: integer, minimum: 1, default: 5, description: Random rays per adaptive round.}
      cone_angle: {type: number, exclusiveMinimum: 0, maximum: 90, default: 25.0, description: First half-opening in degrees.}
      step: {type: number, minimum: 0, default: 2.0, description: Half-opening decrease per round in degrees.}
      tau: {type: number, exclusiveMinimum: 0, default: 0.8, description: Relative variation that stops the cone from closing.}
      iterations: {type: integer, minimum: 0, default: 10, description: Adaptive rounds after the first.}
      d_max: {type: number, exclusiveMinimum: 0, default: 0.2, description: Search bound as a fraction of the bounding-box diagonal.}
      normals: {enum: [facet, vertex], default: facet, description: "Normal at a sample or query: its facet's (SPEC), or the vertex normals interpolated barycentrically (an ablation)."}
      vertex_weighting: {enum: [angle, area], default: angle, description: Weighting of the vertex normals when normals is vertex.}
      queries_in_cloud: {type: boolean, default: true, description: "Add the query points to the samples (Section 4.1.1); false is an ablation."}
      bounded_search: {type: boolean, default: true, description: "While a query has seen no point, end its search at max(d_max, l_B) (d_max without an own point) with t NaN; false is the paper's loop literally (README)."}
  libigl_sdf:
    type: object
    description: "Keyword arguments of thickness.libigl_sdf: libigl's shape_diameter_function (a 180-degree cone and a plain mean: no cone angle, outlier rule or smoothing to set)."
    additionalProperties: false
    default: {}
    properties:
      rays: {type: integer, minimum: 1, default: 30, description: "Directions per facet (the paper's delta_SDF: 30)."}
  inscribed_sphere:
    type: object
    description: "Keyword arguments of thickness.inscribed_sphere: the largest inscribed sphere at each facet centroid (trimesh's max_sphere thickness), deterministic."
    additionalProperties: false
    default: {}
    properties:
      surface: {enum: [mesh, vertices], default: mesh, description: "What the ball must not cross: the triangles (trimesh's definition) or only the vertices (an ablation)."}
  cgal_sdf:
    type: object
    description: "Keyword arguments of thickness.cgal_sdf: CGAL's sdf_values, deterministic (a fixed ray pattern); needs CGAL's headers at install time (docs/cgal.md), else the method is left out with a skipped.csv row."
    additionalProperties: false
    default: {}
    properties:
      rays: {type: integer, minimum: 1, default: 25, description: "Rays per facet (CGAL's number_of_rays)."}
      cone_angle: {type: number, exclusiveMinimum: 0, exclusiveMaximum: 180, default: 120.0, description: "Full opening of the cone in degrees (CGAL's 2/3 pi)."}
      postprocess: {type: boolean, default: true, description: "CGAL's fill, bilateral smoothing and normalisation (de-normalised here)."}
  meshlab_sdf:
    type: object
    description: "Keyword arguments of thickness.meshlab_sdf: MeshLab's Shape Diameter Function filter (pymeshlab, CPU), deterministic (a fixed Fibonacci set of directions); the filter has no outlier or normalisation option."
    additionalProperties: false
    default: {}
    properties:
      rays: {type: integer, minimum: 1, default: 64, description: "Rays per facet (MeshLab's default)."}
      cone_amplitude: {type: number, exclusiveMinimum: 0, maximum: 180, default: 90.0, description: "MeshLab's cone amplitude in degrees (its default); measured to change nothing (docs/estimators.md)."}
  trimesh_ray:
    type: object
    description: "trimesh.proximity.thickness(method='ray') per facet centroid: no setting."
    additionalProperties: false
    default: {}
    properties: {}
  local_thickness:
    type: object
    description: "Keyword arguments of thickness.local_thickness: voxel local thickness (Hildebrand and Rüegsegger's, BoneJ's) on a winding-number voxelization, deterministic."
    additionalProperties: false
    default: {}
    properties:
      resolution: {type: integer, minimum: 8, default: 64, description: "Voxels along the bounding box's longest side: the accuracy, and (cubed) the memory and the time."}
  estimate_threads:
    type: integer
    minimum: 1
    default: 1
    description: Ray-casting threads per estimate job (THICKNESS_THREADS); with 1, --cores N runs N estimate jobs side by side, which is faster than fewer jobs with more threads.
  analytic:
    type: object
    description: Named analytic meshes, name -> shape, its exact-thickness parameters and its mesh resolution.
    default: {}
    additionalProperties:
      type: object
      additionalProperties: false
      required: [shape, params]
      properties:
        shape: {enum: [sphere, torus, ellipsoid, articulated_figure], description: Analytic shape.}
        params:
          type: object
          description: "sphere: radius; torus: R, r; ellipsoid: a, b, c; articulated_figure: none ({})."
          additionalProperties: {type: number, exclusiveMinimum: 0}
        resolution: {$ref: "#/definitions/resolution"}
  ellipsoid_grid:
    type: object
    description: The accuracy grid of Figure 8, ellipsoids with semi-axes (lambda, mu, c), named ellipsoid_LAMBDA_MU unless a mesh of analytic is the same mesh (then it keeps that name and is made once).
    additionalProperties: false
    default: {}
    properties:
      lambda: {type: array, items: {type: number, exclusiveMinimum: 0}, default: [], description: Semi-axes along x.}
      mu: {type: array, items: {type: number, exclusiveMinimum: 0}, default: [], description: Semi-axes along y.}
      c: {type: number, exclusiveMinimum: 0, default: 1.0, description: Semi-axis along z.}
      resolution: {$ref: "#/definitions/resolution"}
      mirror:
        type: boolean
        default: true
        description: >
          Compute one of each pair of cells (lambda, mu) and (mu, lambda) and give the other
          its twin's values (its rows in accuracy.csv, instability.csv and meshes.csv name the
          twin in the mirror_of column; Figure 8 marks it). The two are the same mesh turned
          90 degrees about z, facet for facet, when resolution.n_lon is a multiple of 4, and
          both estimators are invariant under rigid motions up to their seeded randomness; with
          any other n_lon, or false, every cell is computed. The computed one is (lambda, mu)
          with lambda < mu, unless the other is a mesh the config names (analytic, benchmark,
          distortion or figure meshes, e.g. the plate): named meshes are always computed.
  resources:
    type: object
    description: "What each job asks a cluster for (SLURM --mem, --time, --cpus-per-task through snakemake-executor-plugin-slurm; ignored by a local run). Jobs on one mesh (reference and distorted meshes, estimates, mappings, segmentations) add memory per 1,000 facets of the reference mesh; estimate jobs add run time per 1,000 facets, scaled by q/4; a retried job (retries in the profile) asks for attempt times the memory and run time."
    additionalProperties: false
    default: {}
    properties:
      mem_mb: {type: integer, minimum: 100, default: 1000, description: Memory of every job (MB).}
      mem_mb_per_kfacet: {type: number, minimum: 0, default: 20, description: Extra memory per 1,000 facets (MB).}
      runtime: {type: integer, minimum: 1, default: 30, description: Run time limit of every job (minutes).}
      estimate_runtime_per_kfacet: {type: number, minimum: 0, default: 1.0, description: "Extra run time of an estimate job per 1,000 facets at q = 4 (minutes). Measured at paper scale (435 estimate jobs timed here): the longest took 212 s (t on the 22,490-facet figure with 3% noise); t's time is set mostly by its cloud (n_tilde), so even 160-facet meshes take 10-20 s."}
      unknown_facets: {type: integer, minimum: 1, default: 100000, description: Facets assumed for a mesh whose file is not there yet when the DAG is built (a download).}
  meshes:
    type: object
    description: Real meshes, name -> file (absolute, or relative to the repository root, e.g. ../shared/meshes/fish.obj), or a public file given by its URL and sha256 (downloaded once into results/downloads/, checked, kept), with an optional local copy used when present.
    default: {}
    propertyNames: {$ref: "#/definitions/mesh_name"}
    additionalProperties: {$ref: "#/definitions/mesh_file"}
  pose_sets:
    type: object
    description: Pose sets, name -> files with identical faces; the first file is the reference mesh, the others its poses (distortion pose_set, level = index). Each file as in meshes (a path, or url + sha256).
    default: {}
    propertyNames: {$ref: "#/definitions/mesh_name"}
    additionalProperties: {type: array, items: {$ref: "#/definitions/mesh_file"}, minItems: 2}
  collections:
    type: object
    description: "Mesh collections, name -> a folder (every file under it) or a glob with ** and {a,b} (e.g. data/**/*.{obj,off,ply,stl}), relative to the repository root unless absolute. Every file becomes a mesh named NAME-its-path-below-the-folder (in the instability experiment and Figure 9(a)); a file that cannot be read or is refused (empty, not a mesh, a triangle soup) is a row of skipped.csv, never a failed run. A collection's name in benchmark_meshes, a distortion's meshes, ablation.meshes or mesh_families stands for all its meshes."
    default: {}
    propertyNames: {$ref: "#/definitions/mesh_name"}
    additionalProperties: {type: string, minLength: 1}
  benchmark_meshes:
    type: array
    items: {type: string}
    default: []
    description: Meshes every distortion is applied to, unless the distortion lists its own.
  distortion_seed:
    type: integer
    minimum: 0
    default: 0
    description: Seed of the random distortions (noise).
  distortions:
    type: object
    description: Distortion name (a module registered in distortions/) -> its levels and, optionally, its meshes. Levels under 100 facets of a simplification are skipped while the DAG is built.
    default: {}
    additionalProperties:
      type: object
      additionalProperties: false
      properties:
        levels: {type: array, items: {type: number}, default: [], description: Levels in the distortion's unit (distortions.level_label), mildest first.}
        meshes: {type: array, items: {type: string}, description: Meshes to distort instead of benchmark_meshes.}
  figures:
    type: object
    description: Which meshes the figures show.
    additionalProperties: false
    default: {}
    properties:
      sphere: {type: string, default: sphere, description: The unit sphere of Figure 7.}
      torus: {type: string, default: torus, description: The torus of Figure 7.}
      gallery: {type: array, items: {type: string}, description: "Meshes of Figure 6 (default: the named analytic meshes, the real meshes and the pose-set references)."}
      instability_mesh: {type: string, default: general, description: Mesh of the local instability panel of Figure 9.}
      closeup:
        type: object
        description: Distortion -> the mesh of the local-error panels of its figure (default closeup_mesh).
        default: {}
        additionalProperties: {type: string}
      closeup_mesh: {type: string, default: general, description: Default mesh of the local-error panels.}
      remeshing: {type: string, default: quad_remeshing, description: "Distortion of Figure 16's coloured mesh and of the summary's remeshing rows (quad_remeshing: the paper's route through quads)."}
      k_sweep:
        type: object
        description: "Figure 5: t on one mesh for each k at one cloud size n (one run, seed 0)."
        additionalProperties: false
        default: {}
        properties:
          mesh: {type: string, default: general, description: The mesh.}
          k: {type: array, items: {type: integer, minimum: 1}, minItems: 1, default: [5, 50, 500, 5000], description: "Neighbours of Algorithm 3, one panel each (the paper: 5, 50, 500, 5000)."}
          n: {type: integer, minimum: 100, default: 100000, description: "Surface samples of the cloud (n_tilde is set so that Eq. 10 gives n; the paper: 1e5)."}
      poses:
        type: object
        description: "Figure 10: the reference and every pose of one pose distortion of one mesh (it must be benchmarked with that distortion)."
        additionalProperties: false
        default: {}
        properties:
          mesh: {type: string, default: cigar, description: The mesh.}
          distortion: {type: string, default: pose, description: "A pose distortion (pose, skeletal_pose, or pose_set for a config's pose_sets)."}
  viewer:
    type: object
    description: "The 3D viewer pages (results/viewer/MESH.html, one per benchmark mesh): every estimator's values, segments and local errors on the mesh, in panels with linked cameras (docs/viewer.md)."
    additionalProperties: false
    default: {}
    properties:
      max_facets: {type: integer, minimum: 100, default: 200000, description: "A larger mesh is decimated for display only (its facets show the values of the nearest facet of the mesh); the page says so."}
      errors:
        type: object
        description: "Distortion -> level whose local error R(f) of every estimator the page shows (Figures 12c and 13c), where the mesh is benchmarked at that level."
        default: {noise: 0.001, simplification: 0.1}
        additionalProperties: {type: number}
  segmentation:
    type: object
    description: "Section 5.4: segmentation from each method's per-facet mean (soft clustering and a k-way graph cut, as CGAL's segmentation_from_sdf_values): Figures 17 and 18, segmentation.csv."
    additionalProperties: false
    default: {}
    properties:
      clusters: {type: integer, minimum: 1, default: 5, description: "Gaussian mixture components (CGAL's number_of_clusters)."}
      smoothing_lambda: {type: number, minimum: 0, default: 0.26, description: "Weight of the graph cut's smoothness term (CGAL's smoothing_lambda)."}
      seed: {type: integer, minimum: 0, default: 0, description: Seed of the mixture's initialisation.}
      graph_cut: {enum: [cgal, converged], default: cgal, description: "cgal: CGAL 5.5's graph cut, one expansion move (its max-flow graph keeps the flow of the first move, docs/cgal.md), so the segments are CGAL's; converged: alpha expansion run to convergence (an ablation: fewer segments)."}
      distortions: {type: array, items: {type: string}, default: [smoothing, simplification], description: "Figure 18: distortions whose benchmark meshes are segmented at every level (the paper: smoothing and simplification)."}
      figure:
        type: object
        description: "Figure 17: the mesh segmented clean and with noise (its own noise level, outside the noise benchmark)."
        additionalProperties: false
        default: {}
        properties:
          mesh: {type: string, default: general, description: The mesh.}
          noise: {type: number, exclusiveMinimum: 0, default: 0.03, description: "Noise level s, a fraction of the bounding-box diagonal (the paper: 3%)."}
      parts_mesh: {type: [string, "null"], default: null, description: "An articulated_figure mesh whose segmentations are scored against its ground-truth parts (Rand index) under every distortion it is benchmarked with; null: none."}
