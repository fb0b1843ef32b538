"""software_environment: the lock's hash, and every difference between the lock and this Python."""

import hashlib
import importlib.metadata
import json

from pipeline.software_environment import (
    LOCK,
    LOG_PREFIX,
    environment_log_line,
    environment_mismatch,
    read_environment_log_line,
    software_environment,
    write_environment,
)

NUMPY = importlib.metadata.version("numpy")


def _lock(path, packages):
    """A uv.lock holding ``packages`` (name -> version) and the project itself."""
    text = 'version = 1\nrequires-python = ">=3.11"\n\n'
    text += '[[package]]\nname = "thickness-bench"\nversion = "0.1.0"\nsource = { editable = "." }\n\n'
    for name, version in packages.items():
        text += (f'[[package]]\nname = "{name}"\nversion = "{version}"\n'
                 'source = { registry = "https://pypi.org/simple" }\n\n')
    path.write_text(text)
    return path


def test_a_lock_holding_the_installed_versions_matches(tmp_path):
    lock = _lock(tmp_path / "uv.lock", {"numpy": NUMPY, "NOT_installed.pkg": "1.0"})
    environment = software_environment(lock)
    assert environment["lock_sha256"] == hashlib.sha256(lock.read_bytes()).hexdigest()
    assert environment["differ"] == [] and environment_mismatch(environment) is None
    assert environment["packages"]["numpy"] == NUMPY
    # installed but not locked: everything but numpy (names normalised), never the project
    assert "numpy" not in environment["unlocked"] and "scipy" in environment["unlocked"]
    assert "thickness-bench" not in environment["unlocked"]


def test_another_locked_version_is_named_with_both_versions(tmp_path):
    lock = _lock(tmp_path / "uv.lock", {"numpy": "0.0.1", "SciPy": "0.0.2"})
    environment = software_environment(lock)
    scipy = importlib.metadata.version("scipy")
    assert environment["differ"] == [["numpy", NUMPY, "0.0.1"], ["scipy", scipy, "0.0.2"]]
    line = environment_mismatch(environment)
    assert f"numpy {NUMPY} (lock: 0.0.1), scipy {scipy} (lock: 0.0.2)" in line
    assert "uv sync --locked" in line and "\n" not in line


def test_no_lock_says_so(tmp_path):
    environment = software_environment(tmp_path / "uv.lock")
    assert environment["lock_sha256"] is None and environment["differ"] == []
    assert environment_mismatch(environment).startswith("no lock at ")


def test_the_record_and_the_log_line(tmp_path):
    lock = _lock(tmp_path / "uv.lock", {"numpy": NUMPY})
    written = write_environment(tmp_path / "logs" / "environment.json", lock)
    assert json.loads((tmp_path / "logs" / "environment.json").read_text()) == written
    line = environment_log_line(lock)
    assert line.startswith(LOG_PREFIX + written["lock_sha256"] + "; python ")
    assert f"numpy {NUMPY}" in line and "manifold3d " in line
    digest, versions = read_environment_log_line(line)
    assert digest == written["lock_sha256"] and versions.startswith("python ")
    assert f"numpy {NUMPY}" in versions and read_environment_log_line("done in 1 s") is None


def test_the_repository_environment_is_the_lock():
    """The tests run in the environment `uv sync --locked --extra test` made from uv.lock."""
    assert LOCK.is_file(), "uv.lock is missing beside the code"
    mismatch = environment_mismatch(software_environment())
    assert mismatch is None, mismatch


def test_the_log_line_reads_the_versions_importlib_metadata_gives(tmp_path, monkeypatch):
    import importlib.metadata
    import sys

    from pipeline.software_environment import KEY_PACKAGES

    line = environment_log_line()
    for name in KEY_PACKAGES:
        assert f"{name} {importlib.metadata.version(name)}" in line
    # a shadowing copy later on sys.path does not win; an absent package is said so
    (tmp_path / "numpy-0.0.1.dist-info").mkdir()
    monkeypatch.setattr(sys, "path", [*sys.path, str(tmp_path)])
    assert f"numpy {importlib.metadata.version('numpy')}" in environment_log_line()
    monkeypatch.setattr("pipeline.software_environment.KEY_PACKAGES", ("no-such-package",))
    assert environment_log_line().endswith("no-such-package not installed")
