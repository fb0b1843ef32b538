# The real-mesh profile cut down to what fills every summary row, for a 2-core machine
# before the compiled core lands (about 40 minutes): the U part, the fish, the armadillo and
# the lion (whose poses make the pose benchmark), fewer levels, the analytic meshes only as
# references (no grid).
#   snakemake --cores 2 --configfile config/real.yaml --configfile config/real_subset.yaml
# Merged over config/config.yaml and config/real.yaml (dictionaries key by key, lists replaced).
ellipsoid_grid: {lambda: [], mu: []}
benchmark_meshes: [u, fish, armadillo, lion]
distortions:
  noise: {levels: [0.0001, 0.001, 0.01]}
  smoothing: {levels: [1, 20]}
  soup: {levels: [0.1, 0.3]}
  simplification: {levels: [0.25, 0.05]}
  remeshing: {levels: [1]}
  quad_remeshing: {levels: [1]}
  scaling: {levels: [0.001, 1000]}
  rigid: {levels: [90]}
  pose: {levels: [], meshes: []}
  skeletal_pose: {levels: [], meshes: []}
ablation:
  meshes: [u, fish, armadillo]
  distortions: {noise: [0.001], simplification: [0.05]}
  accuracy_meshes: [sphere, torus]
figures:
  instability_mesh: armadillo
  closeup_mesh: fish
  closeup: {}
