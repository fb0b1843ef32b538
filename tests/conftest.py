from pathlib import Path

import pytest

SHARED_MESHES = Path(__file__).resolve().parents[2] / "shared" / "meshes"


@pytest.fixture(scope="session")
def shared_meshes():
    """The benchmark meshes in ../shared/meshes (beside the repository), or skip."""
    if not SHARED_MESHES.is_dir():
        pytest.skip(f"../shared/meshes not found: no folder {SHARED_MESHES}")
    return SHARED_MESHES
