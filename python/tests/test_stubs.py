"""The type stubs say what the package does: the scenario keywords are the engine's flags,
the report's attributes its keys, every public function is declared."""

import ast
from pathlib import Path

import cempack

STUB = Path(cempack.__file__).with_name("__init__.pyi")


def _classes():
    tree = ast.parse(STUB.read_text())
    return {n.name: n for n in tree.body if isinstance(n, ast.ClassDef)}, tree


def test_stubs_ship_with_the_package():
    assert STUB.exists() and STUB.with_name("py.typed").exists()
    assert STUB.with_name("_native.pyi").exists()


def test_scenario_keywords_are_the_engines_flags():
    classes, _ = _classes()
    init = next(f for f in classes["Scenario"].body
                if isinstance(f, ast.FunctionDef) and f.name == "__init__")
    assert [a.arg for a in init.args.kwonlyargs] == [f[0] for f in cempack.FLAGS]


def test_report_attributes_are_the_report_keys():
    classes, _ = _classes()
    declared = {n.target.id for n in classes["Report"].body if isinstance(n, ast.AnnAssign)}
    full = cempack.Scenario(rigid=True, rigid_punch=True, saturation_union=True,
                            c0_sensitivity=True)
    keys = set(cempack.solve(full, bond_forces="shear").to_dict())
    assert keys - declared == set(), "undeclared report keys"
    assert declared - keys == {"per_sample"}, "declared attributes no report has"


def test_every_public_name_is_declared():
    _, tree = _classes()
    names = set()
    for n in tree.body:
        if isinstance(n, (ast.FunctionDef, ast.ClassDef)):
            names.add(n.name)
        elif isinstance(n, ast.AnnAssign):
            names.add(n.target.id)
    assert set(cempack.__all__) <= names
