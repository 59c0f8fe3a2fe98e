"""Several drawings in one process (the workflow's drawing jobs, one per paper section: a
process costs about 1.5 s of start-up, a drawing a fraction of that):

    python -m figures '[["figure8", "results/figure8.csv", ["results/figure8.png",
        "results/figure8.pdf"], "results/config/figure8.json", []], ...]'

Each entry [script, data, outputs, configuration or null, tables] is drawn as ``python -m
figures.<script> data outputs... [--config configuration] [--table keyword=path ...]`` would
draw it, in order (tables: [keyword, path] pairs); the first that fails ends the run with its
exit status (bad input: 2, one line naming it)."""

import importlib
import json
import sys

from figures.common import run


def entries(text: str) -> list:
    """The drawings of the argument: [script, data, [outputs], configuration or null,
    [[keyword, path], ...]] each."""
    try:
        drawings = json.loads(text)
        for script, data, outputs, config, tables in drawings:
            if not (isinstance(script, str) and script.isidentifier() and isinstance(data, str)
                    and outputs and all(isinstance(o, str) for o in outputs)
                    and (config is None or isinstance(config, str))
                    and all(isinstance(k, str) and isinstance(p, str)
                            for k, p in tables)):  # fmt: skip
                raise ValueError
    except (ValueError, TypeError):
        print("error: DRAWINGS: expected a JSON list of [script, data, [outputs], "
              "configuration or null, [[keyword, path], ...]]", file=sys.stderr)  # fmt: skip
        sys.exit(2)
    return drawings


def main(argv: list[str] | None = None) -> int:
    argv = sys.argv[1:] if argv is None else argv
    if len(argv) != 1:
        print("usage: python -m figures DRAWINGS (a JSON list)", file=sys.stderr)
        return 2
    for script, data, outputs, config, tables in entries(argv[0]):
        try:
            draw = importlib.import_module(f"figures.{script}").draw
        except (ModuleNotFoundError, AttributeError):
            print(f"error: DRAWINGS: no drawing figures/{script}.py", file=sys.stderr)
            return 2
        options = [*(["--config", config] if config else []),
                   *(f"--table={keyword}={path}" for keyword, path in tables)]
        status = run(draw, [data, *outputs, *options])
        if status:
            return status
    return 0


if __name__ == "__main__":
    sys.exit(main())
