"""The configuration, checked once at the door: config/schema.yaml (JSON Schema: types, ranges,
required keys, allowed values, no unknown key), the same schema Snakemake validates at parse
time; then what a schema cannot say: every number finite, every path template one the code
fills (``foundation.fields_dir``: ``{figure}`` only). Cross-field rules (a₀ < a, c < r₀,
τ_max > τ₀, halving grid sequences) are checked where the models read them, each a
`ParameterError` naming the key, the value and the rule.

One reading of a configuration file (`read`), for ``python -m model`` and the workflow alike
(the Snakefile reads its configuration through `workflow_config`): JSON as JSON, YAML as YAML
1.2 (its core schema: ``1e-11`` is a number, ``yes`` and ``1:03`` are text), and a plain value
that YAML 1.1 would read otherwise (``1:03`` as 63, ``yes``/``no``/``on``/``off`` as booleans,
``0777`` as octal, ``1_000``, a date) is refused, naming its line, rather than read either way
in silence. A key given twice in one mapping, nesting deeper than `MAX_DEPTH` and more than
`MAX_ITEMS` values (anchors and aliases, which config/config.yaml uses, expanded) are refused
too."""

from __future__ import annotations

import json
import math
import re
import string
from collections.abc import Hashable
from functools import cache
from importlib.resources import files
from pathlib import Path

import jsonschema
import yaml

from model.core.errors import ParameterError
from model.core.inputs import read_input

# The project's files the package ships (model/resources/, links to the repository's files,
# which setuptools packages as copies): found where the package is installed.
CONFIG = "config/config.yaml"
SCHEMA = "config/schema.yaml"
SHIPPED = (CONFIG, SCHEMA, "data/table1_raw.csv")


def shipped(name: str) -> Path:
    """The installed package's copy of the repository file ``name`` (one of `SHIPPED`)."""
    if name not in SHIPPED:
        raise ValueError(f"the package ships {', '.join(SHIPPED)}, not {name}")
    return Path(str(files("model").joinpath("resources", name)))


def data_file(path: str | Path) -> Path:
    """The data file a configuration names (e.g. ``experiment.raw_data``): ``path`` (relative
    to the working directory) if it exists or the package does not ship it, else the
    package's copy (`shipped`), so the configuration the package ships works anywhere."""
    if not Path(path).exists() and Path(path).as_posix() in SHIPPED:
        return shipped(Path(path).as_posix())
    return Path(path)


@cache
def _validator() -> jsonschema.protocols.Validator:
    with open(shipped(SCHEMA)) as f:  # the project's own file: libyaml's loader where built
        schema = yaml.load(f, Loader=getattr(yaml, "CSafeLoader", yaml.SafeLoader))
    cls = jsonschema.validators.validator_for(schema)
    cls.check_schema(schema)
    return cls(schema)


def _where(path) -> str:
    return ".".join(str(p) for p in path) or "the configuration"


def validate(config) -> dict:
    """``config`` if it meets the schema and holds finite numbers only, else ParameterError
    with one line naming the key and the problem."""
    if not isinstance(config, dict):
        raise ParameterError(f"the configuration must be a mapping, not {type(config).__name__}")
    error = jsonschema.exceptions.best_match(_validator().iter_errors(config))
    if error is not None:
        raise ParameterError(f"{_where(error.absolute_path)}: {error.message}")
    check_finite(config)
    check_templates(config)
    return config


TEMPLATES = {"foundation.fields_dir": {"figure": "figure8"}}  # path template -> its fields


def check_templates(config: dict) -> None:
    """ParameterError naming a path template of `TEMPLATES` that holds another field than its
    own (``x/{0}``, ``x/{name}``), an attribute, index, conversion or format spec of its own
    (``{figure.__class__}``, ``{figure!r:>9}``) or an unmatched brace."""
    for dotted, fields in TEMPLATES.items():
        section, _, key = dotted.partition(".")
        value = config.get(section, {}).get(key) if isinstance(config.get(section), dict) \
            else None  # fmt: skip
        if not isinstance(value, str):
            continue
        try:  # parsed, never formatted: {figure.__class__} or {figure:>99999999} refused
            parts = list(string.Formatter().parse(value))
            if any(name is not None and (name not in fields or spec or conversion)
                   for _, name, spec, conversion in parts):
                raise ValueError
        except ValueError:
            names = ", ".join(f"{{{f}}}" for f in fields)
            raise ParameterError(f"{dotted} = {value!r}: a path template holds {names} only "
                                 "(write a brace as {{ or }})") from None


def check_finite(value, path=()):
    """ParameterError naming the first non-finite number in ``value`` (nested dicts, lists)."""
    if isinstance(value, dict):
        for k, v in value.items():
            check_finite(v, [*path, k])
    elif isinstance(value, list):
        for i, v in enumerate(value):
            check_finite(v, [*path, i])
    elif isinstance(value, float) and not math.isfinite(value):
        raise ParameterError(f"{_where(path)} = {value}: must be a finite number")


def load(path: str | Path | None = None, text: str | None = None) -> dict:
    """The validated configuration from a YAML file ``path``, a JSON file (``.json``), or the
    JSON ``text`` (`read`); neither: the configuration the package ships (`shipped`: in the
    repository, config/config.yaml)."""
    if path is None and text is None:
        path = shipped(CONFIG)
    return validate(read(path, text))


MAX_DEPTH = 32  # nesting of a configuration (config/config.yaml: 8)


def read(path: str | Path | None = None, text: str | None = None):
    """The configuration in the file ``path`` (JSON if it ends in ``.json``, else YAML 1.2:
    module docstring) or the JSON ``text``, not yet validated; ParameterError naming the file
    (and the line) otherwise."""
    where = "text" if text is not None else str(path)
    if text is None:
        try:
            text = read_input(path).decode("utf-8")
        except FileNotFoundError:
            raise ParameterError(f"configuration file {path} does not exist") from None
        except (OSError, UnicodeDecodeError) as err:
            why = getattr(err, "strerror", None) or type(err).__name__
            raise ParameterError(f"configuration file {path} cannot be read ({why})") from None
    is_json = path is None or str(path).endswith(".json")
    try:
        config = parse_json(text) if is_json else parse_yaml(text)
    except (yaml.YAMLError, json.JSONDecodeError) as err:
        first = str(err).splitlines()[0]
        raise ParameterError(f"configuration {where} is not valid {'JSON' if is_json else 'YAML'}"
                             f": {first}") from None  # fmt: skip
    except _Refused as err:
        raise ParameterError(f"configuration {where}, {err}") from None
    return config


class _Refused(Exception):
    """A form the configuration reader refuses; the message starts with where it is."""


def _pairs(pairs):
    """A JSON object from its (key, value) pairs; a key given twice is refused."""
    out = {}
    for key, value in pairs:
        if key in out:
            raise _Refused(f"key {key!r} is given twice in one object")
        out[key] = value
    return out


def parse_json(text: str):
    """The JSON ``text``; a repeated key or nesting deeper than `MAX_DEPTH` refused."""
    try:
        value = json.loads(text, object_pairs_hook=_pairs)
    except RecursionError:
        raise _Refused(f"nested deeper than {MAX_DEPTH} levels") from None
    if depth(value) > MAX_DEPTH:
        raise _Refused(f"nested deeper than {MAX_DEPTH} levels")
    return value


MAX_ITEMS = 10**6  # values in a configuration, aliases expanded (config/config.yaml: ~2000)


def depth(value) -> int:
    """The nesting depth of ``value`` (dicts and lists), counted without recursion; _Refused
    past `MAX_ITEMS` values (aliases of aliases grow exponentially)."""
    deepest, todo, items = 0, [(value, 1)], 0
    while todo:
        item, level = todo.pop()
        items += 1
        if items > MAX_ITEMS:
            raise _Refused(f"more than {MAX_ITEMS} values (aliases expanded)")
        if isinstance(item, dict | list):
            deepest = max(deepest, level)
            todo.extend((v, level + 1) for v in (item.values() if isinstance(item, dict)
                                                 else item))  # fmt: skip
    return deepest


_YAML11 = yaml.SafeLoader("")  # how YAML 1.1 (PyYAML's safe loader) resolves a plain scalar
FLOAT_12 = re.compile(r"[-+]?(?:\.[0-9]+|[0-9]+(?:\.[0-9]*)?)(?:[eE][-+]?[0-9]+)?"
                      r"|[-+]?\.(?:inf|Inf|INF)|\.(?:nan|NaN|NAN)")  # fmt: skip
INT_12 = re.compile(r"[-+]?[0-9]+|0o[0-7]+|0x[0-9a-fA-F]+")


class _Loader(yaml.SafeLoader):
    """PyYAML's safe loader reading YAML 1.2's core schema (module docstring)."""

    yaml_implicit_resolvers: dict = {}

    def compose_node(self, parent, index):
        self._depth = getattr(self, "_depth", 0) + 1
        try:
            if self._depth > MAX_DEPTH:
                mark = self.peek_event().start_mark
                raise _Refused(f"line {mark.line + 1}: nested deeper than {MAX_DEPTH} levels")
            return super().compose_node(parent, index)
        finally:
            self._depth -= 1

    def compose_scalar_node(self, anchor):
        event = self.peek_event()
        node = super().compose_scalar_node(anchor)
        if event.implicit[0] and event.tag is None:  # a plain scalar: resolved, not tagged
            old = _YAML11.resolve(yaml.ScalarNode, event.value, (True, False))
            if old != "tag:yaml.org,2002:str":
                as_11 = _YAML11.yaml_constructors[old](_YAML11, node)
                as_12 = self.yaml_constructors[node.tag](self, node)
                if type(as_11) is not type(as_12) or as_11 != as_12:
                    raise _Refused(f"line {event.start_mark.line + 1}: {event.value!r} is "
                                   f"{as_11!r} in YAML 1.1 but {as_12!r} in YAML 1.2: quote it "
                                   "if it is text, or write the value both read alike (true, "
                                   "63, 511)")  # fmt: skip
        return node

    def construct_mapping(self, node, deep=False):
        seen = {}
        for key_node, _ in node.value:
            key = self.construct_object(key_node, deep=True)
            line = key_node.start_mark.line + 1
            if isinstance(key, Hashable) and key in seen:
                raise _Refused(f"line {line}: key {key!r} is given twice in one mapping (first "
                               f"on line {seen[key]})")  # fmt: skip
            seen[key] = line
        return super().construct_mapping(node, deep)

    def construct_yaml_int(self, node):
        text = self.construct_scalar(node)
        return int(text, 0) if text[:2] in ("0o", "0x") else int(text, 10)


_Loader.add_constructor("tag:yaml.org,2002:int", _Loader.construct_yaml_int)
for _tag, _pattern, _first in (
        ("tag:yaml.org,2002:null", r"~|null|Null|NULL|", ["~", "n", "N", ""]),
        ("tag:yaml.org,2002:bool", r"true|True|TRUE|false|False|FALSE", list("tTfF")),
        ("tag:yaml.org,2002:int", INT_12.pattern, list("-+0123456789")),
        ("tag:yaml.org,2002:float", FLOAT_12.pattern, list("-+.0123456789"))):
    _Loader.add_implicit_resolver(_tag, re.compile(rf"^(?:{_pattern})$"), _first)
_Loader.add_implicit_resolver("tag:yaml.org,2002:merge", re.compile(r"^(?:<<)$"), ["<"])


def parse_yaml(text: str):
    """The YAML ``text`` read as YAML 1.2 (`_Loader`); nesting (aliases expanded) deeper than
    `MAX_DEPTH`, or more than `MAX_ITEMS` values, refused."""
    value = yaml.load(text, Loader=_Loader)  # noqa: S506 (a safe loader)
    if depth(value) > MAX_DEPTH:
        raise _Refused(f"nested deeper than {MAX_DEPTH} levels")
    return value


def entry(config: dict, dotted: str):
    """``config[a][b]...`` for ``dotted`` = "a.b...", or ParameterError naming what is missing."""
    value = config
    for i, key in enumerate(dotted.split(".")):
        if not isinstance(value, dict) or key not in value:
            where = ".".join(dotted.split(".")[:i]) or "the configuration"
            raise ParameterError(f"{where} lacks {key!r} ({dotted} is needed)")
        value = value[key]
    return value


def merge(base: dict, entries) -> dict:
    """``base`` with ``entries`` set on top, mapping into mapping (Snakemake's ``--config
    KEY=VALUE``: a value replaces, a mapping merges)."""
    out = dict(base)
    for key, value in dict(entries).items():
        if isinstance(value, dict) and isinstance(out.get(key), dict):
            out[key] = merge(out[key], value)
        else:
            out[key] = value
    return out


def workflow_config(configfiles, entries, default: str | Path) -> dict:
    """The workflow's configuration, read as ``python -m model run --config FILE`` reads FILE:
    the one ``--configfile`` (``configfiles``), else ``default``, whole and alone (`read`: a
    partial file is refused by the schema, naming what it lacks, never completed from
    another), with Snakemake's ``--config KEY=VALUE`` ``entries`` set on top (`merge`);
    validated, every section of the schema present. ParameterError for more than one
    ``--configfile``."""
    files = [str(f) for f in configfiles]
    if len(files) > 1:
        raise ParameterError(f"--configfile {' '.join(files)}: give one configuration file (it "
                             "is read whole, not merged)")  # fmt: skip
    path = files[0] if files else default
    config = read(path)
    if not isinstance(config, dict):
        raise ParameterError(f"configuration file {path}: not a mapping")
    config = validate(merge(config, entries))
    missing = [k for k in _validator().schema["properties"] if k not in config]
    if missing:
        raise ParameterError(f"configuration file {path} lacks the section(s) "
                             f"{', '.join(missing)}: the workflow reads every section, and a "
                             "--configfile is read whole (not merged into config/config.yaml)")
    return config
