"""The configuration, checked once at the door: config/schema.yaml (JSON Schema: types, ranges,
required keys, allowed values, no unknown key), the same schema Snakemake validates at parse
time; then what a schema cannot say: every number finite. Cross-field rules (a₀ < a, c < r₀,
τ_max > τ₀, halving grid sequences) are checked where the models read them, each a
`ParameterError` naming the key, the value and the rule."""

from __future__ import annotations

import json
import math
from functools import cache
from importlib.resources import files
from pathlib import Path

import jsonschema
import yaml

from model.core.errors import ParameterError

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
    with open(shipped(SCHEMA)) as f:
        schema = yaml.safe_load(f)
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
    return config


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
    JSON ``text``; neither: the configuration the package ships (`shipped`: in the
    repository, config/config.yaml)."""
    if path is None and text is None:
        path = shipped(CONFIG)
    try:
        if text is not None:
            config = json.loads(text)
        else:
            with open(path) as f:  # JSON as JSON: YAML 1.1 reads "1e-11" as text
                config = json.load(f) if str(path).endswith(".json") else yaml.safe_load(f)
    except FileNotFoundError:
        raise ParameterError(f"configuration file {path} does not exist") from None
    except (OSError, UnicodeDecodeError) as err:
        raise ParameterError(f"configuration file {path} cannot be read "
                             f"({type(err).__name__})") from None  # fmt: skip
    except (yaml.YAMLError, json.JSONDecodeError) as err:
        first = str(err).splitlines()[0]
        raise ParameterError(f"configuration {path or 'text'} is not valid YAML/JSON: {first}") \
            from None  # fmt: skip
    return validate(config)


def entry(config: dict, dotted: str):
    """``config[a][b]...`` for ``dotted`` = "a.b...", or ParameterError naming what is missing."""
    value = config
    for i, key in enumerate(dotted.split(".")):
        if not isinstance(value, dict) or key not in value:
            where = ".".join(dotted.split(".")[:i]) or "the configuration"
            raise ParameterError(f"{where} lacks {key!r} ({dotted} is needed)")
        value = value[key]
    return value
