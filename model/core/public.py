"""The public names of a model package (`model.membrane`, `model.foundation`,
`model.experiment`), each defined in one of its modules and imported when first used: so that
importing one module of a package (the belt equation, say) does not import the rest (the 2-D
solver), and a workflow job imports only the code it lists (rules/code.py)."""

from __future__ import annotations

import importlib


def lazy_names(package: str, homes: dict[str, str]):
    """(``__getattr__``, ``__dir__``) for the package ``package`` whose public name ``n`` is
    defined in its module ``homes[n]``."""

    def getattr_(name: str):
        if name not in homes:
            raise AttributeError(f"module {package!r} has no attribute {name!r}")
        return getattr(importlib.import_module(f"{package}.{homes[name]}"), name)

    def dir_() -> list[str]:
        return sorted({*vars(importlib.import_module(package)), *homes})

    return getattr_, dir_
