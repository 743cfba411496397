#!/usr/bin/env python3
"""Doxygen INPUT_FILTER for monopod's headers: their plain `//` comments as documentation.

The headers document themselves in `//` comments, which doxygen ignores. This filter, run
by doxygen on each header (`doxygen_filter.py FILE`, the filtered text on stdout), rewrites
them and nothing else, line for line, so that doxygen's line numbers stay the source's:

- the block of comment lines at the top of the file becomes the file's documentation
  (`///` lines; the `#pragma once` line below it becomes `/// @file`);
- comment-only lines directly above a declaration (no blank line between) in a namespace,
  class or enum body become `///` documentation of that declaration;
- a trailing comment after a member, a variable or an enumerator (`int n = 1;  // text`)
  becomes `///<`, and so do the comment-only lines below it that continue it in the same
  column.

A class that a paragraph of the file's block begins with ("PreviewFilter<N, S, M>: ...")
and that has no comment of its own shows the file's documentation too (`@copydoc`, on its
`template` or `struct` line). Comments inside function bodies, initializers and argument
lists, and comments separated from the code by a blank line, stay plain comments.

In the text made documentation, characters doxygen would read as its own markup (`\\`,
`@`, `<`, `>`, `&`, `#`, `%`, `$`, a `_` that would open an emphasis, the space after "e.g."
that would end a brief description) are escaped, except in backtick code spans,
double-quoted strings and indented code blocks, which doxygen prints as they are. Lines
indented two spaces or more (the headers' aligned port tables, equations and examples)
become code fragments, so that they keep their layout.
"""
import re
import sys

ESCAPES = {c: "\\" + c for c in "\\@<>&#%$"}
CLASS_KEY = re.compile(r"^(?:\[\[[^\]]*\]\]\s*)*(?:struct|class|union)\b")
ENUM_KEY = re.compile(r"^(?:\[\[[^\]]*\]\]\s*)*enum\b")
LIST_ITEM = re.compile(r"^\s*(?:[-*+]|\d+\.)\s+")
MACRO_CALL = re.compile(r"^\s*[A-Z][A-Z0-9_]*\s*\(.*\)\s*$", re.S)
DESCRIBED = re.compile(r"^(?:An?\s+|The\s+)?([A-Z]\w*)(?:<[^>]*>)?(?=[:\s,])")
CLASS_HEAD = re.compile(r"^(?:struct|class)\s+(\w+)\s*(?:final\b)?\s*(?::(?!:)|\{|$)")
ABBREVIATION = re.compile(r"\b(?:e\.g|i\.e|cf|vs|[Ee]qs?|Figs?|Secs?|resp|approx|al)\. ")
ACCESS = re.compile(r"^(?:public|private|protected)\s*:$")
# Code lines a comment above stays a plain comment for.
NOT_DOCUMENTED = re.compile(r"^(?:\}|#(?!\s*define\b)|static_assert\b|using\s+namespace\b|"
                            r"(?:public|private|protected)\s*:)")


def strip_templates(s):
    """Drops leading `template <...>` parameter lists (with nested angle brackets)."""
    while True:
        m = re.match(r"template\s*<", s)
        if not m:
            return s
        depth, i = 1, m.end()
        while i < len(s) and depth:
            depth += {"<": 1, ">": -1}.get(s[i], 0)
            i += 1
        s = s[i:].lstrip()


def top_level_has(s, ch):
    """Whether `ch` occurs in s outside angle brackets and parentheses."""
    depth = 0
    for c in s:
        if c in "<(":
            depth += 1
        elif c in ">)":
            depth = max(depth - 1, 0)
        elif c == ch and depth == 0:
            return True
    return False


def scope_kind(statement, enclosing):
    """What a `{` opens, from the statement text before it: ns, class, enum or other."""
    if enclosing == "other":
        return "other"
    s = strip_templates(statement.strip())
    if re.match(r"(?:inline\s+)?namespace\b", s) and "=" not in s or re.match(r"extern\b", s):
        return "ns"
    if ENUM_KEY.match(s):
        return "enum"
    if CLASS_KEY.match(s) and not top_level_has(s, "="):
        return "class"
    return "other"


class Lexer:
    """Splits lines into code (literals blanked) and the column of a `//` comment."""

    def __init__(self):
        self.in_block = False
        self.raw_end = None  # the closing `)delim"` of an open raw string literal

    def split(self, line):
        code, i, n = [], 0, len(line)
        while i < n:
            if self.raw_end is not None:
                j = line.find(self.raw_end, i)
                if j < 0:
                    return "".join(code), None
                i, self.raw_end = j + len(self.raw_end), None
                code.append('""')
                continue
            if self.in_block:
                j = line.find("*/", i)
                if j < 0:
                    return "".join(code), None
                i, self.in_block = j + 2, False
                code.append(" ")
                continue
            c = line[i]
            if line.startswith("//", i):
                return "".join(code), i
            if line.startswith("/*", i):
                self.in_block, i = True, i + 2
                continue
            m = re.match(r'(?:u8|[uUL])?R"([^()\\\s]{0,16})\(', line[i:])
            if m and (i == 0 or not (line[i - 1].isalnum() or line[i - 1] == "_")):
                self.raw_end = ")" + m.group(1) + '"'
                i += m.end()
                continue
            if c == '"' or (c == "'" and not (i > 0 and line[i - 1].isalnum() and i + 1 < n
                                              and line[i + 1].isalnum())):
                j = i + 1
                while j < n and line[j] != c:
                    j += 2 if line[j] == "\\" else 1
                code.append(c + c)
                i = j + 1
                continue
            code.append(c)
            i += 1
        return "".join(code), None


def code_spans(text):
    """Marks each character of text that lies inside a backtick code span."""
    inside = [False] * len(text)
    i = 0
    while i < len(text):
        if text[i] != "`":
            i += 1
            continue
        j = i
        while j < len(text) and text[j] == "`":
            j += 1
        fence = text[i:j]
        k = text.find(fence, j)
        while k >= 0 and k + len(fence) < len(text) and text[k + len(fence)] == "`":
            k = text.find(fence, k + len(fence) + 1)
        # A span ends within its paragraph (a blank line ends it) or not at all.
        if k < 0 or "\n\n" in text[j:k].replace(" ", ""):
            i = j
            continue
        for p in range(i, k + len(fence)):
            inside[p] = True
        i = k + len(fence)
    return inside


def quoted(text, inside):
    """Adds to `inside` the double-quoted strings outside code spans: doxygen prints them
    as they are (an escape there would show), up to the closing quote or the paragraph's end."""
    quotes = [p for p, ch in enumerate(text) if ch == '"' and not inside[p]]
    while len(quotes) >= 2:
        a, b = quotes[0], quotes[1]
        if "\n\n" in text[a:b].replace(" ", ""):
            quotes.pop(0)
            continue
        for p in range(a, b + 1):
            inside[p] = True
        quotes = quotes[2:]
    return inside


def layout(texts):
    """What each line of a block is to doxygen: "code", a Markdown code block (indented 4
    more than the text, or than the list item it is in, after a blank line), printed as it
    is; "table", a run of lines indented 2 or more (the headers' aligned port tables,
    equations and examples), which Markdown would run together into one paragraph; "text"."""
    kinds, item, blank = [], 0, False
    for t in texts:
        indent = len(t) - len(t.lstrip(" ")) - 1
        if not t.strip():
            kinds.append("code" if kinds and kinds[-1] == "code" else "text")
            blank = True
            continue
        if indent >= item + 4 and (blank or (kinds and kinds[-1] == "code")):
            kinds.append("code")
        else:
            m = LIST_ITEM.match(t)
            if m:
                item = m.end() - 1
            elif indent < item:
                item = 0
            kinds.append("table" if not m and indent >= item + 2 else "text")
        blank = False
    return kinds


def escape_block(texts):
    """Escapes the comment texts of one documentation block (a list, one per line); a
    table becomes a code fragment (opened at the end of the line above, so that its first
    line keeps its indentation), unescaped."""
    kinds = layout(texts)
    prose = [(t if k == "text" else "") for t, k in zip(texts, kinds)]
    joined = "\n".join(prose)
    inside = quoted(joined, code_spans(joined))
    # The space after "e.g." does not end the brief description (JAVADOC_AUTOBRIEF).
    inner = {m.end() - 1 for m in ABBREVIATION.finditer(joined) if not inside[m.end() - 1]}
    out = "".join(ch if inside[p] else "\\ " if p in inner else ESCAPES.get(ch, ch) if ch != "_" else
                  "\\_" if p == 0 or not (joined[p - 1].isalnum() or joined[p - 1] == "_") else ch
                  for p, ch in enumerate(joined))
    out = [o if k == "text" else t for t, k, o in zip(texts, kinds, out.split("\n"))]
    for r, k in enumerate(kinds):
        if k != "table":
            continue
        if r == 0 or kinds[r - 1] != "table":
            if r == 0 or kinds[r - 1] != "text":
                out[r] = " @code{.unparsed}" + out[r]
            else:
                out[r - 1] += " @code{.unparsed}"
        if r + 1 == len(kinds) or kinds[r + 1] != "table":
            out[r] += " @endcode"
    return out


def described_names(top_texts):
    """Names that begin a paragraph of the file's block ("PreviewFilter<N, S, M>: the
    acausal filter ...", "A Chain<Bs...> is flat ..."): the classes the header describes."""
    names, start = set(), True
    for t in top_texts:
        if not t.strip():
            start = True
            continue
        m = DESCRIBED.match(t.strip()) if start else None
        if m:
            names.add(m.group(1))
        start = False
    return names


def filter_source(lines, path=None):
    lexer = Lexer()
    parsed = []  # per line: (code, comment column or None, preprocessor line)
    continued = False
    for line in lines:
        code, col = lexer.split(line)
        pre = continued or code.lstrip().startswith("#")
        continued = pre and line.rstrip().endswith("\\")
        parsed.append((code, col, pre))

    n = len(lines)
    out = list(lines)
    kind = [None] * n  # "doc" (above a declaration), "member" (trailing), "file"

    # The file's block: the comment lines at the top, then `#pragma once`.
    top = 0
    while top < n and parsed[top][1] is not None and not parsed[top][0].strip():
        top += 1
    if top and top < n and lines[top].strip() == "#pragma once":
        for k in range(top):
            kind[k] = "file"
        out[top] = "/// @file"
    # A class the file's block describes, with no comment of its own, shows that text too.
    described = described_names([lines[k][2:] for k in range(top)]) if path and top else set()
    copydoc = "/** @copydoc " + (path or "") + " */ "
    template_line = None

    # Scopes, statements and comments, line by line.
    stack, parens, statement = ["ns"], 0, ""
    block = []  # pending comment-only lines and whether each may document what follows
    block_ok = False
    trailing_col = None  # column of the `///<` comment the next line may continue
    for k in range(top + 1 if kind[0] == "file" else 0, n):
        code, col, pre = parsed[k]
        stripped = code.strip()
        if not stripped and col is not None:  # a comment-only line
            if trailing_col is not None and col == trailing_col and not block:
                kind[k] = "member"
                continue
            trailing_col = None
            if not block:
                block_ok = stack[-1] != "other" and parens == 0 and not statement.strip()
            block.append(k)
            continue
        trailing_col = None
        if not stripped:  # blank: a comment block above a blank line documents nothing
            block = []
            continue
        if block:
            if block_ok and not NOT_DOCUMENTED.match(stripped):
                for b in block:
                    kind[b] = "doc"
            block = []
        if pre:
            continue
        start_scope, start_depth, at_start = stack[-1], len(stack), not statement.strip()
        if at_start:
            template_line = k if stripped.startswith("template") else None
        m = CLASS_HEAD.match(stripped) if start_scope == "ns" else None
        if m and m.group(1) in described:
            head = k if at_start else template_line
            if head is not None and (head == 0 or kind[head - 1] != "doc"):
                out[head] = copydoc + out[head]
            described.discard(m.group(1))
        for c in code:
            if c in "([":
                parens += 1
                statement += c
            elif c in ")]":
                parens = max(parens - 1, 0)
                statement += c
            elif c == "{":
                stack.append(scope_kind(statement, stack[-1]) if parens == 0 else "other")
                statement = ""
            elif c == "}":
                if len(stack) > 1:
                    stack.pop()
                statement = ""
            elif c == ";" and parens == 0:
                statement = ""
            elif c == "," and parens == 0 and stack[-1] == "enum":
                statement = ""
            else:
                statement += c
                if ACCESS.match(statement.strip()):
                    statement = ""
        statement += " "
        # A macro invocation declares without a semicolon: MONOPOD_PARAMS(Self, ...).
        if stack[-1] != "other" and not parens and MACRO_CALL.match(statement):
            statement = ""
        if col is None or start_scope == "other" or parens:
            continue
        # A trailing comment documents what the line ends: a declaration, an enumerator
        # (the last one has no comma), a one-line member function.
        tail = stripped[-1]
        ends = tail == ";" or (tail == "," and stack[-1] == "enum") or (
            tail == "}" and at_start and len(stack) == start_depth)
        last_enumerator = start_scope == "enum" and stack[-1] == "enum" and tail not in "{,;"
        if (ends or last_enumerator) and stack[-1] != "other" and not stripped.startswith("}"):
            kind[k] = "member"
            trailing_col = col

    # Rewrite the marked comments, one documentation block at a time.
    k = 0
    while k < n:
        if kind[k] is None:
            k += 1
            continue
        j = k
        while j + 1 < n and kind[j + 1] == kind[k] and parsed[j + 1][1] is not None and (
                kind[k] != "member" or not parsed[j + 1][0].strip()):
            j += 1
        rows = range(k, j + 1)
        texts = escape_block([lines[r][parsed[r][1] + 2:].lstrip("/") for r in rows])
        for r, text in zip(rows, texts):
            col = parsed[r][1]
            mark = "///<" if kind[k] == "member" else "///"
            out[r] = lines[r][:col] + mark + text
        k = j + 1
    return out


def main():
    with open(sys.argv[1], encoding="utf-8") as f:
        lines = f.read().split("\n")
    sys.stdout.write("\n".join(filter_source(lines, sys.argv[1])))


if __name__ == "__main__":
    main()
