"""The memory an estimator needs on a mesh, to refuse a mesh that cannot fit before any work."""

from pathlib import Path

#: Peak bytes per facet beyond the mesh, measured with :func:`thickness.bench.peak_memory.
#: peak_memory` on the subdivided armadillo, rounded up by about a quarter. δ_SDF and t:
#: ``python -m thickness.bench --scan 2 3 --split 19``, the largest of 467k, 1.87M and 10.5M
#: facets (δ_SDF 465; t 745 at 1.87M and 719 at 10.5M since its samples are laid out in the
#: cones' order, 707 before; below 467k facets :data:`FIXED_BYTES` covers them). libigl 254,
#: the inscribed sphere 635, CGAL's tool 1,219: the largest of 117k, 467k and 1.87M, the
#: inscribed sphere's before the caster's set-up moved into the core, which holds less. On the
#: armadillo split once (117k facets): trimesh's ray 4,960 (its multiple-hit intersector and
#: closest-point tree), MeshLab's SDF 423, the voxel local thickness 16 beyond its voxels at 64
#: voxels (its grid, which the estimator bounds itself, is what it holds: 14 MB in all there).
BYTES_PER_FACET = {"sdf": 600, "t": 950, "libigl_sdf": 350, "inscribed_sphere": 800,
                   "cgal_sdf": 1600, "trimesh_ray": 6200, "meshlab_sdf": 550,
                   "local_thickness": 100}
#: Bytes per facet for an estimator measured nowhere: a generous bound.
UNMEASURED_BYTES_PER_FACET = 4000
#: What the command holds whatever the mesh: the interpreter and its libraries (150 MB with
#: the fish loaded, measured), δ_SDF's block of draws (64 MB).
FIXED_BYTES = 250 * 2**20

_UNITS = {"": 1, "K": 2**10, "M": 2**20, "G": 2**30, "T": 2**40}


def memory_needed(method, facets, vertices):
    """Bytes the command needs to run ``method`` on a mesh of this size (an upper estimate):
    the mesh itself (float64 vertices, int64 facets), what ``method`` holds beyond it, and
    :data:`FIXED_BYTES`."""
    mesh = 24 * int(vertices) + 24 * int(facets)
    return FIXED_BYTES + mesh + BYTES_PER_FACET.get(method, UNMEASURED_BYTES_PER_FACET) * int(facets)


def parse_size(given):
    """Bytes in ``given``: a number with an optional unit K, M, G or T (powers of 1024)."""
    text = str(given).strip().upper().removesuffix("B")
    unit = text[-1:] if text[-1:] in _UNITS else ""
    try:
        value = float(text[: len(text) - len(unit)])
    except ValueError:
        raise ValueError(f"--max-memory must be a size such as 8G or 500M, got {given!r}") from None
    if not value > 0:
        raise ValueError(f"--max-memory must be positive, got {given!r}")
    return int(value * _UNITS[unit])


def available_memory():
    """Bytes the machine can give now (``MemAvailable`` of ``/proc/meminfo``), else None."""
    try:
        for line in Path("/proc/meminfo").read_text().splitlines():
            if line.startswith("MemAvailable:"):
                return int(line.split()[1]) * 1024
    except OSError:
        pass
    return None


def format_size(size):
    """``size`` bytes as GB or MB, for messages."""
    return f"{size / 2**30:.1f} GB" if size >= 2**30 else f"{size / 2**20:.0f} MB"
