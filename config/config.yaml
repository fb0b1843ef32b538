# Paper-scale benchmark (Section 5 of the paper, SPEC sections 7-9). Every key is described
# in config/schema.yaml. Run: snakemake --cores 2
q: 4
methods: [sdf, t, libigl_sdf, inscribed_sphere, cgal_sdf, trimesh_ray, meshlab_sdf, local_thickness]
# Each estimator's settings (sdf:, t:, ...) default to Table 3: its function's defaults, which
# config/schema.yaml repeats (tests/test_thickness_settings.py ties them together).
estimate_threads: 1
# Distorted runs use seeds q..2q-1, independent of the reference's 0..q-1 (the paper's R
# contains each estimator's instability); "shared" reuses 0..q-1 (see README).
robustness_seeds: independent

# Estimator variants: a base method with parameters overridden. List one in methods to run it
# everywhere, or in ablation.variants to run it in the ablation experiment only.
variants:
  t_vertex_normals: {base: t, parameters: {normals: vertex}, label: "t, vertex normals"}
  t_no_queries: {base: t, parameters: {queries_in_cloud: false}, label: "t, queries not in the cloud"}
  # CGAL's ray pattern and outlier rule in delta_SDF: 24 rays + the normal ray = CGAL's 25
  # (its Vogel sample 0 is the normal), half-opening 60 = CGAL's full opening 2/3 pi
  sdf_cgal_sampling: {base: sdf, parameters: {sampling: vogel, outliers: mad, rays: 24, cone_angle: 60.0}, label: "δ_SDF, CGAL's sampling"}
  # the voxel local thickness's accuracy knob, beside its default 64 voxels (along the
  # bounding box's longest side): its accuracy against its cost
  local_thickness_32: {base: local_thickness, parameters: {resolution: 32}, label: "voxel local thickness, 32 voxels"}
  local_thickness_128: {base: local_thickness, parameters: {resolution: 128}, label: "voxel local thickness, 128 voxels"}
  # MeshLab's cone amplitude (its default 90): measured to change nothing (docs/estimators.md)
  meshlab_sdf_cone_30: {base: meshlab_sdf, parameters: {cone_amplitude: 30.0}, label: "MeshLab SDF, cone 30°"}
  meshlab_sdf_cone_120: {base: meshlab_sdf, parameters: {cone_amplitude: 120.0}, label: "MeshLab SDF, cone 120°"}

# The ablation (fig_ablation, ablation.csv): R of each variant against noise and
# simplification beside delta_SDF, t and their floors on the benchmark meshes, and the
# accuracy of each on the sphere, the torus and the ellipsoid grid's diagonal.
ablation:
  variants: [t_vertex_normals, t_no_queries, sdf_cgal_sampling, local_thickness_32, local_thickness_128,
             meshlab_sdf_cone_30, meshlab_sdf_cone_120]
  distortions: {noise: [0.001, 0.01], simplification: [0.25, 0.05]}

analytic:
  sphere:  {shape: sphere,    params: {radius: 1.0},            resolution: {n_lon: 30, n_lat: 30}}
  torus:   {shape: torus,     params: {R: 2.0, r: 0.5},         resolution: {n_u: 40, n_v: 40}}
  cigar:   {shape: ellipsoid, params: {a: 0.2, b: 0.2, c: 1.0}, resolution: {n_lon: 100, n_lat: 100}}
  plate:   {shape: ellipsoid, params: {a: 1.0, b: 0.2, c: 1.0}, resolution: {n_lon: 100, n_lat: 100}}
  general: {shape: ellipsoid, params: {a: 0.5, b: 0.8, c: 1.0}, resolution: {n_lon: 100, n_lat: 100}}
  # capsules joined by a boolean union and remeshed (analytic/articulated_figure.py): radii
  # 0.04 to 0.40, exact thickness away from the joints, ground-truth parts, skinned poses
  figure:  {shape: articulated_figure, params: {}, resolution: {n_torso: 84, n_tail: 16}}

# 81 ellipsoids (lambda, mu, 1); cigar, plate and general are three of them, made once.
# mirror: (lambda, mu, 1) and (mu, lambda, 1) are the same mesh turned 90 degrees about z
# (n_lon = 100 is a multiple of 4), so 45 cells are computed and 36 take their twin's values.
ellipsoid_grid:
  lambda: [0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8, 0.9, 1.0]
  mu: [0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8, 0.9, 1.0]
  c: 1.0
  resolution: {n_lon: 100, n_lat: 100}
  mirror: true

meshes: {}
pose_sets: {}

benchmark_meshes: [sphere, torus, cigar, plate, general, figure]
distortion_seed: 0
distortions:
  noise: {levels: [0.0001, 0.0005, 0.001, 0.005, 0.01, 0.02]}
  smoothing: {levels: [1, 2, 5, 10, 20, 50]}
  soup: {levels: [0, 0.1, 0.2, 0.3, 0.4, 0.5]}
  simplification: {levels: [0.9, 0.5, 0.25, 0.1, 0.05, 0.01]}
  remeshing: {levels: [0.5, 1, 2]}
  quad_remeshing: {levels: [1]}
  scaling: {levels: [0.001, 0.1, 10, 1000]}
  rigid: {levels: [30, 90]}
  pose: {levels: [15, 30, 60, 90], meshes: [cigar]}
  skeletal_pose: {levels: [20, 40, 60], meshes: [figure]}

figures:
  sphere: sphere
  torus: torus
  instability_mesh: general
  closeup_mesh: general
  closeup: {}
  remeshing: quad_remeshing
  k_sweep: {mesh: figure, k: [5, 50, 500, 5000], n: 100000}
  poses: {mesh: figure, distortion: skeletal_pose}

# Section 5.4: segmentation as in CGAL, from each method's per-facet mean. Figure 17 segments
# the figure clean and with 3% noise; Figure 18 every smoothing and simplification level of
# the benchmark meshes; the figure's segmentations are scored against its parts.
segmentation:
  clusters: 5
  smoothing_lambda: 0.26
  distortions: [smoothing, simplification]
  figure: {mesh: figure, noise: 0.03}
  parts_mesh: figure
