"""Workflow step: download a public mesh file once, and check it against its sha256."""

import hashlib
import urllib.request
from pathlib import Path

from meshes.check_mesh import MeshError
from pipeline.atomic_output import atomic_output
from pipeline.workflow_step import run_step

#: Seconds without a byte from the server before the download gives up (the rule retries).
TIMEOUT = 60


def download_mesh(url, sha256, out, timeout=TIMEOUT):
    """Fetch ``url`` into ``out`` when its content has the sha256 ``sha256``.

    Parameters
    ----------
    url : str
        http, https or file URL.
    sha256 : str
        64 hex digits.
    out : str or Path
        Written atomically: a failed or mismatching download leaves nothing.
    timeout : float
        Seconds.

    Returns
    -------
    int
        Bytes written.

    Raises
    ------
    MeshError
        The server cannot be reached or answers with an error, or the content's sha256
        differs (the message names the URL and both sums).
    """
    digest = hashlib.sha256()
    with atomic_output(out) as temporary:
        try:
            with urllib.request.urlopen(url, timeout=timeout) as response, open(temporary, "wb") as file:
                while chunk := response.read(1 << 20):
                    digest.update(chunk)
                    file.write(chunk)
        except OSError as error:  # URLError, HTTPError and timeouts are OSErrors
            raise MeshError(f"cannot download {url}: {getattr(error, 'reason', error)}; check "
                            "the URL and the network, or put a copy at the mesh's local path") from None
        if digest.hexdigest() != sha256.lower():
            raise MeshError(f"{url}: the download has sha256 {digest.hexdigest()}, the config "
                            f"expects {sha256.lower()}: the file changed at its source, or the "
                            "config's sha256 is wrong")
    return Path(out).stat().st_size


def check_sha256(path, sha256):
    """Raise :class:`MeshError` naming ``path`` and both sums unless its sha256 is ``sha256``."""
    with open(path, "rb") as file:
        actual = hashlib.file_digest(file, "sha256").hexdigest()
    if actual != sha256.lower():
        raise MeshError(f"{path} has sha256 {actual}, the config expects {sha256.lower()}: "
                        "replace the file or correct the config's sha256")


def _main(snakemake):
    size = download_mesh(snakemake.params.url, snakemake.params.sha256, snakemake.output[0])
    print(f"{snakemake.params.url}: {size} bytes, sha256 {snakemake.params.sha256} -> "
          f"{snakemake.output[0]}")


if "snakemake" in globals():
    run_step(snakemake, _main)  # noqa: F821
