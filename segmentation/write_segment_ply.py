"""A mesh with one colour per segment, as a PLY file for MeshLab."""

import colorsys

import numpy as np

from pipeline import atomic_output

#: The golden ratio's fraction: consecutive hues as far apart as possible, for any count.
_HUE_STEP = 0.6180339887498949


def write_segment_ply(path, V, F, segments):
    """Write ``(V, F)`` with each facet coloured by its segment, one distinct colour each.

    ``thickness.write_colored_ply`` maps a scalar to a continuous colormap, which would give
    neighbouring segment numbers nearly the same colour; here segment ``i`` has hue
    ``i * 0.618...`` (mod 1) with brightness and saturation cycling over three levels, and no
    two segments share a colour (a clash after rounding to 8 bits is moved to a free colour).
    The file is written atomically.

    Parameters
    ----------
    path : str or Path
        Output ``.ply`` file.
    V : (nv, 3) float
    F : (nf, 3) int
    segments : (nf,) int
        Non-negative segment numbers, e.g. from :func:`segment_by_thickness`.

    Returns
    -------
    colors : (s, 4) uint8
        RGBA of segment ``0 .. s-1``, ``s = segments.max() + 1``.
    """
    import trimesh

    F = np.asanyarray(F)
    segments = np.asanyarray(segments)
    if segments.shape != (len(F),) or not np.issubdtype(segments.dtype, np.integer):
        raise ValueError(
            f"need one integer segment per facet ({len(F)}), got {segments.dtype} {segments.shape}"
        )
    if len(segments) and segments.min() < 0:
        raise ValueError("segment numbers must be >= 0")
    colors = _segment_colors(int(segments.max()) + 1 if len(segments) else 0)
    mesh = trimesh.Trimesh(np.asanyarray(V, dtype=np.float64), F,
                           face_colors=colors[segments], process=False)
    with atomic_output(path) as temporary:
        mesh.export(temporary, file_type="ply")
    return colors


def _segment_colors(count):
    """``count`` distinct opaque RGBA colours, the first ones most different from each other."""
    levels = [(0.85, 0.95), (0.55, 0.80), (0.95, 0.65)]  # (saturation, value)
    rgb = np.array(
        [colorsys.hsv_to_rgb((i * _HUE_STEP) % 1.0, *levels[(i // 7) % 3]) for i in range(count)]
    ).reshape(-1, 3)
    colors = np.round(rgb * 255).astype(np.int64)
    # for large counts hues crowd: move any clash to the nearest unused code, deterministically
    codes = colors[:, 0] << 16 | colors[:, 1] << 8 | colors[:, 2]
    _, first = np.unique(codes, return_index=True)
    if len(first) < count:
        used = set(codes[np.sort(first)].tolist())
        clashes = np.setdiff1d(np.arange(count), first)
        for i in clashes:
            code = int(codes[i])
            while code in used:
                code = (code + 1) % (1 << 24)
            used.add(code)
            codes[i] = code
        colors = np.column_stack([codes >> 16 & 255, codes >> 8 & 255, codes & 255])
    return np.column_stack([colors, np.full(count, 255)]).astype(np.uint8)
