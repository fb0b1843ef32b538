"""Where the file of a mesh comes from: a path, or a URL with its sha256 (and a local copy)."""

import re
from pathlib import Path, PurePosixPath
from urllib.parse import urlparse

#: Where downloaded meshes are kept, relative to the working directory, one file per sha256.
DOWNLOADS = "results/downloads"

_SHA256 = re.compile(r"[0-9a-f]{64}")


def mesh_source(given, key, root):
    """The file a ``meshes:`` or ``pose_sets:`` entry names, and how it arrives.

    Parameters
    ----------
    given : str or dict
        A path (absolute, or relative to ``root``), or ``{url, sha256, local}``: a public
        file (http, https or file URL) with its sha256, and optionally a path where a copy
        may already be (e.g. ``../shared/meshes/fish.obj``).
    key : str
        The config key, for the error message.
    root : str or Path
        The repository.

    Returns
    -------
    dict
        ``file``: the path the workflow reads (the local copy when it exists, else
        ``results/downloads/SHA256.EXT``, relative to the working directory); ``url``,
        ``sha256`` (None for a plain path); ``download``: the URL to fetch into ``file``, or
        None when the file is a path of the config or a local copy that is present. Whether
        the file's content has that sha256 is checked where it is read (the download step
        and the reference mesh's job), so a mismatch fails that mesh's jobs only.

    Raises
    ------
    ValueError
        Naming the config key: a sha256 that is not 64 hex digits, a URL that is not
        http(s) or file, or whose path has no file extension (the mesh format).
    """
    root = Path(root)
    if isinstance(given, str):
        return {"file": str(_resolve(root, given)), "url": None, "sha256": None, "download": None}
    url, sha256 = given["url"], str(given["sha256"]).lower()
    if not _SHA256.fullmatch(sha256):
        raise ValueError(f"config key {key}.sha256: {given['sha256']!r} is not a sha256 "
                         "(64 hex digits; `sha256sum FILE` prints it)")
    parsed = urlparse(url)
    if parsed.scheme not in ("http", "https", "file"):
        raise ValueError(f"config key {key}.url: {url!r} is not an http, https or file URL")
    suffix = PurePosixPath(parsed.path).suffix.lower()
    if not suffix:
        raise ValueError(f"config key {key}.url: {url!r} has no file extension; the mesh "
                         "format is read from it (.obj, .off, .ply, .stl)")
    local = given.get("local")
    if local is not None and _resolve(root, local).is_file():
        return {"file": str(_resolve(root, local)), "url": url, "sha256": sha256, "download": None}
    return {"file": f"{DOWNLOADS}/{sha256}{suffix}", "url": url, "sha256": sha256,
            "download": url}


def _resolve(root, given):
    path = Path(given)
    return path if path.is_absolute() else root / path
