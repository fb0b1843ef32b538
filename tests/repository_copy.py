"""A scratch copy of the repository's workflow, for the tests that run it or change its code."""

import os
import shutil
import subprocess
import sys
from pathlib import Path

REPO = Path(__file__).resolve().parents[1]
#: Everything the workflow reads of the repository: its code, config, profile and lock, the
#: pyproject.toml that names the packages and the compiled core (the code fingerprints read
#: it), and the built core and CGAL tool inside thickness/. The modules' bytecode comes along
#: (its files keep their times, so Python takes it only for an unchanged module).
WORKFLOW = ("Snakefile", "config", "profiles", "pipeline", "meshes", "analytic", "distortions",
            "thickness", "segmentation", "metrics", "reports", "pyproject.toml", "setup.py",
            "uv.lock")


def copy_repository(destination):
    """Copy the workflow's files into ``destination`` (created); return it as a Path."""
    destination = Path(destination)
    destination.mkdir(parents=True, exist_ok=True)
    for name in WORKFLOW:
        source = REPO / name
        if source.is_dir():
            shutil.copytree(source, destination / name, symlinks=True,
                            ignore=shutil.ignore_patterns("target"))
        else:
            shutil.copy2(source, destination / name)
    return destination


def snakemake(copy, *arguments, configfiles=("smoke.yaml",), extra_path=()):
    """Run ``snakemake`` on the copy (its own code, then ``extra_path``, first on the path);
    the finished process."""
    environment = dict(os.environ, PYTHONPATH=os.pathsep.join([str(copy), *extra_path]))
    files = [str(copy / "config" / f) if not Path(f).is_absolute() else f for f in configfiles]
    return subprocess.run(
        [sys.executable, "-m", "snakemake", "-s", str(copy / "Snakefile"), "--directory",
         str(copy), *(["--configfile", *files] if files else []), *arguments],
        capture_output=True, text=True, env=environment, cwd=copy, check=False)
