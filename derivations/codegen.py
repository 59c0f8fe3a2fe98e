"""Code generation: an `EquationSet` (or a `FunctionSet`) -> the text of a plain NumPy module.

For every residual R (interior, boundary and extra, keys as `EquationSet.residuals`) the module
defines ``<key>_residual(x1, ..., jet, p)`` -> R evaluated node-wise, and
``<key>_jacobian(x1, ..., jet, p)`` -> {jet name: ∂R/∂(jet symbol)} for every jet symbol R
depends on (for a linear equation: its coefficient fields; for the friction terms: what Newton
needs; for extras: the bordered row of an integral constraint). ``jet`` and ``p`` are mappings
from names to arrays or scalars; results are broadcast to the common shape of the coordinates,
the jets and the parameters used.
A `FunctionSet` is a set of closed forms (elastic moduli, the belt equation's solution): each
becomes ``name(args)`` returning its expression(s), so that the solvers evaluate what SymPy
derived without importing SymPy.
Common subexpressions are eliminated with `sympy.cse`; output is deterministic (sorted keys, no
timestamps, numbered CSE names), so the same equation set gives byte-identical text.
"""

from __future__ import annotations

import hashlib
import keyword
from dataclasses import dataclass
from pathlib import Path

import sympy as sp
from sympy.printing.numpy import NumPyPrinter

from derivations import jet as _jet
from derivations.jet import EquationSet, jet_dependencies, jet_symbols, to_jet

CSE_PREFIX = "_t"


@dataclass(frozen=True)
class Function:
    """A closed form ``name(*args) = results`` (one expression, or a tuple of them)."""

    name: str
    args: tuple
    results: tuple
    doc: str


@dataclass(frozen=True)
class FunctionSet:
    """Closed forms generated into ``model/generated/<name>.py``."""

    name: str
    functions: tuple

    def srepr(self) -> str:
        """Canonical text of every function (its hash identifies the generated code)."""
        return "\n".join(
            f"{f.name}({sp.srepr(tuple(f.args))}) = {sp.srepr(tuple(f.results))}; {f.doc!r}"
            for f in self.functions
        )


def input_sha256(eqs: EquationSet) -> str:
    """SHA-256 of `EquationSet.srepr` (written in the header; identifies the input)."""
    return hashlib.sha256(eqs.srepr().encode()).hexdigest()


def codegen_sha256() -> str:
    """SHA-256 of the code generator's sources (codegen.py, jet.py): with `input_sha256` the
    cache key of a generated file."""
    text = b"".join(Path(m.__file__).read_bytes() for m in (_jet,)) + Path(__file__).read_bytes()
    return hashlib.sha256(text).hexdigest()


def _check_names(eqs: EquationSet):
    names = [c.name for c in eqs.coords] + [p.name for p in eqs.params]
    names += [s.name for s in jet_symbols(eqs.coords, eqs.unknowns)]
    for n in names:
        if not n.isidentifier() or keyword.iskeyword(n) or n.startswith(CSE_PREFIX):
            raise ValueError(f"{eqs.name}: symbol name {n!r} cannot be a Python local name")
    if len(set(names)) != len(names):
        raise ValueError(f"{eqs.name}: coordinate, parameter and jet names collide: {names}")


def _function(name, doc, coords, jet_deps, params, exprs, result):
    """Text of one function computing ``exprs`` (list) via CSE; ``result(printed)`` -> the
    return expression from the printed list."""
    printer = NumPyPrinter()
    replacements, reduced = sp.cse(
        exprs, symbols=sp.numbered_symbols(CSE_PREFIX), order="canonical"
    )
    args = ", ".join([c.name for c in coords] + ["jet", "p"])
    lines = [f"def {name}({args}):", f'    """{doc}"""']
    lines += [f'    {s.name} = jet["{s.name}"]' for s in jet_deps]
    lines += [f'    {s.name} = p["{s.name}"]' for s in params]
    shape_of = ", ".join([c.name for c in coords] + [s.name for s in jet_deps + params])
    lines.append(f"    shape = _shape({shape_of})")
    lines += [f"    {s.name} = {printer.doprint(e)}" for s, e in replacements]
    lines.append(f"    return {result([printer.doprint(e) for e in reduced])}")
    return "\n".join(lines)


def _jet_index(name: str, eqs: EquationSet) -> tuple[int, tuple[int, ...]]:
    base, index = _jet.parse_jet_name(name)
    return [u.func.__name__ for u in eqs.unknowns].index(base), index


def _used_params(eqs, exprs):
    free = set().union(*(sp.sympify(e).free_symbols for e in exprs))
    return [p for p in eqs.params if p in free]


def generate_module(eqs: EquationSet, source: str) -> str:
    """The text of the generated module for ``eqs``; ``source`` names the derivation function
    (e.g. ``"derivations.membrane.membrane_equations('derived')"``) for the header."""
    _check_names(eqs)
    jet_all = jet_symbols(eqs.coords, eqs.unknowns)
    residuals = eqs.residuals()
    jets = {k: to_jet(e, eqs.coords, eqs.unknowns) for k, e in residuals.items()}
    deps = {k: list(jet_dependencies(e, eqs.coords, eqs.unknowns)) for k, e in jets.items()}

    header = [
        *_header(eqs.name, source, input_sha256(eqs)),
        f"COORDS = {tuple(c.name for c in eqs.coords)!r}",
        f"UNKNOWNS = {tuple(u.func.__name__ for u in eqs.unknowns)!r}",
        f"PARAMS = {tuple(p.name for p in eqs.params)!r}",
        f"JET = {tuple(s.name for s in jet_all)!r}",
        "# jet symbol -> (position of its unknown in UNKNOWNS, 0-based multi-index of ∂)",
        "JET_INDEX = {",
        *[f"    {s.name!r}: {_jet_index(s.name, eqs)!r}," for s in jet_all],
        "}",
        f"INTERIOR = {eqs.keys('interior')!r}",
        "BOUNDARIES = {",
        *[f"    {b!r}: {eqs.keys(b)!r}," for b in eqs.boundaries],
        "}",
        f"EXTRAS = {tuple(f'extra_{k}' for k in eqs.extras)!r}",
        "# jet symbols each residual depends on (the keys of its Jacobian)",
        "DEPENDS = {",
        *[f"    {k!r}: {tuple(s.name for s in deps[k])!r}," for k in residuals],
        "}",
        "",
        "",
        "def _shape(*arrays):",
        "    return numpy.broadcast(*arrays).shape",
        "",
        "",
        "def _full(value, shape):",
        "    return numpy.array(numpy.broadcast_to(value, shape), dtype=float)",
    ]
    blocks = ["\n".join(header)]
    for key, expr in jets.items():
        params = _used_params(eqs, [expr])
        text = sp.sstr(expr)
        if len(text) > 200:
            text = text[:200] + " ..."
        blocks.append(
            _function(
                f"{key}_residual",
                f"{key}: {text}",
                eqs.coords,
                deps[key],
                params,
                [expr],
                lambda printed: f"_full({printed[0]}, shape)",
            )
        )
        partials = [sp.diff(expr, s) for s in deps[key]]
        names = [s.name for s in deps[key]]
        blocks.append(
            _function(
                f"{key}_jacobian",
                f"∂({key})/∂(jet symbol) for {', '.join(names) or 'no jet symbol'}.",
                eqs.coords,
                deps[key],
                _used_params(eqs, partials),
                partials,
                lambda printed, names=names: "{\n"
                + "".join(
                    f'        "{n}": _full({e}, shape),\n'
                    for n, e in zip(names, printed, strict=True)
                )
                + "    }",
            )
        )
    if "functools." in "".join(blocks[1:]):  # the printer writes Min/Max with reduce
        blocks[0] = blocks[0].replace("import numpy", "import functools\n\nimport numpy", 1)
    return "\n\n\n".join(blocks) + "\n"


def _header(name: str, source: str, input_hash: str) -> list[str]:
    return [
        f'"""Generated by derivations.codegen from {source} -- do not edit.',
        "",
        f"Regenerate with `python -m derivations.generate {name}`.",
        f"SHA-256 of the input's srepr(): {input_hash}",
        '"""',
        "",
        "import numpy",
        "",
        f"NAME = {name!r}",
        f"SOURCE = {source!r}",
        f"INPUT_SHA256 = {input_hash!r}",
        f"CODEGEN_SHA256 = {codegen_sha256()!r}",
    ]


def generate_functions(fs: FunctionSet, source: str) -> str:
    """The text of the generated module of closed forms ``fs`` (see module docstring)."""
    printer = NumPyPrinter()
    blocks = ["\n".join(_header(fs.name, source, input_sha256(fs)))]
    for f in fs.functions:
        replacements, reduced = sp.cse(
            list(f.results), symbols=sp.numbered_symbols(CSE_PREFIX), order="canonical"
        )
        lines = [f"def {f.name}({', '.join(a.name for a in f.args)}):", f'    """{f.doc}"""']
        lines += [f"    {s.name} = {printer.doprint(e)}" for s, e in replacements]
        out = [printer.doprint(e) for e in reduced]
        lines.append(f"    return {out[0] if len(out) == 1 else '(' + ', '.join(out) + ')'}")
        blocks.append("\n".join(lines))
    return "\n\n\n".join(blocks) + "\n"
