"""Layering rules of DESIGN.md: gep imports only numpy/numba; sim never imports gep."""

import ast
import sys
from pathlib import Path

SRC = Path(__file__).resolve().parents[1] / "src" / "emot"


def imports(path: Path) -> set[str]:
    names = set()
    for node in ast.walk(ast.parse(path.read_text())):
        if isinstance(node, ast.Import):
            names.update(a.name for a in node.names)
        elif isinstance(node, ast.ImportFrom) and node.module and node.level == 0:
            names.add(node.module)
    return names


def test_gep_imports_only_numpy_and_numba():
    allowed = {"numpy", "numba", "sympy"}  # sympy only inside export's functions
    for path in (SRC / "gep").glob("*.py"):
        for name in imports(path):
            top = name.split(".")[0]
            ok = top in allowed or top in sys.stdlib_module_names or name.startswith("emot.gep")
            assert ok, (path, name)


def test_sympy_is_imported_lazily():
    for path in (SRC / "gep").glob("*.py"):
        tree = ast.parse(path.read_text())
        for node in tree.body:
            if isinstance(node, ast.Import | ast.ImportFrom):
                mods = [a.name for a in node.names] if isinstance(node, ast.Import) else [
                    node.module or ""]
                assert not any(m.startswith("sympy") for m in mods), path


def test_sim_never_imports_gep():
    for path in (SRC / "sim").glob("*.py") if (SRC / "sim").exists() else []:
        assert not any(n.startswith("emot.gep") for n in imports(path)), path


def test_no_eval_exec_or_pickle_in_the_package():
    for path in SRC.rglob("*.py"):
        tree = ast.parse(path.read_text())
        for node in ast.walk(tree):
            if isinstance(node, ast.Call) and isinstance(node.func, ast.Name):
                assert node.func.id not in ("eval", "exec"), (path, node.lineno)
        assert "pickle" not in imports(path), path
