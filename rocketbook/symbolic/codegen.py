"""From verified SymPy expressions to checked-in NumPy code.

A deriving chapter collects the expressions it has proved and ends with::

    codegen.module("water_jet", source="book/01-water-jet.ipynb", doc="...")
        .add("exhaust_velocity", v_expr, args=(P, P_A, rho), eq="(2-1)", doc="...")
        .emit()

``emit()`` renders deterministic source (functions sorted by name, keyword-only parameters,
common subexpressions eliminated, SymPy's NumPy printer, no timestamps or versions) and, by
default, only *checks* it against the checked-in ``rocketbook/generated/<name>.py``: if they
differ it raises :class:`DriftError` with a unified diff.  So executing a chapter (nbval, the book build) is the
drift check.  With the environment variable ``ROCKETBOOK_CODEGEN=write`` (what ``make codegen``
sets) it writes the file instead.

Derived expressions travel between chapters the same way.  ``emit()`` also writes (or checks)
``rocketbook/generated/<name>_sympy.py``: every expression of the module, those behind its
NumPy functions and those kept with :meth:`Module.keep` (results a later chapter builds on but
that need no NumPy code), as ``sympy.srepr`` text.  A later chapter calls
``codegen.load("water_jet")["exhaust_velocity"]`` and gets the very expression chapter 1
proved, never a retyped one.  ``emit()`` refuses an expression that does not survive the round
trip through that text unchanged (a ``Dummy`` symbol, say).

The same functions are written as an ES module, ``rocketbook/generated/<name>.js``, for the
live book: one export per function, of the same name, taking one object of named fields
(``exhaust_velocity({P, P_A, rho})``), printed by SymPy's JavaScript printer from the same
expressions and checked for drift the same way.

Following pydy, :meth:`Module.add` refuses an expression with a free symbol that is not one of
its arguments, and :meth:`Module.verify` evaluates the generated functions against an
independent evaluation of the same expressions (mpmath, 30 digits) at sample points.

This module must import nothing from the rest of the package except through SymPy, so that a
broken generated module can never stop its own regeneration.
"""
from __future__ import annotations

import difflib
import importlib.util
import keyword
import os
import re
import textwrap
from dataclasses import dataclass, field
from pathlib import Path

import sympy as sp
from sympy.codegen import cfunctions
from sympy.printing.jscode import JavascriptCodePrinter
from sympy.printing.numpy import NumPyPrinter

GENERATED_DIR = Path(__file__).resolve().parent.parent / "generated"
MODE_VARIABLE = "ROCKETBOOK_CODEGEN"
# JavaScript's Math has these; SymPy's printer does not know them all by name
_JS_FUNCTIONS = {name: f"Math.{name}" for name in (
    "expm1", "log1p", "sinh", "cosh", "tanh", "asinh", "acosh", "atanh", "cbrt", "hypot")}


class DriftError(AssertionError):
    """The checked-in generated module differs from what the chapter derives now."""


class FreeSymbolError(ValueError):
    """An expression depends on a symbol that is not among the function's arguments."""


def identifier(symbol: sp.Symbol) -> str:
    """The Python argument name used for a SymPy symbol (``rho_*`` -> ``rho_star``)."""
    name = symbol.name.replace("*", "_star").replace("'", "_prime")
    name = re.sub(r"\W", "_", name)
    name = re.sub(r"__+", "_", name).strip("_") or "arg"
    if name[0].isdigit() or keyword.iskeyword(name):
        name = "_" + name
    return name


@dataclass(frozen=True)
class Function:
    name: str
    expr: sp.Expr
    args: tuple
    eq: str | None
    doc: str
    lhs: str | None

    def _parts(self):
        """The argument names, and the expression in them with its common subexpressions
        taken out: (names, temps, body), shared by the NumPy and the JavaScript code."""
        names = [identifier(a) for a in self.args]
        plain = dict(zip(self.args, (sp.Symbol(n) for n in names)))
        temps, (body,) = sp.cse(self.expr.xreplace(plain),
                                symbols=sp.numbered_symbols("_c"), optimizations=None)
        return names, temps, body

    def _summary(self) -> str:
        return self.doc.strip() or self.name.replace("_", " ").capitalize() + "."

    def render(self) -> str:
        names, temps, body = self._parts()
        printer = NumPyPrinter({"fully_qualified_modules": True, "allow_unknown_functions": False})
        # keyword-only: a call names every argument, so two of them cannot be swapped
        lines = [f"def {self.name}({', '.join(['*'] + names) if names else ''}):"]
        doc = [self._summary()]
        if self.eq:
            doc += ["", f"Paper eq. {self.eq}."]
        lhs = self.lhs or rf"\operatorname{{{self.name}}}"
        doc += ["", ".. math::", "", "    " + f"{lhs} = {sp.latex(self.expr)}"]
        doc += ["", "Arguments (SI units, keyword-only): " + ", ".join(names) + "."]
        text = "\n".join(("    " + d).rstrip() for d in doc)
        if '"""' in text or text.endswith("\\"):
            raise ValueError(f"{self.name}: docstring cannot be rendered safely")
        lines.append('    r"""' + text.lstrip() + '\n    """')
        for sym, value in temps:
            lines.append(f"    {sym} = {printer.doprint(value)}")
        lines.append(f"    return {printer.doprint(body)}")
        return "\n".join(lines) + "\n"

    def render_js(self) -> str:
        """The same function as an ES module export: one object of named fields, each
        checked to be a number (a misspelt or missing field would otherwise be NaN)."""
        names, temps, body = self._parts()
        printer = JavascriptCodePrinter({"user_functions": _JS_FUNCTIONS,
                                         "allow_unknown_functions": False})
        doc = self._summary().split()
        if self.eq:
            doc += ["Paper", f"eq. {self.eq}."]
        text = " ".join(doc)
        if "*/" in text:
            raise ValueError(f"{self.name}: comment cannot be rendered safely")
        lines = ["/**"] + [" * " + ln for ln in textwrap.wrap(text, 86)]
        lines += [" * Fields (SI units): " + ", ".join(names) + ".", " */"]
        fields = ", ".join(names)
        lines.append(f"export function {self.name}(args) {{")
        lines.append(f"  need({self.name!r}, args, {names!r});".replace("'", '"'))
        lines.append(f"  const {{{fields}}} = args;")
        for sym, value in temps:
            lines.append(f"  const {sym} = {printer.doprint(value)};")
        lines.append(f"  return {printer.doprint(body)};")
        lines.append("}")
        return "\n".join(lines) + "\n"


@dataclass(frozen=True)
class Kept:
    """A verified expression stored for later chapters without NumPy code."""

    name: str
    expr: sp.Expr
    eq: str | None
    doc: str


@dataclass
class Module:
    """A generated module under construction; see the module docstring."""

    name: str
    source: str
    doc: str = ""
    functions: dict = field(default_factory=dict)
    kept: dict = field(default_factory=dict)

    def add(self, name, expr, args, eq=None, doc="", lhs=None):
        """Add function ``name(*, <args>)`` returning ``expr``: keyword-only parameters named
        by :func:`identifier`, in the order of ``args``.

        ``eq`` is the paper's equation number, e.g. ``"(2-1′)"``; ``lhs`` the LaTeX of the
        quantity the function returns (for its docstring).  Refuses free symbols that are not
        arguments, duplicate arguments and names that are not identifiers.
        """
        if not name.isidentifier() or keyword.iskeyword(name) or name.startswith("_"):
            raise ValueError(f"function name {name!r} is not a public Python identifier")
        if name in self.functions:
            raise ValueError(f"function {name!r} added twice to module {self.name!r}")
        expr = sp.sympify(expr)
        args = tuple(args)
        if not all(isinstance(a, sp.Symbol) for a in args):
            raise TypeError(f"{name}: every argument must be a SymPy Symbol, got {args!r}")
        idents = [identifier(a) for a in args]
        if len(set(idents)) != len(idents):
            raise ValueError(f"{name}: duplicate arguments {idents}")
        missing = expr.free_symbols - set(args)
        if missing:
            names = ", ".join(sorted(str(s) for s in missing))
            raise FreeSymbolError(
                f"{name}: expression has free symbols not among its arguments: {names}")
        if expr.atoms(sp.Derivative, sp.Integral) or any(
                isinstance(f, sp.core.function.AppliedUndef) for f in expr.atoms(sp.Function)):
            raise ValueError(f"{name}: unevaluated derivative, integral or undefined function")
        self._check_storable(name, expr)
        self.functions[name] = Function(name, expr, args, eq, doc, lhs)
        return self

    def keep(self, name, expr, eq=None, doc=""):
        """Store ``expr`` for later chapters (``load``) without generating NumPy code for it.

        For results that later chapters build on symbolically: an equation (``sympy.Eq``), a
        rate written with an open exit state, an intermediate of a derivation.  Names share
        one namespace with the functions of :meth:`add`.
        """
        if not name.isidentifier() or keyword.iskeyword(name) or name.startswith("_"):
            raise ValueError(f"expression name {name!r} is not a public Python identifier")
        if name in self.functions or name in self.kept:
            raise ValueError(f"{name!r} added twice to module {self.name!r}")
        expr = sp.sympify(expr)
        self._check_storable(name, expr)
        self.kept[name] = Kept(name, expr, eq, doc)
        return self

    @staticmethod
    def _check_storable(name, expr):
        if expr.atoms(sp.Dummy):
            raise ValueError(f"{name}: a Dummy symbol cannot be stored reproducibly")
        back = _parse(sp.srepr(expr))
        if back != expr:
            raise ValueError(f"{name}: the expression does not survive sympy.srepr unchanged")

    def expressions(self) -> dict:
        """Every stored expression, functions' and kept ones: name -> (expr, eq, doc)."""
        out = {n: (f.expr, f.eq, f.doc) for n, f in self.functions.items()}
        out.update({n: (k.expr, k.eq, k.doc) for n, k in self.kept.items()})
        return dict(sorted(out.items()))

    @property
    def path(self) -> Path:
        return GENERATED_DIR / f"{self.name}.py"

    @property
    def sympy_path(self) -> Path:
        return GENERATED_DIR / f"{self.name}_sympy.py"

    @property
    def js_path(self) -> Path:
        return GENERATED_DIR / f"{self.name}.js"

    def render_js(self) -> str:
        """The source of ``<name>.js``: every function of the NumPy module as an ES module
        export of the same name, for the live book (deterministic, like :meth:`render`)."""
        head = [
            f"// Generated from {self.source} by `make codegen`. Do not edit.",
            "/**",
            *(" * " + ln for ln in textwrap.wrap(self.doc.strip() or self.name, 86)),
            " *",
            f" * The JavaScript twin of rocketbook/generated/{self.name}.py: every function",
            f" * was derived and verified in {self.source}; change the chapter and run",
            " * `make codegen`, never this file.  Each function takes one object of named",
            " * fields, the Python function's keyword arguments.",
            " */",
            "",
            "function need(name, args, fields) {",
            "  for (const field of fields) {",
            '    if (typeof args[field] !== "number") {',
            "      throw new TypeError(`${name}: field ${field} must be a number, got ` +",
            "                          `${args[field]}`);",
            "    }",
            "  }",
            "}",
        ]
        body = ["\n" + self.functions[n].render_js() for n in sorted(self.functions)]
        return "\n".join(head) + "\n" + "".join(body)

    def render_sympy(self) -> str:
        """The source of ``<name>_sympy.py``: the stored expressions as srepr text."""
        lines = [
            f"# Generated from {self.source} by `make codegen`. Do not edit.",
            f'"""SymPy expressions derived and verified in {self.source}.',
            "",
            f'Load them with ``rocketbook.symbolic.codegen.load("{self.name}")``; each entry is the',
            '``sympy.srepr`` text of one expression, with its equation number and description."""',
            "",
            "EXPRESSIONS = {",
        ]
        for name, (expr, eq, doc) in self.expressions().items():
            text = sp.srepr(expr)
            pieces = textwrap.wrap(text, 88, break_long_words=True, break_on_hyphens=False,
                                   drop_whitespace=False)
            lines.append(f"    {name!r}: (")
            lines += [f"        {piece!r}" for piece in pieces]
            lines.append("    ),")
        lines.append("}")
        lines.append("")
        lines.append("EQUATIONS = {")
        for name, (expr, eq, doc) in self.expressions().items():
            lines.append(f"    {name!r}: {eq!r},")
        lines.append("}")
        lines.append("")
        lines.append("DESCRIPTIONS = {")
        for name, (expr, eq, doc) in self.expressions().items():
            lines.append(f"    {name!r}: {' '.join(doc.split())!r},")
        lines.append("}")
        return "\n".join(lines) + "\n"

    def render(self) -> str:
        """The module's full source text (deterministic)."""
        names = sorted(self.functions)
        head = [
            f"# Generated from {self.source} by `make codegen`. Do not edit.",
            f'"""{(self.doc.strip() or self.name)}',
            "",
            f"Every function here was derived and verified in {self.source}; change the",
            'chapter and run `make codegen`, never this file."""',
            "import numpy",
            "",
            "__all__ = [" + ", ".join(repr(n) for n in names) + "]",
        ]
        body = ["\n\n" + self.functions[n].render() for n in names]
        return "\n".join(head) + "\n" + "".join(body)

    def emit(self, mode: str | None = None) -> Path:
        """Check (default) or write (``ROCKETBOOK_CODEGEN=write``) the generated files: the
        NumPy module, its ``_sympy`` table of expressions and its JavaScript twin (an ES
        module, ``<name>.js``).  Returns the NumPy module's path."""
        mode = mode or os.environ.get(MODE_VARIABLE, "check")
        if mode not in ("check", "write"):
            raise ValueError(f"{MODE_VARIABLE} must be 'check' or 'write', not {mode!r}")
        for path, new in ((self.path, self.render()), (self.sympy_path, self.render_sympy()),
                          (self.js_path, self.render_js())):
            old = path.read_text(encoding="utf-8") if path.exists() else None
            if mode == "write":
                if old != new:
                    path.parent.mkdir(parents=True, exist_ok=True)
                    path.write_text(new, encoding="utf-8")
                continue
            if old is None:
                raise DriftError(f"{path} does not exist; run `make codegen`")
            if old != new:
                diff = "".join(difflib.unified_diff(
                    old.splitlines(keepends=True), new.splitlines(keepends=True),
                    fromfile=f"{path.name} (checked in)", tofile=f"{path.name} (derived)"))
                raise DriftError(f"{path} is stale (derived by {self.source}); "
                                 f"run `make codegen`.\n{diff}")
        return self.path

    def load(self):
        """Import the generated file from disk (fresh, not from ``sys.modules``)."""
        spec = importlib.util.spec_from_file_location(f"_rocketbook_check_{self.name}", self.path)
        mod = importlib.util.module_from_spec(spec)
        spec.loader.exec_module(mod)
        return mod

    def verify(self, samples: dict, rtol: float = 1e-10) -> int:
        """Evaluate every generated function against mpmath at the sample points.

        ``samples`` maps each argument symbol to a sequence of values (all the same length).
        Returns the number of comparisons made; raises AssertionError on a mismatch.
        """
        import mpmath
        import numpy as np

        mod = self.load()
        lengths = {len(vals) for vals in samples.values()}
        if len(lengths) != 1:
            raise ValueError("all sample sequences must have the same length")
        count = 0
        for name in sorted(self.functions):
            fn = self.functions[name]
            lacking = [a for a in fn.args if a not in samples]
            if lacking:
                raise ValueError(f"{name}: no samples for {lacking}")
            cols = [np.asarray(samples[a], dtype=float) for a in fn.args]
            kwargs = {identifier(a): col for a, col in zip(fn.args, cols)}
            got = np.broadcast_to(getattr(mod, name)(**kwargs), cols[0].shape)
            ref_fn = sp.lambdify(fn.args, fn.expr, modules="mpmath")
            with mpmath.workdps(30):
                ref = np.array([_real_or_nan(ref_fn(*map(mpmath.mpf, map(float, p))))
                                for p in zip(*cols)])
            ok = np.isclose(got, ref, rtol=rtol, atol=0) | (got == ref) | (
                np.isnan(got) & np.isnan(ref))
            if not ok.all():
                i = int(np.argmin(ok))
                raise AssertionError(f"{self.name}.{name}: generated {got[i]!r} != "
                                     f"reference {ref[i]!r} at {dict(zip(map(str, fn.args), [c[i] for c in cols]))}")
            count += len(ref)
        return count


def _real_or_nan(value) -> float:
    """A real mpmath result as float; NaN where the exact value is complex (as NumPy gives)."""
    import mpmath

    value = mpmath.mpmathify(value)
    if isinstance(value, mpmath.mpc) and value.imag != 0:
        return float("nan")
    return float(mpmath.re(value))


_NAMESPACE = None


def _parse(text: str):
    """The expression whose ``sympy.srepr`` is ``text``."""
    global _NAMESPACE
    if _NAMESPACE is None:
        ns = {k: getattr(sp, k) for k in dir(sp) if not k.startswith("_")}
        ns.update({k: getattr(cfunctions, k) for k in ("expm1", "log1p", "exp2", "log2",
                                                        "fma", "log10", "Sqrt", "Cbrt",
                                                        "hypot")})
        _NAMESPACE = ns
    return eval(text, {"__builtins__": {}}, dict(_NAMESPACE))   # generated, checked-in text


class Expressions(dict):
    """The expressions of one generated module, by name (see :func:`load`)."""

    def __init__(self, name, items, equations, descriptions):
        super().__init__(items)
        self.name, self.equations, self.descriptions = name, equations, descriptions

    def __missing__(self, key):
        raise KeyError(f"{self.name} stores no expression {key!r}; it has: "
                       + ", ".join(sorted(self)))


def load(name: str) -> Expressions:
    """The SymPy expressions a deriving chapter stored in ``generated/<name>_sympy.py``.

    Read from disk each time (never from ``sys.modules``), so a chapter executed after
    ``make codegen`` rewrote the file sees the new expressions.  Symbols come back with their
    assumptions, so they are the very symbols of ``rocketbook.symbolic.symbols``.
    """
    if not name.isidentifier():
        raise ValueError(f"module name {name!r} is not an identifier")
    path = GENERATED_DIR / f"{name}_sympy.py"
    if not path.exists():
        raise FileNotFoundError(f"{path} does not exist: the chapter deriving {name!r} has not "
                                "been run with `make codegen`")
    spec = importlib.util.spec_from_file_location(f"_rocketbook_sympy_{name}", path)
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    items = {key: _parse(text) for key, text in mod.EXPRESSIONS.items()}
    return Expressions(name, items, dict(mod.EQUATIONS), dict(mod.DESCRIPTIONS))


def module(name: str, source: str, doc: str = "") -> Module:
    """Start a generated module ``rocketbook/generated/<name>.py`` derived in ``source``."""
    if not name.isidentifier():
        raise ValueError(f"module name {name!r} is not an identifier")
    return Module(name=name, source=source, doc=doc)
