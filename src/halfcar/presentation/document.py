"""One document model for both report formats: a body written once, rendered to Markdown and to LaTeX.

A report is a Jinja template (``report/templates/*.j2``) written in a small neutral markup, a subset of
Markdown:

* ``#``, ``##``, ``###`` headings (``{#anchor}`` at the end names a section for links; template comments
  are therefore ``{## ... ##}``);
* paragraphs separated by blank lines, and ``- `` bullet lists;
* inline ``**bold**``, ``*emphasis*``, ```code```, ``$math$`` (LaTeX math, which GitHub's Markdown
  renders too), links ``[text](#anchor)`` and ``[text](url)``;
* display math between ``$$`` lines;
* blocks that only a renderer can lay out (tables, figures, page breaks) as one line
  ``::: kind key``, put there by the template's macros (:class:`Blocks`), which keep the objects.

:func:`parse` turns the rendered markup into a list of blocks; :func:`to_markdown` and :func:`to_latex`
render that same list, so both formats carry the same sections, sentences, tables and figures by
construction (a test checks it). No number, id or pandas code lives in a template: the context gives
formatted values, and tables arrive as :class:`Table` objects built in Python.
"""

from __future__ import annotations

import re
from dataclasses import dataclass, field
from typing import Any, Callable, Mapping, Sequence

import pandas as pd

from .tables import format_cell, tex_escape


# --------------------------------------------------------------------------- blocks


@dataclass(frozen=True)
class Heading:
    level: int
    text: str
    anchor: str = ""


@dataclass(frozen=True)
class Paragraph:
    text: str


@dataclass(frozen=True)
class Bullets:
    items: tuple[str, ...]


@dataclass(frozen=True)
class DisplayMath:
    tex: str


@dataclass(frozen=True)
class Column:
    """A table column: the frame's ``key``, its ``header`` (inline markup allowed), a number format, a LaTeX
    width (``"3cm"``: a wrapping column) and whether numbers align right."""

    key: str
    header: str
    spec: str = ".4g"
    width: str = ""
    numeric: bool | None = None


@dataclass(frozen=True)
class Table:
    """A table: ``frame`` (one row per table row), its columns, a caption (inline markup), a LaTeX font size and
    how many side-by-side blocks LaTeX may lay the rows out in (a long, narrow table on one page)."""

    frame: pd.DataFrame
    columns: tuple[Column, ...]
    caption: str = ""
    size: str = "small"
    blocks: int = 1
    anchor: str = ""
    row_anchor: str = ""  # the frame's column naming each row's anchor (a link target, ``[text](#anchor)``)

    def cells(self) -> list[list[str]]:
        """The cell texts, formatted (inline markup), row by row."""
        return [[cell_text(row[c.key], c.spec) for c in self.columns] for _, row in self.frame.iterrows()]

    def anchors(self) -> list[str]:
        """Each row's anchor (empty where the table names none)."""
        return [str(a) for a in self.frame[self.row_anchor]] if self.row_anchor else [""] * len(self.frame)


@dataclass(frozen=True)
class Figure:
    """A figure: the PNG path for Markdown, the PDF path for LaTeX (both relative to the report), a caption."""

    png: str
    pdf: str
    caption: str
    anchor: str = ""


@dataclass(frozen=True)
class PageBreak:
    """A new page in LaTeX (a horizontal rule in Markdown); ``appendix`` starts the appendices."""

    appendix: bool = False


Block = Heading | Paragraph | Bullets | DisplayMath | Table | Figure | PageBreak


def cell_text(value: Any, spec: str = ".4g") -> str:
    """A cell as text: numbers with ``spec`` (whole numbers in full), missing values as a dash."""
    if value is None or (isinstance(value, float) and value != value):
        return "–"
    return format_cell(value, spec)


class Blocks:
    """The template's macros: each places a block by key and returns its ``::: kind key`` line."""

    def __init__(self):
        self.objects: dict[str, Block] = {}

    def _put(self, kind: str, block: Block) -> str:
        key = f"{kind}{len(self.objects)}"
        self.objects[key] = block
        return f"\n::: {kind} {key}\n"

    def table(self, table: Table) -> str:
        return self._put("table", table)

    def figure(self, figure: Figure) -> str:
        return self._put("figure", figure)

    def pagebreak(self, appendix: bool = False) -> str:
        return self._put("pagebreak", PageBreak(appendix))

    def globals(self) -> dict[str, Callable]:
        return {"table": self.table, "figure": self.figure, "pagebreak": self.pagebreak}


HEADING = re.compile(r"^(#{1,4})\s+(.*?)(?:\s+\{#([\w-]+)\})?\s*$")


def parse(text: str, objects: Mapping[str, Block]) -> list[Block]:
    """The blocks of a rendered template."""
    blocks: list[Block] = []
    lines = text.splitlines()
    i = 0
    para: list[str] = []

    def flush():
        if para:
            blocks.append(Paragraph(" ".join(s.strip() for s in para)))
            para.clear()

    while i < len(lines):
        line = lines[i]
        stripped = line.strip()
        if not stripped:
            flush()
        elif stripped.startswith("::: "):
            flush()
            blocks.append(objects[stripped.split()[2]])
        elif stripped == "$$":
            flush()
            j = lines.index("$$", i + 1) if "$$" in lines[i + 1:] else len(lines)
            blocks.append(DisplayMath("\n".join(lines[i + 1:j]).strip()))
            i = j
        elif HEADING.match(stripped) and stripped.startswith("#"):
            flush()
            m = HEADING.match(stripped)
            blocks.append(Heading(max(1, len(m.group(1)) - 1), m.group(2).strip(), m.group(3) or ""))  # "#" is the title
        elif stripped.startswith("- "):
            flush()
            items = [stripped[2:]]
            while i + 1 < len(lines) and (lines[i + 1].startswith("  ") and lines[i + 1].strip() and not lines[i + 1].strip().startswith("- ")
                                          or lines[i + 1].strip().startswith("- ")):
                i += 1
                nxt = lines[i].strip()
                if nxt.startswith("- "):
                    items.append(nxt[2:])
                else:
                    items[-1] += " " + nxt
            blocks.append(Bullets(tuple(items)))
        else:
            para.append(line)
        i += 1
    flush()
    return blocks


# --------------------------------------------------------------------------- inline markup

INLINE = re.compile(r"(\$[^$]+\$|`[^`]+`|\*\*[^*]+\*\*|\*[^*\s][^*]*\*|\[[^\]]+\]\([^)]+\))")


def plain(text: str) -> str:
    """The words of inline markup, without it (for comparing the two renderings)."""
    def strip(m):
        t = m.group(0)
        if t.startswith("["):
            return t[1:t.index("]")]
        return t.strip("*`$")
    return INLINE.sub(strip, text)


QUOTED = re.compile(r'"([^"]*)"')


def inline_tex(text: str) -> str:
    """Inline markup as LaTeX: math kept, code in typewriter, emphasis and bold, links to labels or URLs, "quotes"
    as LaTeX quotes."""
    text = QUOTED.sub(lambda m: "\u201c" + m.group(1) + "\u201d", text)
    out, pos = [], 0
    for m in INLINE.finditer(text):
        out.append(tex_escape(text[pos:m.start()]))
        t = m.group(0)
        if t.startswith("$"):
            out.append(t)
        elif t.startswith("`"):
            out.append(r"\texttt{" + tex_escape(t[1:-1]).replace("/", r"/\allowbreak{}").replace(r"\_", r"\_\allowbreak{}") + "}")
        elif t.startswith("**"):
            out.append(r"\textbf{" + inline_tex(t[2:-2]) + "}")
        elif t.startswith("*"):
            out.append(r"\emph{" + inline_tex(t[1:-1]) + "}")
        else:
            label, target = t[1:t.index("]")], t[t.index("(") + 1:-1]
            if target.startswith("#"):
                out.append(r"\hyperref[" + target[1:] + "]{" + inline_tex(label) + "}")
            else:
                out.append(r"\href{" + target.replace("%", r"\%").replace("#", r"\#") + "}{" + inline_tex(label) + "}")
        pos = m.end()
    out.append(tex_escape(text[pos:]))
    return "".join(out)


def inline_md(text: str) -> str:
    """Inline markup as Markdown: links to sections become links to their anchors."""
    return text


# --------------------------------------------------------------------------- Markdown


def _md_table(t: Table) -> list[str]:
    head = "| " + " | ".join(inline_md(c.header) for c in t.columns) + " |"
    rule = "|" + "|".join("---:" if _is_numeric(t, c) else "---" for c in t.columns) + "|"
    rows = ["| " + (f'<a id="{anchor}"></a>' if anchor else "") + " | ".join(cell.replace("|", "\\|") for cell in row) + " |"
            for row, anchor in zip(t.cells(), t.anchors())]
    out = ([f"*{t.caption}*", ""] if t.caption else []) + [head, rule, *rows]
    return ([f'<a id="{t.anchor}"></a>', ""] if t.anchor else []) + out


def _is_numeric(t: Table, c: Column) -> bool:
    if c.numeric is not None:
        return c.numeric
    values = t.frame[c.key] if c.key in t.frame else []
    return len(values) > 0 and all(isinstance(v, (int, float)) and not isinstance(v, bool) for v in values)


def to_markdown(blocks: Sequence[Block], title: str) -> str:
    out = [f"# {title}", ""]
    for b in blocks:
        if isinstance(b, Heading):
            if b.anchor:
                out += [f'<a id="{b.anchor}"></a>', ""]
            out += ["#" * (b.level + 1) + " " + b.text, ""]
        elif isinstance(b, Paragraph):
            out += [inline_md(b.text), ""]
        elif isinstance(b, Bullets):
            out += [f"- {inline_md(item)}" for item in b.items] + [""]
        elif isinstance(b, DisplayMath):
            out += ["$$", b.tex, "$$", ""]
        elif isinstance(b, Table):
            out += _md_table(b) + [""]
        elif isinstance(b, Figure):
            out += ([f'<a id="{b.anchor}"></a>', ""] if b.anchor else []) + [f"![{plain(b.caption)[:60]}]({b.png})", "", f"*{b.caption}*", ""]
        elif isinstance(b, PageBreak):
            out += ["---", ""]
    return "\n".join(out).rstrip() + "\n"


# --------------------------------------------------------------------------- LaTeX

TEX_SECTIONS = {1: "section", 2: "subsection", 3: "subsubsection"}
SIZES = {"tiny": r"\tiny", "scriptsize": r"\scriptsize", "footnotesize": r"\footnotesize", "small": r"\small", "normal": r"\normalsize"}


VERDICT_WORDS = re.compile(r"\b(not reproduced|reproduced|partly)\b")


def _cell_tex(text: str) -> str:
    """A cell's markup as LaTeX, a verdict never hyphenated."""
    return VERDICT_WORDS.sub(lambda m: r"\mbox{" + m.group(1) + "}", inline_tex(text))


def _tex_table(t: Table) -> list[str]:
    cols = list(t.columns)
    spec = "".join(
        (r">{\raggedright\arraybackslash}p{" + c.width + "}") if c.width else ("r" if _is_numeric(t, c) else "l")
        for c in cols)
    cells = t.cells()
    head = " & ".join(r"\textbf{" + inline_tex(c.header) + "}" for c in cols)
    size = SIZES[t.size]
    lines = [r"\begin{center}" if t.blocks > 1 else "", size]
    if t.caption:
        lines.append(r"\par\noindent " + inline_tex(t.caption) + r"\par\smallskip")
    if t.anchor:
        lines.append(r"\phantomsection\label{" + t.anchor + "}")
    if t.blocks > 1:  # a long narrow table: side by side, on one page
        n = -(-len(cells) // t.blocks)
        parts = [cells[k * n:(k + 1) * n] for k in range(t.blocks)]
        for k, part in enumerate(parts):
            lines += [r"\begin{tabular}[t]{" + spec + "}", r"\toprule", head + r" \\", r"\midrule"]
            lines += [" & ".join(_cell_tex(x) for x in row) + r" \\" for row in part]
            lines += [r"\bottomrule", r"\end{tabular}" + (r"\hfill" if k < len(parts) - 1 else "")]
        lines += [r"\normalsize", r"\end{center}"]
        return [x for x in lines if x]
    lines += [r"\begin{longtable}{" + spec + "}", r"\toprule", head + r" \\", r"\midrule", r"\endhead",
              r"\bottomrule", r"\endfoot"]
    lines += [(r"\phantomsection\label{" + anchor + "}" if anchor else "") + " & ".join(_cell_tex(x) for x in row) + r" \\"
              for row, anchor in zip(cells, t.anchors())]
    lines += [r"\end{longtable}", r"\normalsize"]
    return [x for x in lines if x]


def to_latex(blocks: Sequence[Block], title: str, preamble: str, subtitle: str = "") -> str:
    out = [preamble, r"\begin{document}", r"\begin{center}{\Large\bfseries " + inline_tex(title) + r"}\\[0.3em]",
           inline_tex(subtitle) + r"\end{center}"]
    for b in blocks:
        if isinstance(b, Heading):
            out.append("\\" + TEX_SECTIONS[b.level] + "{" + inline_tex(b.text) + "}" + (r"\label{" + b.anchor + "}" if b.anchor else ""))
        elif isinstance(b, Paragraph):
            out += [inline_tex(b.text), ""]
        elif isinstance(b, Bullets):
            out += [r"\begin{itemize}\setlength{\itemsep}{1pt}"] + [r"\item " + inline_tex(x) for x in b.items] + [r"\end{itemize}"]
        elif isinstance(b, DisplayMath):
            out += [r"\[", b.tex, r"\]"]
        elif isinstance(b, Table):
            out += _tex_table(b) + [""]
        elif isinstance(b, Figure):
            # in place, not floating (a figure stays in its section), at most 41 % of the page high
            out += [r"\par\begin{minipage}{\linewidth}\centering",
                    r"\includegraphics[width=\linewidth,height=0.40\textheight,keepaspectratio]{" + b.pdf + "}",
                    r"\captionof*{figure}{" + inline_tex(b.caption) + "}" + (r"\label{" + b.anchor + "}" if b.anchor else ""),
                    r"\end{minipage}\par\medskip"]
        elif isinstance(b, PageBreak):
            out.append(r"\clearpage" + (r"\appendix" if b.appendix else ""))
    out.append(r"\end{document}")
    return "\n".join(out) + "\n"


# --------------------------------------------------------------------------- the two renderings agree


def outline(blocks: Sequence[Block]) -> list[tuple[str, Any]]:
    """What a reader finds, format-free: headings, sentences, tables (their cells) and figures, in order."""
    out: list[tuple[str, Any]] = []
    for b in blocks:
        if isinstance(b, Heading):
            out.append(("heading", plain(b.text)))
        elif isinstance(b, Paragraph):
            out.append(("text", plain(b.text)))
        elif isinstance(b, Bullets):
            out += [("item", plain(x)) for x in b.items]
        elif isinstance(b, Table):
            out.append(("table", [[plain(c) for c in row] for row in b.cells()]))
        elif isinstance(b, Figure):
            out.append(("figure", b.png))
    return out


@dataclass
class Document:
    """A rendered report: its blocks, title and the two texts."""

    title: str
    blocks: list[Block] = field(default_factory=list)

    def markdown(self) -> str:
        return to_markdown(self.blocks, self.title)

    def latex(self, preamble: str, subtitle: str = "") -> str:
        return to_latex(self.blocks, self.title, preamble, subtitle)


def render(template_path, context: Mapping[str, Any], title: str) -> Document:
    """Render a neutral-markup Jinja template with ``context`` into a :class:`Document`."""
    from pathlib import Path

    import jinja2

    path = Path(template_path)
    # Comments are {## ... ##}: the markup's "{#anchor}" after a heading must not open one.
    env = jinja2.Environment(loader=jinja2.FileSystemLoader(str(path.parent)), trim_blocks=True, lstrip_blocks=True,
                             undefined=jinja2.StrictUndefined, keep_trailing_newline=True,
                             comment_start_string="{##", comment_end_string="##}")
    blocks = Blocks()
    env.globals.update(blocks.globals())
    text = env.get_template(path.name).render(**context)
    return Document(title, parse(text, blocks.objects))
