"""The type stub ``squeal/_squeal.pyi`` describes the compiled module: the same functions,
classes, members and constants, and the same parameter names in the same order."""

import ast
import inspect
from pathlib import Path

import pytest

from squeal import _squeal

STUB = Path(_squeal.__file__).with_name("_squeal.pyi")
if not STUB.is_file():  # an installed wheel may ship the stub beside the package sources
    STUB = Path(__file__).resolve().parents[1] / "python" / "squeal" / "_squeal.pyi"


def _stub():
    tree = ast.parse(STUB.read_text())
    funcs, classes, consts = {}, {}, set()
    for node in tree.body:
        if isinstance(node, ast.FunctionDef):
            funcs[node.name] = node
        elif isinstance(node, ast.ClassDef):
            classes[node.name] = {n.name: n for n in node.body if isinstance(n, ast.FunctionDef)}
        elif isinstance(node, ast.AnnAssign) and isinstance(node.target, ast.Name) and not node.target.id.startswith("__"):
            consts.add(node.target.id)
    return funcs, classes, consts


def _params(node: ast.FunctionDef) -> list[str]:
    a = node.args
    names = [x.arg for x in (*a.posonlyargs, *a.args, *a.kwonlyargs)]
    return [n for n in names if n not in ("self", "cls")]


def _native_params(obj) -> list[str] | None:
    try:
        sig = inspect.signature(obj)
    except (TypeError, ValueError):
        return None
    return [p for p in sig.parameters if p not in ("self", "cls", "$self", "$cls")]


def _public(module) -> set[str]:
    return {n for n in dir(module) if not n.startswith("__")}


def test_stub_and_module_have_the_same_names():
    funcs, classes, consts = _stub()
    stubbed = set(funcs) | set(classes) | consts
    assert _public(_squeal) == stubbed, (
        f"in the module only: {sorted(_public(_squeal) - stubbed)}; in the stub only: {sorted(stubbed - _public(_squeal))}")


def test_function_signatures_match():
    funcs, _, _ = _stub()
    for name, node in funcs.items():
        native = _native_params(getattr(_squeal, name))
        assert native is not None, f"{name}: no signature in the compiled module"
        assert native == _params(node), name


@pytest.mark.parametrize("cls", sorted(_stub()[1]))
def test_class_members_and_signatures_match(cls):
    members = _stub()[1][cls]
    native = getattr(_squeal, cls)
    own = {n for n in vars(native) if not n.startswith("__")}
    stubbed = {n for n in members if not n.startswith("__")}
    assert own == stubbed, f"{cls}: module only {sorted(own - stubbed)}, stub only {sorted(stubbed - own)}"
    for name, node in members.items():
        if name == "__init__":
            params = _native_params(native)
        elif any(isinstance(d, ast.Name) and d.id == "property" for d in node.decorator_list):
            continue
        else:
            params = _native_params(getattr(native, name))
        assert params is not None, f"{cls}.{name}: no signature in the compiled module"
        assert params == _params(node), f"{cls}.{name}"
