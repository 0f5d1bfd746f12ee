"""A Griffe extension: the package's reStructuredText-flavoured docstrings as Markdown.

The docstrings are written for ``help()`` and Sphinx habits (``:class:`~a.B``` roles, ``Usage::``
literal blocks, definition lists, one simple table), while mkdocstrings renders Markdown. Rather
than rewrite every docstring, this converts them when the docs are built:

* ``:role:`~a.b.C``` -> an optional cross-reference (a link when ``a.b.C`` is on a page, plain
  code otherwise, so a reference to an object the site does not render never fails the build);
* ``text::`` -> ``text:`` (the indented block after it is already a Markdown code block);
* a line followed directly by indented lines (a reST definition list) -> a Markdown definition
  list (the ``def_list`` extension in ``mkdocs.yml``);
* ``**`` outside code (always an exponent here, ``sigma**d``) -> escaped, not bold;
* a reST simple table (``====  ====`` rules) -> a Markdown table.

mkdocs.yml loads it with ``extensions: [docs/hooks/rst_docstrings.py:RstDocstrings]``.
"""

from __future__ import annotations

import re
from typing import Any

from griffe import Extension, Object

ROLE = re.compile(r":(?:py:)?(?:class|mod|func|meth|data|attr|exc|obj|const):`(~?)([\w.]+)(?:\(\))?`")
CODE_SPAN = re.compile(r"(``.+?``|`[^`]+`)")
RULE = re.compile(r"^\s*=+(?: +=+)+\s*$")
LIST_ITEM = re.compile(r"^\s*(?:[*-]|\d+\.)\s")
# A line of a definition's body that starts a new entry (``seed=0: ...``, ``mode: ...``,
# ``v1 (0.2.0): ...``): its own paragraph, so an argument list does not run together.
ENTRY = re.compile(r"^[a-z_][a-z0-9_]*(?: \([^)]*\))?[=:]")


def _exists(loader, path: str) -> bool:
    try:
        loader.modules_collection[path]
    except (KeyError, ValueError, AttributeError):
        return False
    return True


def _resolve(target: str, obj: Object, loader) -> str:
    """The full path a role's target names, searched as Sphinx does: from the object's scope up."""
    name = target.lstrip(".")
    scope = obj if obj.is_module or obj.is_class else obj.parent
    while scope is not None:
        candidate = f"{scope.path}.{name}"
        if _exists(loader, candidate):
            return candidate
        scope = scope.parent
    return name


def _link(match: re.Match, obj: Object, loader) -> str:
    short, target = match.group(1), match.group(2)
    path = _resolve(target, obj, loader)
    title = target.lstrip(".").rsplit(".", 1)[-1] if short else target.lstrip(".")
    return f'<autoref identifier="{path}" optional><code>{title}</code></autoref>'


def _inline(line: str, obj: Object, loader) -> str:
    """Roles to links and ``**`` escaped, outside code spans."""
    line = ROLE.sub(lambda m: _link(m, obj, loader), line)
    parts = CODE_SPAN.split(line)
    for i in range(0, len(parts), 2):  # even parts are outside code spans
        parts[i] = parts[i].replace("**", r"\*\*")
    return "".join(parts)


def _table(rows: list[str]) -> list[str]:
    """A reST simple table (rule, [header, rule,] rows, rule) as a Markdown table; a table without
    a header row gets an empty one, as Markdown tables need one."""
    spans = [m.span() for m in re.finditer(r"=+", rows[0])]

    def cells(line: str) -> list[str]:
        bounds = [start for start, _ in spans] + [len(line) + 1]
        return [line[bounds[i] : bounds[i + 1]].strip() for i in range(len(spans))]

    rules = sum(1 for r in rows if RULE.match(r))
    body = [cells(r) for r in rows if not RULE.match(r)]
    head = body.pop(0) if rules >= 3 else [""] * len(spans)
    out = ["| " + " | ".join(head) + " |", "|" + "---|" * len(spans)]
    return out + ["| " + " | ".join(c) + " |" for c in body]


def to_markdown(text: str, obj: Object, loader) -> str:
    lines = text.splitlines()
    out: list[str] = []
    code = False  # inside an indented code block: copied as it is
    in_list = False  # the last text line was a list item or its continuation
    i = 0
    while i < len(lines):
        line = lines[i]
        indented = line[:1].isspace() and bool(line.strip())
        follows = i + 1 < len(lines) and lines[i + 1][:1].isspace() and bool(lines[i + 1].strip())
        if not line.strip():
            # After a blank line an indented block is code, in Markdown as after reST's ``::``;
            # a code block goes on across blank lines, and a list item keeps its indented paragraphs.
            code = follows and (code or not in_list)
            out.append(line)
            i += 1
        elif code and indented:
            out.append(line)
            i += 1
        elif RULE.match(line):
            end = i + 1  # a simple table has no blank line inside: it ends at the next one
            while end < len(lines) and lines[end].strip():
                end += 1
            out += [_inline(row, obj, loader) for row in _table(lines[i:end])]
            code = in_list = False
            i = end
        elif not indented and not LIST_ITEM.match(line) and follows:
            # A reST definition list item: the term, then its indented body.
            out.append(_inline(line.rstrip(), obj, loader))
            i += 1
            prefix = ":   "
            while i < len(lines) and lines[i][:1].isspace() and lines[i].strip():
                body = lines[i].strip()
                if prefix != ":   " and ENTRY.match(body):
                    out.append("")
                out.append(prefix + _inline(body, obj, loader))
                prefix = "    "
                i += 1
            code = in_list = False
        else:
            in_list = bool(LIST_ITEM.match(line)) or (indented and in_list)
            code = False
            stripped = line.rstrip()
            if stripped.endswith("::"):  # reST's literal-block marker: the block itself is already code
                stripped = stripped[:-2].rstrip()
                stripped = stripped + ":" if stripped else ""
            out.append(_inline(stripped, obj, loader))
            i += 1
    return "\n".join(out)


class RstDocstrings(Extension):
    def on_object(self, *, obj: Object, loader, **kwargs: Any) -> None:
        # Converted once: Markdown read again as reST would take its definition lists for new ones.
        if obj.is_alias or obj.docstring is None or obj.extra["rst_docstrings"].get("converted"):
            return
        obj.docstring.value = to_markdown(obj.docstring.value, obj, loader)
        obj.extra["rst_docstrings"]["converted"] = True
