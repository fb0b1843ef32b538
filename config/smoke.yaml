# The whole DAG in miniature: every figure and table, in a few minutes on 2 cores.
#   snakemake --cores 2 --configfile config/smoke.yaml
# Merged over config/config.yaml: dictionaries are merged key by key, lists are replaced.
q: 2
t: {n_tilde: 10000}
analytic:
  sphere:  {shape: sphere,    params: {radius: 1.0},            resolution: {n_lon: 16, n_lat: 16}}
  torus:   {shape: torus,     params: {R: 2.0, r: 0.5},         resolution: {n_u: 20, n_v: 20}}
  cigar:   {shape: ellipsoid, params: {a: 0.2, b: 0.2, c: 1.0}, resolution: {n_lon: 40, n_lat: 40}}
  plate:   {shape: ellipsoid, params: {a: 1.0, b: 0.2, c: 1.0}, resolution: {n_lon: 40, n_lat: 40}}
  general: {shape: ellipsoid, params: {a: 0.5, b: 0.8, c: 1.0}, resolution: {n_lon: 40, n_lat: 40}}
  figure:  {shape: articulated_figure, params: {}, resolution: {n_torso: 36, n_tail: 8, iterations: 5}}
ellipsoid_grid:
  lambda: [0.2, 1.0]
  mu: [0.2, 1.0]
  resolution: {n_lon: 40, n_lat: 40}
benchmark_meshes: [sphere, cigar]
distortions:
  noise: {levels: [0.001, 0.01]}
  smoothing: {levels: [1, 5]}
  soup: {levels: [0.1, 0.4]}
  simplification: {levels: [0.5, 0.1]}
  remeshing: {levels: [1]}
  quad_remeshing: {levels: [1]}
  scaling: {levels: [0.001, 1000]}
  rigid: {levels: [90]}
  pose: {levels: [30, 90], meshes: [cigar]}
  skeletal_pose: {levels: [40], meshes: [figure]}
ablation:
  # the voxel local thickness at 32 voxels only: 128 voxels take 20 s a job at any size
  variants: [t_vertex_normals, t_no_queries, sdf_cgal_sampling, local_thickness_32,
             meshlab_sdf_cone_30, meshlab_sdf_cone_120]
  meshes: [cigar]
  distortions: {noise: [0.01], simplification: [0.1]}
  accuracy_meshes: [sphere, cigar]
figures:
  instability_mesh: cigar
  closeup_mesh: cigar
  k_sweep: {mesh: figure, k: [5, 50], n: 5000}
