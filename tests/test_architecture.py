"""Layering rules of DESIGN.md: gep imports only numpy/numba; sim never imports gep."""

import ast
import sys
from pathlib import Path

from helpers import fresh_python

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
        if path.name == "estimator.py":  # scikit-learn's interface: the one optional extra
            continue
        for name in imports(path):
            top = name.split(".")[0]
            ok = (top in allowed or top in sys.stdlib_module_names or name.startswith("emot.gep")
                  or name in ("emot.errors", "emot._numba_cache", "emot.threads"))
            assert ok, (path, name)


def test_gep_loads_scikit_learn_only_for_the_estimator():
    assert fresh_python("import sys, emot.gep; print('sklearn' in sys.modules)") == "False"
    assert fresh_python("import sys; from emot.gep import GepRegressor; "
                        "print('sklearn' in sys.modules)") == "True"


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


def test_export_reads_run_folders_without_the_runner():
    """The run folder's formats (best.json, log.jsonl) live in export; run writes them."""
    for path in (SRC / "export").glob("*.py"):
        assert not any(n.startswith("emot.run") for n in imports(path)), path


def test_no_eval_exec_or_pickle_in_the_package():
    for path in SRC.rglob("*.py"):
        tree = ast.parse(path.read_text())
        for node in ast.walk(tree):
            if isinstance(node, ast.Call) and isinstance(node.func, ast.Name):
                assert node.func.id not in ("eval", "exec"), (path, node.lineno)
        assert "pickle" not in imports(path), path


def test_importing_the_engine_loads_no_physics():
    """Not only the direct imports: the package root must not pull MuJoCo in either."""
    code = ("import sys, emot.gep, emot.gep.regression, emot.errors; "
            "print(sorted(m for m in sys.modules if m.split('.')[0] in "
            "('mujoco', 'sympy', 'emot') and not m.startswith(('emot.gep', 'emot.errors', "
            "'emot._numba_cache', 'emot.threads'))))")
    out = fresh_python(code)
    assert out == "['emot']", out


def _module_name(path: Path) -> str:
    parts = path.relative_to(SRC.parent).with_suffix("").parts
    return ".".join(parts[:-1] if parts[-1] == "__init__" else parts)


def _top_level_imports(path: Path) -> set[str]:
    """emot modules imported when `path` is imported (function-level imports excluded)."""
    names = set()
    for node in ast.parse(path.read_text()).body:
        if isinstance(node, ast.Import):
            names.update(a.name for a in node.names)
        elif isinstance(node, ast.ImportFrom) and node.module and node.level == 0:
            names.add(node.module)
            names.update(f"{node.module}.{a.name}" for a in node.names)
    return {n for n in names if n.startswith("emot")}


def test_no_import_cycles():
    modules = {_module_name(p): p for p in SRC.rglob("*.py")}
    # a module imports its parent packages first anyway: those edges are no cycle
    graph = {m: {n for n in _top_level_imports(p)
                 if n in modules and n != m and not m.startswith(n + ".")}
             for m, p in modules.items()}
    done: set[str] = set()

    def visit(m: str, stack: list[str]) -> None:
        assert m not in stack, " -> ".join([*stack[stack.index(m):], m])
        if m in done:
            return
        for n in sorted(graph[m]):
            visit(n, [*stack, m])
        done.add(m)

    for m in sorted(graph):
        visit(m, [])


def test_the_engine_commands_start_without_physics():
    """`emot gep ...` and `emot regress` load neither MuJoCo nor the runner (#17: start-up)."""
    code = ("import sys, io, contextlib; from emot import cli\n"
            "with contextlib.redirect_stdout(io.StringIO()):\n"
            "    cli.main(['gep', 'express', 'Q*+-abcd'])\n"
            "print(sorted(m for m in sys.modules if m.startswith(('mujoco', 'emot.run', "
            "'emot.sim', 'emot.tasks'))))")
    out = fresh_python(code)
    assert out == "[]", out
