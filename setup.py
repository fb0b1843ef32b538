"""Build hook: one clear line when the Rust toolchain the compiled core needs is missing."""

import shutil
import sys

from setuptools import setup

if shutil.which("cargo") is None:
    sys.exit(
        "error: thickness-bench builds its compiled core (thickness/core, Rust) with cargo, "
        "which is not on PATH: install Rust from https://rustup.rs (or your system's cargo "
        "package) and run `pip install -e .` again"
    )

setup()
