#!/usr/bin/env python3
"""Turn a terminal capture with ANSI colours (`tmux capture-pane -p -e`) into an SVG.

Usage: scripts/ansi2svg.py COLS ROWS < capture.txt > screenshot.svg

Each run of cells with one style becomes a background rectangle and a text element
stretched to exactly its cell count, so the grid stays aligned in any monospace font.
"""

import re
import sys
from xml.sax.saxutils import escape

CW, CH, FONT = 8.4, 17.0, 14  # cell width and height (px), font size (px)
FG, BG = "#d8d8d8", "#1c1c1c"
BASE = ["#000000", "#cd3131", "#0dbc79", "#e5e510", "#2472c8", "#bc3fbc", "#11a8cd", "#e5e5e5",
        "#666666", "#f14c4c", "#23d18b", "#f5f543", "#3b8eea", "#d670d6", "#29b8db", "#ffffff"]


def xterm256(n):
    if n < 16:
        return BASE[n]
    if n < 232:
        n -= 16
        steps = [0, 95, 135, 175, 215, 255]
        return "#%02x%02x%02x" % (steps[n // 36], steps[(n // 6) % 6], steps[n % 6])
    g = 8 + 10 * (n - 232)
    return "#%02x%02x%02x" % (g, g, g)


class Style:
    def __init__(self):
        self.reset()

    def reset(self):
        self.fg, self.bg, self.bold, self.rev, self.dim, self.ul = None, None, False, False, False, False

    def key(self):
        return (self.fg, self.bg, self.bold, self.rev, self.dim, self.ul)

    def apply(self, params):
        ps = [int(p) if p else 0 for p in params.split(";")] if params else [0]
        i = 0
        while i < len(ps):
            p = ps[i]
            if p == 0:
                self.reset()
            elif p == 1:
                self.bold = True
            elif p == 2:
                self.dim = True
            elif p == 4:
                self.ul = True
            elif p == 7:
                self.rev = True
            elif p == 22:
                self.bold = self.dim = False
            elif p == 24:
                self.ul = False
            elif p == 27:
                self.rev = False
            elif 30 <= p <= 37:
                self.fg = BASE[p - 30]
            elif 90 <= p <= 97:
                self.fg = BASE[p - 90 + 8]
            elif 40 <= p <= 47:
                self.bg = BASE[p - 40]
            elif 100 <= p <= 107:
                self.bg = BASE[p - 100 + 8]
            elif p == 39:
                self.fg = None
            elif p == 49:
                self.bg = None
            elif p in (38, 48) and i + 1 < len(ps):
                if ps[i + 1] == 5 and i + 2 < len(ps):
                    c, i = xterm256(ps[i + 2]), i + 2
                elif ps[i + 1] == 2 and i + 4 < len(ps):
                    c, i = "#%02x%02x%02x" % tuple(ps[i + 2:i + 5]), i + 4
                else:
                    c = None
                if p == 38:
                    self.fg = c
                else:
                    self.bg = c
            i += 1


SGR = re.compile(r"\x1b\[([0-9;]*)m")
OTHER = re.compile(r"\x1b(\[[0-9;?]*[A-Za-z]|\][^\x07]*\x07|[()][A-Za-z0-9])")


def cells(line, style):
    """(char, style key) for each cell of a line; the style carries over between lines."""
    out, pos = [], 0
    for m in SGR.finditer(line):
        for ch in OTHER.sub("", line[pos:m.start()]):
            out.append((ch, style.key()))
        style.apply(m.group(1))
        pos = m.end()
    for ch in OTHER.sub("", line[pos:]):
        out.append((ch, style.key()))
    return out


def main():
    cols, rows = int(sys.argv[1]), int(sys.argv[2])
    lines = sys.stdin.read().split("\n")[:rows]
    w, h = cols * CW, rows * CH
    svg = [f'<svg xmlns="http://www.w3.org/2000/svg" width="{w:.0f}" height="{h:.0f}" '
           f'viewBox="0 0 {w:.1f} {h:.1f}" font-family="DejaVu Sans Mono, Menlo, Consolas, monospace" '
           f'font-size="{FONT}">',
           f'<rect width="100%" height="100%" fill="{BG}"/>']
    style = Style()
    for y, line in enumerate(lines):
        row = cells(line, style)[:cols]
        x = 0
        while x < len(row):
            k = row[x][1]
            end = x
            while end < len(row) and row[end][1] == k:
                end += 1
            text = "".join(c for c, _ in row[x:end])
            fg, bg, bold, rev, dim, ul = k
            fg, bg = fg or FG, bg
            if rev:
                fg, bg = (bg or BG), fg
            if bg:
                svg.append(f'<rect x="{x * CW:.1f}" y="{y * CH:.1f}" width="{(end - x) * CW:.1f}" '
                           f'height="{CH:.1f}" fill="{bg}"/>')
            if text.strip():
                attrs = f'fill="{fg}"'
                if bold:
                    attrs += ' font-weight="bold"'
                if dim:
                    attrs += ' opacity="0.6"'
                if ul:
                    attrs += ' text-decoration="underline"'
                svg.append(f'<text x="{x * CW:.1f}" y="{y * CH + CH * 0.78:.1f}" '
                           f'textLength="{(end - x) * CW:.1f}" lengthAdjust="spacingAndGlyphs" '
                           f'xml:space="preserve" {attrs}>{escape(text)}</text>')
            x = end
    svg.append("</svg>")
    print("\n".join(svg))


if __name__ == "__main__":
    main()
