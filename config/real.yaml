# The paper-scale benchmark plus the real meshes of ../shared/meshes (SOURCES.md there):
# the paper's "U" mechanical part, the fish, the armadillo and the wingnut in every
# distortion benchmark, and the lion's poses in the pose benchmark (Figure 11).
#   snakemake --cores 2 --configfile config/real.yaml
# Merged over config/config.yaml (dictionaries key by key, lists replaced).
# Each file is its public source of ../shared/meshes/SOURCES.md at a fixed commit, with its
# sha256: the copy in ../shared/meshes is used when it is there, else the file is downloaded
# once into results/downloads/ (and checked against the sha256 either way).
meshes:
  u:
    url: https://raw.githubusercontent.com/CGAL/cgal/78dfc4fca15df163eeb3ed3ab4cd47debc84d46b/Data/data/meshes/u.off
    sha256: f2f3e8c8aa64c2e4caebef5c676097a12a48e3c1337c544c5c7d1201ab982592
    local: ../shared/meshes/u.off
  fish:
    url: https://raw.githubusercontent.com/odedstein/meshes/835213277571d625722d25880c9c3010c6f45a5a/objects/fish/fish.obj
    sha256: 9fb9b91389918ac8fddd11a44ca2d35350e200f92a2151b4e892841e49aaa158
    local: ../shared/meshes/fish.obj
  armadillo:
    url: https://raw.githubusercontent.com/odedstein/meshes/835213277571d625722d25880c9c3010c6f45a5a/objects/armadillo/armadillo.obj
    sha256: 17200138dad1ad0f86ef9a98dd38f9932098b2c9e94d8694bd3f6143601e8c54
    local: ../shared/meshes/armadillo.obj
  wingnut:
    url: https://raw.githubusercontent.com/odedstein/meshes/835213277571d625722d25880c9c3010c6f45a5a/objects/wingnut/wingnut.obj
    sha256: ff8d168e9cf43194d3821eef1f6efeac5149eed8b1578e6d97bc6a6aba95254a
    local: ../shared/meshes/wingnut.obj
  # the two CAD parts: in the instability experiment (Figure 9(a)) only
  angle_block:
    url: https://raw.githubusercontent.com/mikedh/trimesh/a513c0e2cfa6dfbd3121a6dfd8ceb002b9ef55d8/models/angle_block.STL
    sha256: 512bf110ef9f181e33b1006467a0637f3a0ae2c89e02bca943526a574440c4c9
    local: ../shared/meshes/angle_block.stl
  idler_riser:
    url: https://raw.githubusercontent.com/mikedh/trimesh/a513c0e2cfa6dfbd3121a6dfd8ceb002b9ef55d8/models/idler_riser.STL
    sha256: 8fb9237ab07cdd50b033ade13d79f14ba9ac68cefb0be07cb993a535a344b733
    local: ../shared/meshes/idler_riser.stl
pose_sets:
  lion:
    - {url: https://raw.githubusercontent.com/CraGL/Hyperspectral-Inverse-Skinning/c9ae7ad0b7cbab3c8c4cbdbe42fc179de545e0d5/models/lion-poses.obj, sha256: de124c640ba7f01af8019faf75d47a1bbb1287f9020d1eb7c63d309a58b14079, local: ../shared/meshes/lion_pose0.obj}
    - {url: https://raw.githubusercontent.com/CraGL/Hyperspectral-Inverse-Skinning/c9ae7ad0b7cbab3c8c4cbdbe42fc179de545e0d5/models/lion-poses/1.obj, sha256: ef994ec2883ec0fe2a5c9ec00b28e39474ba122ef2e0bd850380b6b5eeeee2ae, local: ../shared/meshes/lion_pose1.obj}
    - {url: https://raw.githubusercontent.com/CraGL/Hyperspectral-Inverse-Skinning/c9ae7ad0b7cbab3c8c4cbdbe42fc179de545e0d5/models/lion-poses/2.obj, sha256: c8759ead9551234985610bdc2926be8cb35918c0244ea31cabd0266f64b3f45d, local: ../shared/meshes/lion_pose2.obj}
mesh_families:
  mechanical: [u, wingnut, angle_block, idler_riser]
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
