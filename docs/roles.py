"""The site's own MyST role: ``{printed}`0.195``` marks a value quoted as the paper prints it
(not computed here), shown as an abbreviation whose title says so. The check of typed numbers
(tests/test_prose_numbers.py) leaves a value so marked alone; every other number in prose is
read from results/."""

from docutils import nodes

TITLE = "as printed in the paper"


def printed(name, rawtext, text, lineno, inliner, options=None, content=None):
    node = nodes.abbreviation(rawtext, text, explanation=TITLE, classes=["printed"])
    return [node], []


def setup(app):
    app.add_role("printed", printed)
    return {"parallel_read_safe": True, "parallel_write_safe": True}
