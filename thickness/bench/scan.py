"""The estimators on scans of millions of facets: the armadillo subdivided by midpoints.

Each midpoint subdivision (``trimesh.remesh.subdivide``) splits every facet into four, so
levels 0 to 4 hold 29,170, 116,680, 466,720, 1,866,880 and 7,467,520 facets; a split of every
facet into ``N²`` (:func:`thickness.bench.split_facets.split_facets`) reaches the sizes between,
e.g. 10,530,370 facets at ``N = 19``. For every mesh and estimator (δ_SDF and t, their
defaults, seed 0) a fresh process loads the mesh and measures the estimator's wall time, its
rays per second over the whole run, the rate bare embreex casts random inward rays from the
facet centroids of the same mesh on the same threads, the share of the run in its ray stages
(δ_SDF: its cones; t: its cone rounds and its searches) and the peak memory beyond the mesh
(:func:`thickness.bench.peak_memory.peak_memory`).
Before it times anything the process writes as much memory as the estimator will hold
(:func:`touch_memory`), so that neither side pays for the first touch of the machine's pages.
"""

import json
import subprocess
import sys
import threading
import time
from pathlib import Path

import numpy as np

from meshes.load_mesh import load_mesh
from thickness.bench.peak_memory import peak_memory
from thickness.bench.split_facets import split_facets
from thickness.estimators.sdf.shape_diameter import sdf
from thickness.estimators.t.robust import robust
from thickness.memory_needed import memory_needed
from thickness.rays.facet_frames import facet_frames

SHARED_MESHES = Path(__file__).resolve().parents[3] / "shared" / "meshes"
ESTIMATORS = {"sdf": sdf, "t": robust}
#: Rays of the bare-embreex measurement (at most one per facet).
BARE_RAYS = 2_000_000


def subdivided_armadillo(level, frequency=1, shared=SHARED_MESHES):
    """The armadillo of ``shared``, every facet split into ``frequency²``, then ``level`` midpoint
    subdivisions: ``(V, F)``."""
    import trimesh

    path = Path(shared) / "armadillo.obj"
    if not path.is_file():
        raise FileNotFoundError(f"{path} is missing: the scan benchmark needs ../shared/meshes")
    V, F = load_mesh(path)
    if frequency > 1:
        V, F = split_facets(V, F, frequency)
    for _ in range(level):
        V, F = trimesh.remesh.subdivide(V, F)
    return np.ascontiguousarray(V, dtype=np.float64), np.ascontiguousarray(F, dtype=np.int64)


def bare_embreex_rate(V, F, threads, seed=0, count=None):
    """Rays per second bare embreex casts of random inward rays from the facet centroids.

    Up to ``BARE_RAYS`` facets drawn at random, one ray each (or ``count`` rays from facets
    drawn with replacement), uniform in the inward hemisphere, started ``1e-6`` of the
    diagonal inside; ``threads`` Python threads each call embreex's ``run`` (which releases
    the GIL) on their share.
    """
    import embreex.mesh_construction
    import embreex.rtcore_scene

    diagonal = float(np.linalg.norm(V.max(axis=0) - V.min(axis=0)))
    centroids, inward, _, degenerate = facet_frames(V, F, diagonal)
    rng = np.random.default_rng(seed)
    facets = np.flatnonzero(~degenerate)
    facets = (rng.choice(facets, size=min(BARE_RAYS, len(facets)), replace=False) if count is None
              else rng.choice(facets, size=count, replace=True))
    directions = rng.normal(size=(len(facets), 3))
    directions /= np.linalg.norm(directions, axis=1, keepdims=True)
    flip = np.einsum("ij,ij->i", directions, inward[facets]) < 0
    directions[flip] *= -1.0
    origins = (centroids[facets] + 1e-6 * diagonal * directions).astype(np.float32)
    directions = directions.astype(np.float32)
    scene = embreex.rtcore_scene.EmbreeScene()
    embreex.mesh_construction.TriangleMesh(scene=scene, vertices=V[F].astype(np.float32))
    shares = np.array_split(np.arange(len(facets)), threads)
    workers = [threading.Thread(target=scene.run, args=(origins[s], directions[s])) for s in shares]
    began = time.perf_counter()
    for worker in workers:
        worker.start()
    for worker in workers:
        worker.join()
    return len(facets) / (time.perf_counter() - began)


def touch_memory(nbytes):
    """Write ``nbytes`` once and free them, before anything is timed.

    A virtual machine that backs its memory lazily makes the first write of a page far
    dearer than later ones (on this project's machine a fresh process wrote its first GB in
    12 s, the next in 0.2 s), which would charge the estimator, run first in its process,
    for pages that bare embreex then gets warm.
    """
    block = np.ones(max(int(nbytes), 0) // 8)
    del block


def measure(level, method, threads, coherent=True, seed=0, frequency=1):
    """One row of the scan table, measured in this process (call it in a fresh one)."""
    import os

    os.environ["THICKNESS_THREADS"] = str(threads)
    V, F = subdivided_armadillo(level, frequency)
    touch_memory(memory_needed(method, len(F), len(V)))
    estimate = ESTIMATORS[method]
    (_, info), peak = peak_memory(
        lambda: estimate(V, F, seed=seed, return_info=True, coherent=coherent)
    )
    bare = bare_embreex_rate(V, F, threads, seed)
    return {
        "level": level, "frequency": frequency, "facets": len(F), "method": method, "threads": threads,
        "order": "Morton" if coherent else "facet", "k": info["k"], "seconds": info["seconds"],
        "rays": info["rays"], "rays_per_second": info["rays"] / info["seconds"],
        "seconds_in_stages": info.get("seconds_rays",
                                      info.get("seconds_cones", 0) + info.get("seconds_search", 0)),
        "bare_embreex_rays_per_second": bare, "peak_bytes": peak,
    }


def measure_in_child(level, method, threads, coherent=True, seed=0, frequency=1):
    """:func:`measure` in a new Python process, so each peak is its own."""
    command = [sys.executable, "-m", "thickness.bench.scan", str(level), method, str(threads),
               "1" if coherent else "0", str(seed), str(frequency)]
    done = subprocess.run(command, capture_output=True, text=True, check=False)
    if done.returncode != 0:
        raise RuntimeError(f"{' '.join(command)} failed: {done.stderr.strip().splitlines()[-1:]}")
    return json.loads(done.stdout.strip().splitlines()[-1])


def format_row(row):
    """One printed line of the scan table."""
    ratio = row["rays_per_second"] / row["bare_embreex_rays_per_second"]
    return (f"{row['facets']:>10,} {row['method']:6} {row['order']:7} {row['k'] or '-'!s:>4} "
            f"{row['seconds']:>8.1f} {row['rays'] / 1e6:>8.1f} "
            f"{row['rays_per_second'] / 1e6:>8.2f} {row['bare_embreex_rays_per_second'] / 1e6:>8.2f} "
            f"{ratio:>6.2f} {row['seconds_in_stages'] / row['seconds']:>6.0%} "
            f"{row['peak_bytes'] / 1e6:>8.0f} {row['peak_bytes'] / row['facets']:>8.0f}")


HEADER = (f"{'facets':>10} {'method':6} {'order':7} {'k':>4} {'seconds':>8} {'M rays':>8} "
          f"{'M rays/s':>8} {'embreex':>8} {'ratio':>6} {'stages':>6} {'peak MB':>8} "
          f"{'B/facet':>8}")


if __name__ == "__main__":
    level, method, threads, coherent, seed, frequency = sys.argv[1:7]
    print(json.dumps(measure(int(level), method, int(threads), coherent == "1", int(seed),
                             int(frequency))))
