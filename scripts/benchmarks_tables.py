"""The markdown tables the benches print, read back: one parser for the page's rows
(scripts/benchmarks_render.py) and its before-and-after section (benchmarks_against.py)."""


def split_row(line):
    return [c.strip() for c in line.strip().strip("|").split("|")]


def is_separator(cells):
    return all(set(c) <= set("-: ") for c in cells)


def table_rows(text):
    """(header, cells) of every body row of the markdown tables in `text`. A row followed by
    a separator line starts a new table (benches print one table after another without a
    blank line between them)."""
    lines = text.splitlines()
    header = None
    for k, line in enumerate(lines):
        if not line.startswith("|"):
            header = None
            continue
        cells = split_row(line)
        if is_separator(cells):
            continue
        following = lines[k + 1] if k + 1 < len(lines) else ""
        if header is None or (following.startswith("|") and is_separator(split_row(following))):
            header = cells
            continue
        yield header, cells
