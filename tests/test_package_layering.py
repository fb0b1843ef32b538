"""The data flows one way: each package imports only from the packages before it.

pipeline -> meshes -> analytic -> distortions -> thickness -> segmentation -> metrics -> reports
"""

import ast
from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parents[1]
ORDER = ["pipeline", "meshes", "analytic", "distortions", "thickness", "segmentation",
         "metrics", "reports"]


def _imported_packages(path):
    """The project packages a module imports (absolute imports, at any depth of the file)."""
    tree = ast.parse(path.read_text(), filename=str(path))
    found = set()
    for node in ast.walk(tree):
        if isinstance(node, ast.Import):
            found.update(alias.name.split(".")[0] for alias in node.names)
        elif isinstance(node, ast.ImportFrom) and node.level == 0 and node.module:
            found.add(node.module.split(".")[0])
    return found & set(ORDER)


@pytest.mark.parametrize("package", ORDER)
def test_a_package_imports_only_from_those_before_it(package):
    allowed = set(ORDER[: ORDER.index(package) + 1])
    offending = {
        str(path.relative_to(REPO)): sorted(_imported_packages(path) - allowed)
        for path in sorted((REPO / package).rglob("*.py"))
        if _imported_packages(path) - allowed
    }
    assert not offending, f"{package} may import only from {sorted(allowed)}: {offending}"


def test_the_check_sees_a_backward_import(tmp_path):
    module = tmp_path / "m.py"
    module.write_text("import numpy\nfrom reports.style import COLORS\n\ndef f():\n"
                      "    from metrics import stats\n")
    assert _imported_packages(module) == {"reports", "metrics"}
