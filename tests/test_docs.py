"""The README and docs/: every relative link points at something that exists (and every #anchor at a heading),
every command of the README's CLI table is a registered `bm2cp` command with the options it shows, and the
measured tables quote the committed result files exactly."""

from __future__ import annotations

import argparse
import re
import subprocess
import sys
from pathlib import Path

import pytest

from bm2cp.cli import build_parser

ROOT = Path(__file__).resolve().parents[1]
README = ROOT / "README.md"
DOCS = sorted((ROOT / "docs").glob("*.md"))
RESULTS = ROOT / "experiments" / "results" / "second-machine"

LINK = re.compile(r"(?<!!)\[[^\]]*\]\(([^)\s]+)(?:\s+\"[^\"]*\")?\)")


def _prose(text: str) -> str:
    """``text`` without fenced code blocks and inline code spans, where brackets are not links."""
    text = re.sub(r"^(```|~~~).*?^\1[^\n]*$", "", text, flags=re.S | re.M)
    return re.sub(r"`[^`\n]*`", "", text)


def _slug(heading: str) -> str:
    """GitHub's anchor of a heading: lower case, punctuation dropped, spaces to hyphens."""
    text = re.sub(r"[`*]", "", heading.strip().lower())
    text = re.sub(r"[^\w\- ]", "", text)
    return text.replace(" ", "-")


def _headings(text: str) -> list[str]:
    """The text of every markdown heading outside fenced code blocks."""
    text = re.sub(r"^(```|~~~).*?^\1[^\n]*$", "", text, flags=re.S | re.M)
    return [m.group(1) for m in re.finditer(r"^#{1,6}\s+(.+?)\s*#*\s*$", text, flags=re.M)]


def _anchors(path: Path) -> set[str]:
    seen: dict[str, int] = {}
    out = set()
    for line in _headings(path.read_text(encoding="utf-8")):
        slug = _slug(line)
        n = seen.get(slug, 0)
        seen[slug] = n + 1
        out.add(slug if n == 0 else f"{slug}-{n}")
    return out


def _links(path: Path) -> list[str]:
    return LINK.findall(_prose(path.read_text(encoding="utf-8")))


DOC_FILES = [README, *DOCS]


def test_the_guides_exist():
    names = {p.name for p in DOCS}
    assert {"results.md", "full-scale.md", "runtime.md", "data-formats.md", "extending.md"} <= names


@pytest.mark.parametrize("doc", DOC_FILES, ids=lambda p: str(p.relative_to(ROOT)))
def test_relative_links_resolve(doc: Path):
    broken = []
    for target in _links(doc):
        if re.match(r"^[a-z][a-z0-9+.-]*:", target):  # http:, https:, mailto:
            continue
        path_part, _, anchor = target.partition("#")
        dest = doc if not path_part else (doc.parent / path_part).resolve()
        if not dest.exists():
            broken.append(f"{target}: no such file")
            continue
        if anchor and dest.suffix == ".md" and anchor not in _anchors(dest):
            broken.append(f"{target}: no heading with anchor #{anchor} in {path_part or doc.name}")
    assert not broken, f"{doc.name}: " + "; ".join(broken)


def _subcommands() -> dict[str, argparse.ArgumentParser]:
    parser = build_parser()
    for action in parser._actions:
        if isinstance(action, argparse._SubParsersAction):
            return dict(action.choices)
    raise AssertionError("bm2cp has no subcommands")


def _cli_rows() -> list[str]:
    """The first cell of every row of the README's table under "## The `bm2cp` command"."""
    text = README.read_text(encoding="utf-8")
    section = re.search(r"^## The `bm2cp` command\n(.*?)(?=^## )", text, flags=re.S | re.M)
    assert section, "README.md has no '## The `bm2cp` command' section"
    rows = []
    for line in section.group(1).splitlines():
        m = re.match(r"^\|\s*`(bm2cp [^`]*)`\s*\|", line)
        if m:
            rows.append(m.group(1).replace("\\|", "|"))
    return rows


def test_cli_table_names_registered_commands_and_their_options():
    commands = _subcommands()
    rows = _cli_rows()
    assert rows, "the CLI table has no `bm2cp ...` rows"
    named = []
    for row in rows:
        name = row.split()[1]
        assert name in commands, f"README CLI table: `bm2cp {name}` is not a registered command ({sorted(commands)})"
        named.append(name)
        options = {opt for action in commands[name]._actions for opt in action.option_strings}
        for flag in re.findall(r"(?<![\w-])(--[a-z][a-z0-9-]*)", row):
            assert flag in options, f"README CLI table: `bm2cp {name}` has no option {flag}"
    assert sorted(set(named)) == sorted(commands), \
        f"README CLI table: commands without a row: {sorted(set(commands) - set(named))}"


def _markdown_rows(text: str) -> list[str]:
    return [line.strip() for line in text.splitlines() if line.startswith("| ") and not line.startswith("|---")]


def _run(script: str, *args: str) -> str:
    done = subprocess.run([sys.executable, str(ROOT / "experiments" / script), *map(str, args)],
                          capture_output=True, text=True, timeout=120, cwd=ROOT)
    assert done.returncode == 0, done.stderr
    return done.stdout


def _table_after(text: str, heading: str) -> list[str]:
    """The markdown rows of the first table after ``heading`` (a line of ``text``)."""
    lines = text.splitlines()
    start = lines.index(heading)
    rows, started = [], False
    for line in lines[start + 1:]:
        if line.startswith("|"):
            started = True
            if not line.startswith("|---"):
                rows.append(line.strip())
        elif started:
            break
    return rows


def _cells(row: str) -> list[str]:
    return [c.strip() for c in row.strip().strip("|").split("|")]


def test_results_page_quotes_the_committed_result_files():
    """docs/results.md's Table 1 (both lite datasets) and runtime table are what the report scripts print from
    experiments/results/, row for row."""
    results = (ROOT / "docs" / "results.md").read_text(encoding="utf-8")
    quoted = set(_markdown_rows(results))
    for folder in (RESULTS, RESULTS / "dair"):
        table = _table_after(_run("lite_report.py", folder), "## Methods (test split)")
        assert len(table) > 10
        missing = [row for row in table if row not in quoted]
        assert not missing, f"docs/results.md lacks these rows of {folder.relative_to(ROOT)}: {missing}"
    runtime = _markdown_rows(_run("runtime_table.py", RESULTS / "runtime"))
    missing = [row for row in runtime if row not in quoted]
    assert not missing, f"docs/results.md lacks these runtime rows: {missing}"


def test_readme_results_table_is_a_subset_of_the_committed_table():
    """Every cell of the README's one results table equals the same method's cell, in the same-named column, of
    Table 1 printed from the committed result files."""
    report = _table_after(_run("lite_report.py", RESULTS), "## Methods (test split)")
    header, *body = [_cells(r) for r in report]
    full = {row[0]: dict(zip(header, row)) for row in body}
    text = README.read_text(encoding="utf-8")
    section = re.search(r"^## Results\n(.*?)(?=^## )", text, flags=re.S | re.M)
    assert section
    rows = [_cells(r) for r in _markdown_rows(section.group(1))]
    head, *lines = rows
    assert lines
    for cells in lines:
        method = cells[0]
        assert method in full, f"README results row {method!r} is not in the committed Table 1"
        for name, value in zip(head[1:], cells[1:]):
            committed = full[method][name]
            assert committed == value, f"README results: {method} {name} = {value}, committed {committed}"
