"""The package's seams (issue 18; ARCHITECTURE.md): the folders are the layers; no import
cycle, lazy imports included; no module reaches into another's private names; every module
is an attribute (``rb.models.whole``); and the reader's API as a student meets it in a
cell."""
from __future__ import annotations

import ast
import dataclasses
import re
from pathlib import Path

import numpy as np
import pytest

import rocketbook as rb
from conftest import REPO_ROOT

PACKAGE = REPO_ROOT / "rocketbook"


def _modules() -> dict[str, Path]:
    out = {}
    for f in PACKAGE.rglob("*.py"):
        parts = f.with_suffix("").relative_to(REPO_ROOT).parts
        out[".".join(parts[:-1] if parts[-1] == "__init__" else parts)] = f
    return out


def _imports(name: str, path: Path, modules) -> tuple[set, list]:
    """The rocketbook modules ``name`` imports anywhere in its text (a function's lazy
    import too), and the private names it takes from them."""
    package = name if path.name == "__init__.py" else name.rsplit(".", 1)[0]
    edges, private = set(), []
    for node in ast.walk(ast.parse(path.read_text(encoding="utf-8"))):
        if isinstance(node, ast.ImportFrom):
            if node.level:
                base = package.split(".")[:len(package.split(".")) - node.level + 1]
                target = ".".join(base + ([node.module] if node.module else []))
            else:
                target = node.module or ""
            for alias in node.names:
                if f"{target}.{alias.name}" in modules:
                    edges.add(f"{target}.{alias.name}")
                elif target in modules:
                    edges.add(target)
                    if alias.name.startswith("_") and not alias.name.startswith("__"):
                        private.append(f"{name} imports {target}.{alias.name}")
        elif isinstance(node, ast.Import):
            edges |= {a.name for a in node.names if a.name in modules}
    edges.discard(name)
    return edges, private


def _graph():
    modules = _modules()
    graph, private = {}, []
    for name, path in modules.items():
        graph[name], found = _imports(name, path, modules)
        private += found
    return graph, private


def _cycles(graph) -> list[list[str]]:
    found, state = [], {}

    def visit(node, stack):
        state[node] = "open"
        stack.append(node)
        for nxt in sorted(graph.get(node, ())):
            if state.get(nxt) == "open":
                found.append(stack[stack.index(nxt):] + [nxt])
            elif nxt not in state:
                visit(nxt, stack)
        stack.pop()
        state[node] = "done"

    for node in sorted(graph):
        if node not in state:
            visit(node, [])
    return found


def test_the_cycle_finder_finds_a_cycle():
    assert _cycles({"a": {"b"}, "b": {"c"}, "c": {"a"}}) == [["a", "b", "c", "a"]]
    assert _cycles({"a": {"b"}, "b": set()}) == []


def test_no_import_cycle_lazy_imports_included():
    graph, _ = _graph()
    assert "rocketbook.models.whole" in graph["rocketbook.models.water_rocket"]   # the finder sees edges
    assert not _cycles(graph), _cycles(graph)


def _layers() -> dict[str, int]:
    """ARCHITECTURE.md's layer table: a folder (``models/``) or a top-level module
    (``paper``) -> its layer number."""
    text = (REPO_ROOT / "ARCHITECTURE.md").read_text(encoding="utf-8")
    out = {}
    for number, places in re.findall(r"^\| (\d+) [^|]+\| ([^|]+) \|", text, re.M):
        for name in re.findall(r"`(\w+)/?`", places):
            out[f"rocketbook.{name}"] = int(number)
    return out


def test_every_module_is_in_a_folder_of_its_layer():
    """The tree is the architecture: outside the layer folders only the constants."""
    layers = _layers()
    top = sorted(p.stem for p in PACKAGE.glob("*.py") if p.stem != "__init__")
    assert top and all(layers[f"rocketbook.{name}"] == 0 for name in top), top
    folders = sorted(p.name for p in PACKAGE.iterdir() if (p / "__init__.py").is_file())
    assert set(folders) == {m.split(".")[1] for m in layers} - set(top), folders


def test_every_import_goes_to_its_own_layer_or_an_earlier_one():
    layers = _layers()
    graph, _ = _graph()
    assert len(set(layers.values())) >= 8, layers

    def layer(module):
        if module == "rocketbook":
            return layers["rocketbook.models"]          # __init__ re-exports the models
        return layers.get(".".join(module.split(".")[:2]))

    unplaced = sorted(m for m in graph if layer(m) is None)
    assert not unplaced, f"modules in no layer of ARCHITECTURE.md: {unplaced}"
    upward = [f"{m} (layer {layer(m)}) imports {e} (layer {layer(e)})"
              for m, edges in sorted(graph.items()) for e in sorted(edges)
              if layer(e) > layer(m)]
    assert not upward, upward


def test_whole_builds_on_water_never_the_reverse():
    graph, _ = _graph()
    whole = [m for m in graph if m.startswith("rocketbook.models.whole")]
    assert len(whole) >= 7, whole
    assert any("rocketbook.models.water" in graph[m] for m in whole)
    assert not any(m.startswith("rocketbook.models.whole")
                   for m in graph["rocketbook.models.water"])


def test_the_whole_flights_modules_import_only_the_ones_before_them():
    """models/whole/ in the order of its package docstring: each module imports only the
    modules listed above it (the phases know nothing of the solver that runs them)."""
    doc = rb.models.whole.__doc__
    order = re.findall(r"^- ``(\w+)``", doc, re.M)
    assert order[:2] == ["options", "state"] and order[-1] == "sampling", order
    graph, _ = _graph()
    for i, name in enumerate(order):
        inside = {e.rsplit(".", 1)[1] for e in graph[f"rocketbook.models.whole.{name}"]
                  if e.startswith("rocketbook.models.whole.")}
        assert inside <= set(order[:i]), (name, inside - set(order[:i]))
    found = {m.rsplit(".", 1)[1] for m in graph if m.startswith("rocketbook.models.whole.")}
    assert found == set(order), found


def test_no_module_imports_another_modules_private_names():
    _, private = _graph()
    assert not private, private


def test_every_submodule_is_an_attribute_of_the_package():
    """``rb.models.whole``, ``rb.reference.ivp``: reachable without importing them first."""
    import importlib
    names = sorted(name for name in _modules() if name != "rocketbook"
                   and not name.endswith("__main__"))
    assert "rocketbook.models.whole" in names and "rocketbook.generated.drag" in names
    for name in names:
        obj = rb
        for part in name.split(".")[1:]:
            assert part in dir(obj), name
            obj = getattr(obj, part)
        assert obj is importlib.import_module(name), name
    assert rb.sweep.__module__ == "rocketbook.models.sweep"
    assert rb.ConvergenceError is rb.numerics.integrate.ConvergenceError
    assert rb.bottle_geometry is rb.models.water.bottle_geometry
    with pytest.raises(AttributeError, match="no_such_module"):
        rb.no_such_module
    with pytest.raises(AttributeError, match="no_such_module"):
        rb.models.no_such_module


@pytest.mark.parametrize("model", [rb.WaterRocket, rb.GasRocket])
def test_help_documents_every_field_with_its_unit(model):
    doc = model.__doc__
    for f in dataclasses.fields(model):
        entry = re.search(rf"``{re.escape(f.name)}``[^\n]*", doc)
        assert entry, f"{model.__name__}.{f.name} is not in help({model.__name__})"
        if f.type in ("float", "float | None"):
            # a unit in brackets on the field's line, or on the line that continues it
            text = doc[entry.start():entry.start() + 240]
            assert re.search(r"\[[^\]]+\]", text), f"{f.name} has no unit in its entry"
    assert "absolute" in doc        # p0 is absolute, not what the gauge reads


@pytest.mark.parametrize("model,flag", [(rb.WaterRocket, "air_pulse"),
                                        (rb.WaterRocket, "air_mass"),
                                        (rb.GasRocket, "pressure_thrust")])
@pytest.mark.parametrize("value", ["yes", None, 1, 0.5, [True]])
def test_a_flag_refuses_what_is_not_a_boolean(model, flag, value):
    with pytest.raises(ValueError, match=rf"^{flag} must be True or False"):
        model(**{flag: value})


@pytest.mark.parametrize("model", [rb.WaterRocket, rb.GasRocket])
def test_a_flag_in_a_sweep_is_a_boolean_or_0_and_1(model):
    flag = {rb.WaterRocket: "air_mass", rb.GasRocket: "consistent_energy"}[model]
    on = rb.sweep(model(), **{flag: [False, True]})
    assert on[0] != on[1]
    np.testing.assert_array_equal(rb.sweep(model(), **{flag: [0.0, 1.0]}), on)
    with pytest.raises(ValueError, match=flag):
        rb.sweep(model(), **{flag: [0.0, 2.0]})


@pytest.mark.parametrize("rocket", [rb.WaterRocket(), rb.GasRocket(),
                                    rb.WaterRocket(drag_coefficient=0.5)],
                         ids=["water", "gas", "whole"])
def test_fly_and_sweep_take_the_same_tolerance_for_every_model(rocket):
    loose = rocket.fly(tolerance=1e-5)
    assert loose.error_estimate <= 1e-5
    swept = rb.sweep(rocket, p0=[rocket.p0], tolerance=1e-5, quantity="error_estimate")
    assert swept[0] <= 1e-5
    for bad in (0.0, 1.0, "tight"):
        with pytest.raises(ValueError, match="tolerance must be in"):
            rocket.fly(tolerance=bad)
        with pytest.raises(ValueError, match="tolerance must be in"):
            rb.sweep(rocket, p0=[rocket.p0], tolerance=bad)


@pytest.mark.parametrize("rocket", [rb.WaterRocket(), rb.GasRocket(),
                                    rb.WaterRocket(drag_coefficient=0.5, launch_angle=60,
                                                   rail_length=1.0)],
                         ids=["water", "gas", "whole"])
def test_a_flight_prints_as_a_short_summary(rocket):
    flight = rocket.fly()
    text = repr(flight)
    assert len(text.splitlines()) < 15 and "array(" not in text, text
    assert f"height {flight.apex.height:.4g} m" in text
    assert type(rocket).__name__ in text and "error" in text
    times = [float(t) for t in re.findall(r"t = ([-\d.e+]+) s", text)]
    assert times == sorted(times) and len(times) >= 3


def test_a_rocket_from_what_a_student_measures():
    r = rb.WaterRocket.from_measurements(gauge_pressure=3.0e5, water_ml=600, bottle_ml=2000,
                                         bottle_diameter=0.105, throat_diameter=0.021,
                                         p_atm=0.95e5, dry_mass=0.15)
    assert r.p0 == pytest.approx(3.95e5) and r.p_atm == 0.95e5
    assert r.fill == pytest.approx(0.3) and r.dry_mass == 0.15
    assert r.bottle_area * r.length == pytest.approx(2e-3)
    assert r.nozzle_area == pytest.approx(np.pi * 0.021**2 / 4)
    for bad in (dict(water_ml=2500), dict(gauge_pressure=-1.0), dict(bottle_ml=0)):
        kw = dict(gauge_pressure=3.0e5, water_ml=600, bottle_ml=2000, bottle_diameter=0.105,
                  throat_diameter=0.021) | bad
        with pytest.raises(ValueError, match=next(iter(bad))):
            rb.WaterRocket.from_measurements(**kw)


def test_the_models_defaults_are_the_papers_case():
    from rocketbook import paper
    assert {k: getattr(rb.WaterRocket(), k) for k in paper.WATER} == paper.WATER
    assert {k: getattr(rb.GasRocket(), k) for k in paper.GAS} == paper.GAS
