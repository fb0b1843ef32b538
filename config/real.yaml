# The paper-scale benchmark plus the real meshes of ../shared/meshes (SOURCES.md there):
# the paper's "U" mechanical part, the fish, the armadillo and the wingnut in every
# distortion benchmark, and the lion's poses in the pose benchmark (Figure 11).
#   snakemake --cores 2 --configfile config/real.yaml
# Merged over config/config.yaml (dictionaries key by key, lists replaced).
meshes:
  u: ../shared/meshes/u.off
  fish: ../shared/meshes/fish.obj
  armadillo: ../shared/meshes/armadillo.obj
  wingnut: ../shared/meshes/wingnut.obj
pose_sets:
  lion: [../shared/meshes/lion_pose0.obj, ../shared/meshes/lion_pose1.obj, ../shared/meshes/lion_pose2.obj]
mesh_families:
  mechanical: [u, wingnut]
  organic: [fish, armadillo, lion]
benchmark_meshes: [sphere, torus, cigar, plate, general, figure, u, fish, armadillo, wingnut]
ablation:
  meshes: [cigar, general, u, fish, armadillo]
figures:
  instability_mesh: armadillo
  closeup_mesh: armadillo
  closeup: {simplification: fish, remeshing: fish}
  # Figure 5 on a real organic mesh, Figure 10 on the lion's real poses
  k_sweep: {mesh: armadillo}
  poses: {mesh: lion, distortion: pose_set}
# Figure 17 on the armadillo, as the paper's on an organic mesh (an elephant)
segmentation:
  figure: {mesh: armadillo}
