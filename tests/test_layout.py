"""The layout's one-way rules, read from the source: the installed package never imports
the test tree."""
import ast
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
#: The folders that install as the ``gptrace`` package (pyproject.toml).
PACKAGE = ("gptrace", "integrators", "materials", "scenes", "validation")


def imported_modules(path: Path) -> set[str]:
    """The absolute module names that ``path`` imports."""
    names = set()
    for node in ast.walk(ast.parse(path.read_text(), str(path))):
        if isinstance(node, ast.Import):
            names |= {a.name for a in node.names}
        elif isinstance(node, ast.ImportFrom) and node.level == 0 and node.module:
            names.add(node.module)
    return names


def test_package_never_imports_the_tests():
    offenders = sorted(f"{p.relative_to(ROOT)} imports {m}"
                       for folder in PACKAGE for p in (ROOT / folder).rglob("*.py")
                       for m in imported_modules(p) if m == "tests" or m.startswith("tests."))
    assert not offenders, offenders


def test_test_modules_share_helpers_not_each_other():
    """What tests share lives in helper modules (``adapters``, ``agreement``,
    ``materials/pairs``, ...), so a test module never imports another test module."""
    offenders = []
    for p in (ROOT / "tests").rglob("test_*.py"):
        for node in ast.walk(ast.parse(p.read_text(), str(p))):
            if isinstance(node, ast.ImportFrom) and node.module and \
                    node.module.split(".")[-1].startswith("test_"):
                offenders.append(f"{p.relative_to(ROOT)} imports {node.module}")
    assert not offenders, offenders
