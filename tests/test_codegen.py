"""rocketbook.symbolic.codegen: deterministic output, drift detection, free-symbol refusal, verify."""
import importlib
import json
import os
import re
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
import sympy as sp

from rocketbook.symbolic import codegen
from rocketbook.symbolic.symbols import P, P_A, rho, x, x0, gamma, S

REPO = Path(__file__).resolve().parent.parent


def demo(expr=None):
    m = codegen.module("demo_jet", source="book/99-demo.ipynb", doc="Demo module.")
    m.add("exhaust_velocity", sp.sqrt(2 * (P - P_A) / rho) if expr is None else expr,
          args=(P, P_A, rho), eq="(2-1)", lhs="v", doc="Jet speed.")
    m.add("air_pressure", P * (x0 / x)**gamma, args=(P, x0, x, gamma), eq="(2-3)")
    return m


@pytest.fixture
def gendir(tmp_path, monkeypatch):
    monkeypatch.setattr(codegen, "GENERATED_DIR", tmp_path)
    return tmp_path


def test_header_names_source_and_forbids_editing():
    src = demo().render()
    assert src.splitlines()[0] == "# Generated from book/99-demo.ipynb by `make codegen`. Do not edit."
    assert "Paper eq. (2-1)." in src and r"v = " in src


def test_render_is_deterministic_and_sorted():
    a, b = demo().render(), demo().render()
    assert a == b
    names = re.findall(r"^def (\w+)\(", a, flags=re.M)
    assert names == sorted(names) == ["air_pressure", "exhaust_velocity"]


def test_render_does_not_depend_on_hash_seed():
    code = ("import sys; sys.path.insert(0, %r)\n"
            "import sympy as sp\n"
            "from rocketbook.symbolic import codegen\n"
            "from rocketbook.symbolic.symbols import P, P_A, rho, x, x0, gamma\n"
            "e = sp.sqrt(2*(P - P_A)/rho) + (x0/x)**gamma*sp.sqrt(2*(P - P_A)/rho)\n"
            "m = codegen.module('m', source='s').add('f', e, args=(P, P_A, rho, x, x0, gamma))\n"
            "print(m.render())\n") % str(REPO)
    outs = {subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True,
                           env={**os.environ, "PYTHONHASHSEED": seed}).stdout
            for seed in ("1", "2", "3")}
    assert len(outs) == 1


def test_signatures_are_keyword_only():
    src = demo().render()
    assert "def exhaust_velocity(*, P, P_A, rho):" in src
    assert "def air_pressure(*, P, x_0, x, gamma):" in src
    ns = {}
    exec(src, ns)
    assert np.isclose(ns["exhaust_velocity"](rho=1000.0, P_A=1e5, P=2e5), np.sqrt(200.0))
    with pytest.raises(TypeError):
        ns["exhaust_velocity"](2e5, 1e5, 1000.0)       # positional: refused
    assert "def c():" in codegen.module("m", source="s").add("c", sp.Integer(3), args=()).render()


def test_every_generated_function_is_keyword_only():
    import inspect
    gen = REPO / "rocketbook" / "generated"
    names = sorted(p.stem for p in gen.glob("*.py")
                   if p.name != "__init__.py" and not p.stem.endswith("_sympy"))
    assert names
    for name in names:
        mod = importlib.import_module(f"rocketbook.generated.{name}")
        for fname in mod.__all__:
            kinds = {p.kind for p in inspect.signature(getattr(mod, fname)).parameters.values()}
            assert kinds <= {inspect.Parameter.KEYWORD_ONLY}, (name, fname, kinds)


def test_cse_names_cannot_clash_with_arguments():
    e = sp.sqrt(x0 * x + 1) + x0 * x
    src = codegen.module("m", source="s").add("f", e, args=(x, x0)).render()
    assert "_c0 = " in src
    ns = {}
    exec(src, ns)
    assert np.isclose(ns["f"](x=2.0, x_0=3.0), np.sqrt(7.0) + 6.0)


def test_refuses_free_symbols_that_are_not_arguments():
    m = codegen.module("m", source="s")
    with pytest.raises(codegen.FreeSymbolError, match=r"free symbols not among its arguments: x"):
        m.add("f", P * x, args=(P,))


def test_refuses_bad_names_and_duplicates():
    m = codegen.module("m", source="s").add("f", P, args=(P,))
    with pytest.raises(ValueError, match="added twice"):
        m.add("f", P, args=(P,))
    with pytest.raises(ValueError, match="identifier"):
        m.add("not a name", P, args=(P,))
    with pytest.raises(ValueError, match="duplicate"):
        m.add("g", P, args=(P, P))
    with pytest.raises(ValueError, match="undefined function"):
        m.add("h", sp.Function("F")(P), args=(P,))


def test_check_mode_detects_drift_with_a_diff(gendir):
    demo().emit(mode="write")
    demo().emit(mode="check")                        # unchanged: passes
    changed = demo(expr=sp.sqrt(3 * (P - P_A) / rho))
    with pytest.raises(codegen.DriftError) as err:
        changed.emit(mode="check")
    text = str(err.value)
    assert "make codegen" in text and "\n-" in text and "\n+" in text
    assert "(checked in)" in text and "(derived)" in text


def test_check_mode_is_the_default_and_write_mode_writes(gendir, monkeypatch):
    monkeypatch.delenv(codegen.MODE_VARIABLE, raising=False)
    with pytest.raises(codegen.DriftError, match="does not exist"):
        demo().emit()
    monkeypatch.setenv(codegen.MODE_VARIABLE, "write")
    path = demo().emit()
    assert path.read_text() == demo().render()
    monkeypatch.setenv(codegen.MODE_VARIABLE, "bogus")
    with pytest.raises(ValueError, match="check' or 'write"):
        demo().emit()


def test_verify_catches_a_wrong_generated_file(gendir):
    m = demo()
    m.emit(mode="write")
    samples = {P: [2e5, 3e5], P_A: [1e5, 0.0], rho: [1000.0, 900.0], x: [0.2, 0.1],
               x0: [0.1, 0.05], gamma: [1.4, 1.3]}
    assert m.verify(samples) == 4
    m.path.write_text(m.render().replace("2*P - 2*P_A", "2*P - 2.001*P_A"))
    with pytest.raises(AssertionError, match="exhaust_velocity"):
        m.verify(samples)


def test_generated_functions_broadcast():
    from rocketbook.generated import water_jet
    v = water_jet.exhaust_velocity(P=np.array([[2e5], [3e5], [4e5]]), P_A=np.array([1e5, 0.5e5]),
                                   rho=1000.0)
    assert v.shape == (3, 2)
    assert np.isclose(v[0, 0], np.sqrt(200.0))


def test_every_generated_module_names_an_existing_deriving_notebook():
    gen = REPO / "rocketbook" / "generated"
    modules = sorted(p for p in gen.glob("*.py") if p.name != "__init__.py")
    assert modules, "no generated modules"
    for path in modules:
        first = path.read_text().splitlines()[0]
        m = re.fullmatch(r"# Generated from (book/[\w.-]+\.ipynb) by `make codegen`\. Do not edit\.", first)
        assert m, f"{path.name}: bad header {first!r}"
        notebook = REPO / m.group(1)
        assert notebook.exists(), f"{path.name} names a missing notebook {m.group(1)}"
        cells = json.loads(notebook.read_text())["cells"]
        source = "\n".join("".join(c["source"]) for c in cells if c["cell_type"] == "code")
        name = path.stem.removesuffix("_sympy")
        assert f'codegen.module("{name}"' in source, f"{notebook.name} does not emit {name}"
        importlib.import_module(f"rocketbook.generated.{path.stem}")
        assert (gen / f"{name}.py").exists() and (gen / f"{name}_sympy.py").exists(), name


def test_sympy_tables_round_trip_and_refuse_what_cannot(gendir):
    m = demo().keep("jet_squared", sp.Eq(sp.Symbol("v2"), 2 * (P - P_A) / rho), eq="(2-1)",
                    doc="v squared")
    m.emit(mode="write")
    loaded = codegen.load("demo_jet")
    assert set(loaded) == {"air_pressure", "exhaust_velocity", "jet_squared"}
    assert loaded["exhaust_velocity"] == m.functions["exhaust_velocity"].expr
    assert loaded["jet_squared"] == m.kept["jet_squared"].expr
    # the symbols come back with their assumptions: the very symbols of rocketbook.symbolic.symbols
    assert loaded["air_pressure"].free_symbols == {P, x0, x, gamma}
    assert loaded.equations["jet_squared"] == "(2-1)"
    with pytest.raises(KeyError, match="stores no expression 'nope'.*air_pressure"):
        loaded["nope"]
    with pytest.raises(ValueError, match="Dummy"):
        codegen.module("m", source="s").keep("bad", sp.Dummy("d") + P)
    with pytest.raises(ValueError, match="twice"):
        demo().keep("exhaust_velocity", P)
    with pytest.raises(FileNotFoundError, match="make codegen"):
        codegen.load("no_such_module")


def test_sympy_table_drift_is_detected(gendir):
    demo().emit(mode="write")
    changed = demo().keep("extra", P * 2)          # the NumPy module is unchanged
    with pytest.raises(codegen.DriftError, match="demo_jet_sympy.py is stale"):
        changed.emit(mode="check")


def test_rounding_safe_functions_are_printed_with_numpy(gendir):
    from sympy.codegen.cfunctions import expm1, log1p
    m = codegen.module("m1", source="s").add("f", expm1(log1p(x) * gamma), args=(x, gamma))
    src = m.render()
    assert "numpy.expm1(" in src and "numpy.log1p(" in src
    ns = {}
    exec(src, ns)
    assert ns["f"](x=1e-20, gamma=1.4) == pytest.approx(1.4e-20, rel=1e-15)   # no cancellation
    m.emit(mode="write")
    assert codegen.load("m1")["f"] == expm1(log1p(x) * gamma)


GENERATED = ("water_jet", "water_flight", "compressible_bernoulli", "gas_jet", "gas_flight")


@pytest.mark.parametrize("name", GENERATED)
def test_generated_code_agrees_with_the_stored_expressions(name):
    """The NumPy functions and the SymPy table come from one emit(); evaluate each stored
    expression independently (mpmath, 30 digits) and the NumPy function at random points."""
    import mpmath
    mod = importlib.import_module(f"rocketbook.generated.{name}")
    exprs = codegen.load(name)
    rng = np.random.default_rng(7)
    checked = 0
    for fname in mod.__all__:
        fn = getattr(mod, fname)
        expr = exprs[fname]
        params = list(__import__("inspect").signature(fn).parameters)
        symbols = sorted(expr.free_symbols, key=lambda s: codegen.identifier(s))
        by_name = {codegen.identifier(s): s for s in symbols}
        assert set(by_name) <= set(params), (fname, params, by_name)
        for _ in range(5):
            vals = {p: float(rng.uniform(0.5, 2.0)) for p in params}
            if "gamma" in vals:
                vals["gamma"] = float(rng.uniform(1.1, 1.6))
            with np.errstate(invalid="ignore"):         # a sqrt of a negative: NaN, checked
                got = float(fn(**vals))
            ref_fn = sp.lambdify([by_name[k] for k in by_name], expr, modules="mpmath")
            with mpmath.workdps(30):
                ref = ref_fn(*(mpmath.mpf(vals[k]) for k in by_name))
            if isinstance(ref, mpmath.mpc):
                assert np.isnan(got) or abs(ref.imag) < 1e-25, fname
                continue
            assert got == pytest.approx(float(ref), rel=1e-12, abs=1e-300), (fname, vals)
            checked += 1
    assert checked > 0


def test_symtools_equal_proves_and_refutes():
    from rocketbook.symbolic.symtools import equal
    from rocketbook.symbolic.symbols import gamma as g
    k = 2 / (g + 1)
    assert equal(k**(1 / (g - 1)) * k, k**(g / (g - 1)))          # powers SymPy won't combine alone
    assert equal(sp.sqrt(P / rho) * sp.sqrt(rho), sp.sqrt(P))
    assert not equal(k**(1 / (g - 1)), k**(g * (g - 1)))           # the paper's (6-3) typo
    assert not equal(sp.sqrt(2 * (P - P_A) / rho), sp.sqrt((P - P_A) / rho))


# --- the JavaScript twin (the live book) ---------------------------------------------------

def test_javascript_twin_names_its_source_and_takes_named_fields():
    src = demo().render_js()
    assert src.splitlines()[0] == ("// Generated from book/99-demo.ipynb by `make codegen`. "
                                   "Do not edit.")
    assert re.findall(r"^export function (\w+)\(args\)", src, flags=re.M) == [
        "air_pressure", "exhaust_velocity"]
    assert "const {P, P_A, rho} = args;" in src
    assert 'need("exhaust_velocity", args, ["P", "P_A", "rho"]);' in src
    assert "Paper eq. (2-1)." in src


def test_javascript_twin_drift_is_detected(gendir):
    demo().emit(mode="write")
    assert (gendir / "demo_jet.js").read_text() == demo().render_js()
    js = gendir / "demo_jet.js"
    js.write_text(js.read_text().replace("Math.sqrt", "Math.cbrt"))   # a hand edit
    with pytest.raises(codegen.DriftError, match="demo_jet.js is stale"):
        demo().emit(mode="check")


def test_every_generated_module_has_its_javascript_twin():
    gen = REPO / "rocketbook" / "generated"
    py = {p.stem for p in gen.glob("*.py")
          if p.stem != "__init__" and not p.stem.endswith("_sympy")}
    assert py and {p.stem for p in gen.glob("*.js")} == py
    for name in sorted(py):
        mod = importlib.import_module(f"rocketbook.generated.{name}")
        js = (gen / f"{name}.js").read_text(encoding="utf-8")
        assert re.findall(r"^export function (\w+)\(", js, flags=re.M) == sorted(mod.__all__)
