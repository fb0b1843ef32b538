"""MkDocs hook: drop the Sphinx role of a cross-reference in a rendered docstring.

The packages' numpydoc docstrings write references the Sphinx way (":func:`analytic.sphere`");
mkdocstrings renders the role as text before the code span. This keeps the code span only.
"""

import re

_ROLE = re.compile(r":(?:func|class|mod|data|meth|attr|obj):(?=<code>)")


def on_page_content(html, page, config, files):
    return _ROLE.sub("", html)
