"""compile_project_bytecode: the jobs import the bytecode it writes, never a stale one."""

import importlib.util
import os
import subprocess
import sys
import tomllib
from pathlib import Path

from pipeline.project_bytecode import PACKAGES, compile_project_bytecode


def _package(root, value):
    module = root / "toy" / "answer.py"
    module.parent.mkdir(parents=True, exist_ok=True)
    (module.parent / "__init__.py").write_text("")
    module.write_text(f"VALUE = {value}\n")
    return module


def _imported_value(root):
    done = subprocess.run(
        [sys.executable, "-c", "import toy.answer; print(toy.answer.VALUE)"], cwd=root,
        env=dict(os.environ, PYTHONDONTWRITEBYTECODE="1", PYTHONPATH=str(root)),
        capture_output=True, text=True, check=True)
    return int(done.stdout)


def test_a_job_imports_the_bytecode_written_before_it(tmp_path):
    module = _package(tmp_path, 1)
    assert compile_project_bytecode(tmp_path, ["toy"])
    cached = importlib.util.cache_from_source(str(module))
    assert os.path.isfile(cached)
    # Same size and time, other code: only an import that reads the bytecode sees 1.
    stat = module.stat()
    module.write_text("VALUE = 2\n")
    os.utime(module, ns=(stat.st_atime_ns, stat.st_mtime_ns))
    assert _imported_value(tmp_path) == 1


def test_an_edited_module_is_compiled_again_and_an_unchanged_one_left(tmp_path):
    module = _package(tmp_path, 1)
    compile_project_bytecode(tmp_path, ["toy"])
    cached = importlib.util.cache_from_source(str(module))
    written = os.stat(cached).st_mtime_ns
    compile_project_bytecode(tmp_path, ["toy"])
    assert os.stat(cached).st_mtime_ns == written  # current: not rewritten
    module.write_text("VALUE = 30\n")
    assert _imported_value(tmp_path) == 30  # stale bytecode is never used
    assert compile_project_bytecode(tmp_path, ["toy"])
    assert os.stat(cached).st_mtime_ns != written


def test_a_module_that_does_not_compile_is_reported_not_raised(tmp_path):
    _package(tmp_path, 1)
    (tmp_path / "toy" / "broken.py").write_text("def (:\n")
    assert compile_project_bytecode(tmp_path, ["toy"]) is False


def test_every_package_of_the_install_is_compiled():
    pyproject = tomllib.loads((Path(__file__).parents[1] / "pyproject.toml").read_text())
    top_level = {name.split(".")[0] for name in pyproject["tool"]["setuptools"]["packages"]}
    assert set(PACKAGES) == top_level
