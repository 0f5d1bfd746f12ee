"""A dataclass field's doc, read from the attribute docstring under its declaration, as plain text.

The docstrings are the ones the API reference renders (:class:`~sioux_marl.agents.maa2c_args.Args`),
so a command line that takes its help from here (``sioux-marl train``) says what the docs say.
"""

from __future__ import annotations

import ast
import inspect
import re
import textwrap

_SHORT_ROLE = re.compile(r":\w+:`~(?:\w+\.)*(\w+)`")  # :class:`~a.b.C` reads C
_ROLE = re.compile(r":\w+:`([^`]+)`")  # :func:`a.b` reads a.b


def field_docs(cls: type) -> dict[str, str]:
    """``{field: doc}`` for each field declared in the body of the dataclass ``cls`` with a string
    literal right below it, as plain text (reST roles and literals unmarked, on one line)."""
    body = ast.parse(textwrap.dedent(inspect.getsource(cls))).body[0].body
    docs = {}
    for node, below in zip(body, body[1:]):
        if (
            isinstance(node, ast.AnnAssign)
            and isinstance(node.target, ast.Name)
            and isinstance(below, ast.Expr)
            and isinstance(below.value, ast.Constant)
            and isinstance(below.value.value, str)
        ):
            docs[node.target.id] = plain_text(below.value.value)
    return docs


def plain_text(doc: str) -> str:
    """``doc`` without reST markup, its whitespace runs as single spaces."""
    doc = _ROLE.sub(r"\1", _SHORT_ROLE.sub(r"\1", doc)).replace("``", "")
    return " ".join(doc.split())
