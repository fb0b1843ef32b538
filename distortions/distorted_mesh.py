"""Workflow step: write one distorted version of a reference mesh."""

import numpy as np

from distortions import apply, one_to_one
from meshes import load_mesh
from meshes.download_mesh import check_sha256
from meshes.read_ply import read_ply
from meshes.write_ply import write_ply
from pipeline.workflow_step import run_step


def distorted_mesh(reference, output, name, level, *, seed=0, pose_file=None, pose_sha256=None):
    """Distort the mesh in ``reference`` and write it to ``output`` (lossless PLY).

    Parameters
    ----------
    reference : str or Path
        The reference mesh (PLY written by the workflow).
    output : str or Path
    name : str
        A registered distortion, or ``"pose_set"`` with ``pose_file``.
    level : str or float
        The level (its canonical string in the workflow).
    seed : int
        Seed of the distortion's random generator.
    pose_file : str or Path, optional
        For ``name == "pose_set"``: the pose, which must have the reference's faces.
    pose_sha256 : str, optional
        The pose file's sha256 when the config gives one (a remote pose): checked first.

    Returns
    -------
    nf : int
        Facets of the distorted mesh.

    Raises
    ------
    ValueError
        From the distortion (a level out of range...), or a pose whose faces differ.
    """
    V, F = read_ply(reference)
    if pose_file is not None:
        if pose_sha256:
            check_sha256(pose_file, pose_sha256)
        V2, F2 = load_mesh(pose_file)
        if F2.shape != F.shape or not np.array_equal(F2, F):
            raise ValueError(f"{pose_file}: its faces differ from the reference's "
                             f"({len(F2)} against {len(F)} facets): a pose set needs identical "
                             "connectivity")
    else:
        V2, F2 = apply(name, V, F, float(level), seed=seed)
        if one_to_one(name) and len(F2) != len(F):
            raise ValueError(f"{name} should keep the {len(F)} facets, gave {len(F2)}")
    write_ply(output, V2, F2)
    print(f"{name} at level {level} (seed {seed}): {len(F)} facets -> {len(F2)} facets, "
          f"{len(V2)} vertices -> {output}")
    return len(F2)


def _main(snakemake):
    from distortions.plan import POSE_SET

    name = getattr(snakemake.wildcards, "distortion", POSE_SET)
    distorted_mesh(snakemake.input.mesh, snakemake.output.mesh, name, snakemake.wildcards.level,
                   seed=snakemake.params.seed,
                   pose_file=getattr(snakemake.params, "pose_file", None),
                   pose_sha256=getattr(snakemake.params, "pose_sha256", None))


if "snakemake" in globals():
    run_step(snakemake, _main)  # noqa: F821
