# Helpers shared by every rules file.


def section_json(*keys):
    """The named config sections as one JSON string, to be used as a rule's params."""
    return json.dumps({k: config[k] for k in keys}, sort_keys=True)


def package_code(package):
    """Every Python source file of a project package, for rules that import all of it."""
    return sorted(
        f"{package}/{path}.py" for path in glob_wildcards(f"{package}/{{path}}.py").path
    )


def subsection_json(section, keys, values=None):
    """Only the named keys of a config section (of ``values``, default the config's own), as
    one JSON string: the params of a rule that reads part of a section, so that a change to
    another figure's entries does not rerun it."""
    source = config[section] if values is None else values
    return json.dumps({section: {k: source[k] for k in keys if k in source}}, sort_keys=True)
