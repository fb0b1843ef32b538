# The real-mesh database: every estimator's instability over the real meshes of real.yaml
# and the 18 public meshes of ../shared/meshes/db/ (Figure 9(a) over real meshes; the paper's
# runs over its 392-mesh database), and their robustness per family under the four
# distortions the issue names. Merged over config/config.yaml and config/real.yaml:
#   snakemake --cores 2 --configfile config/real.yaml config/database.yaml
# Every file of db/ is a mesh named db-FILE (analytic.collection_files); one with vertex
# copies at texture seams is welded, one with a boundary is kept (an open mesh: estimators
# give NaN where rays leave it) or refused with its reason in skipped.csv.
collections:
  db: ../shared/meshes/db
mesh_families:
  mechanical: [u, wingnut, angle_block, idler_riser, db-hammer.obj, db-sword.obj, db-torus.obj]
  organic: [fish, armadillo, lion, db-boot.obj, db-bunny.obj, db-bunny_hr.obj, db-cat_low.obj,
            db-cow_low.obj, db-demosthenes_low.obj, db-falconstatue.obj, db-goathead.obj,
            db-hand_closed.obj, db-human_woman.obj, db-koala_low.obj, db-nefertiti_low.obj,
            db-penguin_hr.obj, db-scorpion_low.obj, db-springer.obj]
# The real meshes only: no ellipsoid grid, and the distortions of the robustness table.
ellipsoid_grid: {lambda: [], mu: []}
benchmark_meshes: [u, fish, armadillo, wingnut, db]
distortions:
  noise: {levels: [0.001]}
  smoothing: {levels: [20]}
  soup: {levels: []}
  simplification: {levels: [0.05]}
  remeshing: {levels: []}
  quad_remeshing: {levels: [1]}
  scaling: {levels: []}
  rigid: {levels: []}
  pose: {levels: []}
  skeletal_pose: {levels: []}
ablation: {variants: []}
segmentation:
  distortions: []
  parts_mesh: null
figures:
  k_sweep: {mesh: armadillo, k: [5, 50]}
