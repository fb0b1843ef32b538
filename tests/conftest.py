from pathlib import Path

import pytest

SHARED_MESHES = Path(__file__).resolve().parents[2] / "shared" / "meshes"


@pytest.fixture(scope="session")
def shared_meshes():
    """The benchmark meshes in ../shared/meshes (beside the repository), or skip."""
    if not SHARED_MESHES.is_dir():
        pytest.skip(f"../shared/meshes not found: no folder {SHARED_MESHES}")
    return SHARED_MESHES


#: Where a workflow run keeps what it computed from files' content, across runs, and the
#: caches there: the source analysis (Snakefile), the mesh files' facts and the analytic
#: meshes' facet counts (analytic/common.smk, analytic.shape_facets).
WORKFLOW_CACHES = Path(".snakemake") / "thickness-bench"
CACHE_FILES = ("source_analysis.json", "mesh_files.json", "shape_facets.json")


@pytest.fixture(scope="session")
def warm_workflow_caches(tmp_path_factory):
    """``seed(directory)``: give a workflow directory the caches of one default dry run.

    A run in a new directory first analyses every module the jobs import, builds each
    analytic mesh to count its facets and reads the mesh files (3 s of each dry run of the
    default config). Those caches are keyed by what they were computed from (a file's
    content or its size and time, a shape's code and arguments), so a copy plans the same
    DAG as a cold start, only sooner; nothing else of the run (its fingerprints, its lock
    record) is copied.
    """
    import shutil
    import subprocess
    import sys

    repo = Path(__file__).resolve().parents[1]
    warm = tmp_path_factory.mktemp("workflow-caches")
    done = subprocess.run(
        [sys.executable, "-m", "snakemake", "-s", str(repo / "Snakefile"), "--directory", str(warm),
         "-n", "--quiet", "rules"], capture_output=True, text=True, check=False)
    assert done.returncode == 0, done.stderr[-2000:]
    caches = [warm / WORKFLOW_CACHES / name for name in CACHE_FILES
              if (warm / WORKFLOW_CACHES / name).is_file()]
    assert caches, f"the dry run left none of {CACHE_FILES} in {warm / WORKFLOW_CACHES}"

    def seed(directory):
        target = Path(directory) / WORKFLOW_CACHES
        target.mkdir(parents=True, exist_ok=True)
        for cache in caches:
            shutil.copyfile(cache, target / cache.name)

    return seed
