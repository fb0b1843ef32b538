"""Build hook: one clear line when the Rust toolchain the compiled core needs is missing, and
the optional CGAL tool (``thickness/_cgal_tool``, from ``thickness/cgal/cgal_tool.cpp``).

The CGAL tool is an executable, not an extension (why: ``thickness/cgal_run.py``). It is built
when CGAL >= 5.5's headers are found (``CGAL_INCLUDE_DIR``, ``$CONDA_PREFIX/include``,
Homebrew's prefix, ``/usr/local/include``, ``/usr/include``) with the C++ compiler of ``$CXX``
(default ``c++``); without them, or when the compile fails, the install goes on without it and
prints one line saying what to install (``uv sync -v`` shows it; uv hides build output
otherwise).
"""

import os
import shutil
import subprocess
import sys
from pathlib import Path

from setuptools import setup
from setuptools.command.build_ext import build_ext

if shutil.which("cargo") is None:
    sys.exit(
        "error: thickness-bench builds its compiled core (thickness/core, Rust) with cargo, "
        "which is not on PATH: install Rust from https://rustup.rs (or your system's cargo "
        "package) and run `pip install -e .` again"
    )

HERE = Path(__file__).resolve().parent
CGAL_SOURCE = HERE / "thickness" / "cgal" / "cgal_tool.cpp"
CGAL_TOOL = "_cgal_tool.exe" if sys.platform == "win32" else "_cgal_tool"
CGAL_INSTALL = (
    "CGAL >= 5.5 headers not found: thickness-bench installs without its CGAL reference "
    "(thickness.cgal_sdf, segmentation.cgal_segmentation); to build it install them "
    "(Debian/Ubuntu: apt-get install libcgal-dev; conda: conda install -c conda-forge cgal-cpp; "
    "macOS: brew install cgal) and reinstall (uv sync --reinstall-package thickness-bench)"
)


def _include_dirs():
    """Candidate include folders, CGAL's first, then those of its dependencies (Boost, GMP)."""
    found = [os.environ.get("CGAL_INCLUDE_DIR", "")]
    if os.environ.get("CONDA_PREFIX"):
        found.append(os.path.join(os.environ["CONDA_PREFIX"], "include"))
    brew = shutil.which("brew")
    if brew:
        try:
            prefix = subprocess.run([brew, "--prefix"], capture_output=True, text=True,
                                    timeout=30, check=False).stdout.strip()
            found.append(os.path.join(prefix, "include"))
        except (OSError, subprocess.SubprocessError):
            pass
    found += ["/opt/homebrew/include", "/usr/local/include", "/usr/include"]
    return [d for d in dict.fromkeys(found) if d and os.path.isdir(d)]


def _cgal_version(include):
    """CGAL's version number (e.g. 1050501000) in ``include``, or None."""
    header = Path(include) / "CGAL" / "version.h"
    if not header.is_file():
        return None
    for line in header.read_text(errors="replace").splitlines():
        parts = line.split()
        if len(parts) == 3 and parts[:2] == ["#define", "CGAL_VERSION_NR"]:
            return int(parts[2].rstrip("L"))
    return None


def build_cgal_tool(out_dir, build_temp):
    """Compile the CGAL tool into ``out_dir``; return the one line to print, or None."""
    includes = _include_dirs()
    with_cgal = [d for d in includes if (_cgal_version(d) or 0) >= 1050500000]
    target = out_dir / CGAL_TOOL
    target.unlink(missing_ok=True)  # never leave a tool of an earlier build
    if not with_cgal:
        return CGAL_INSTALL
    out_dir.mkdir(parents=True, exist_ok=True)
    os.makedirs(build_temp, exist_ok=True)
    log = Path(build_temp) / "cgal_tool.log"
    compiler = os.environ.get("CXX", "c++").split()
    # no -DNDEBUG: CGAL's own checks (preconditions, assertions) stay on, so a mesh it cannot
    # take is one line with CGAL's reason rather than undefined behaviour
    flags = ["-std=c++17", "-O2", "-pthread"]
    include_flags = [f"-I{d}" for d in dict.fromkeys(with_cgal[:1] + includes)]
    lib_flags = [f"-L{Path(d).parent / 'lib'}" for d in includes if (Path(d).parent / "lib").is_dir()]
    command = [*compiler, *flags, *include_flags, "-o", str(target), str(CGAL_SOURCE),
               *lib_flags, "-lgmp", "-lmpfr"]
    try:
        done = subprocess.run(command, capture_output=True, text=True, timeout=1800,
                              check=False)
    except (OSError, subprocess.SubprocessError) as error:
        return f"could not compile the CGAL tool ({error}): installing without it"
    log.write_text(" ".join(command) + "\n" + done.stdout + done.stderr)
    if done.returncode != 0:
        target.unlink(missing_ok=True)
        return (f"could not compile the CGAL tool with {compiler[0]} (CGAL in {with_cgal[0]}; "
                f"compiler output in {log}): installing without it")
    return None


class build_ext_with_cgal(build_ext):
    """setuptools' build_ext (which setuptools-rust extends), then the CGAL tool."""

    def run(self):
        super().run()
        if self.inplace or self.editable_mode:
            out_dir = HERE / "thickness"
        else:
            out_dir = Path(self.build_lib) / "thickness"
        message = build_cgal_tool(out_dir, self.build_temp)
        if message:
            print(message, file=sys.stderr)


setup(cmdclass={"build_ext": build_ext_with_cgal})
