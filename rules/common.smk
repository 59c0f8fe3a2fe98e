# Helpers shared by every rules file.


def section_json(*keys):
    """The named config sections as one JSON string, to be used as a rule's params."""
    return json.dumps({k: config[k] for k in keys}, sort_keys=True)


def package_code(package):
    """Every Python source file of a project package, for rules that import all of it."""
    return sorted(
        f"{package}/{path}.py" for path in glob_wildcards(f"{package}/{{path}}.py").path
    )
