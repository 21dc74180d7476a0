"""The "before and after" section of docs/benchmarks.md, from the raw outputs of
scripts/bench-against.sh (RAW_DIR/against/): for each earlier commit, the rows its benches
share with this checkout's, each the median over the rounds of the row's median, and the
ratio this checkout / that commit with its range over the rounds (each round ran both builds
one after the other, so a round's ratio saw one load)."""

import os
import re
import statistics

from benchmarks_tables import table_rows


def _rows(path):
    """{measure: milliseconds} of the markdown tables a bench printed (second column)."""
    out = {}
    with open(path, encoding="utf-8") as f:
        text = f.read()
    for header, cells in table_rows(text):
        # A ratio row (for example "2 threads / 1 thread") is not a time.
        if " / " in cells[0]:
            continue
        if len(cells) < 2:
            continue
        value = cells[1]
        scale = 1.0
        for unit, s in ((" ms", 1.0), (" µs", 1e-3), (" s", 1e3)):
            if value.endswith(unit):
                value, scale = value[: -len(unit)], s
                break
        else:
            h1 = header[1] if len(header) > 1 else ""
            if not h1.endswith(" ms"):
                continue
        try:
            ms = float(value) * scale
        except ValueError:
            continue
        context = header[0] if header[0] not in ("measure", "what") else ""
        # Iteration counts in a row's name may differ between builds: not part of its key.
        what = re.sub(r"\s*\(\d+ it\.\)|,? \d+ it\.", "", cells[0])
        out[f"{context + ' — ' if context else ''}{what}"] = ms
    return out


def section(raw, esc):
    """Markdown lines of the section, or [] when scripts/bench-against.sh has not run: one
    part per raw folder `against*` (`scripts/bench-against.sh --out RAW/against-…` keeps a
    run of other flags beside the last one), in name order."""
    parts = []
    for name in sorted(os.listdir(raw)) if os.path.isdir(raw) else []:
        if name.startswith("against") and os.path.isdir(os.path.join(raw, name)):
            parts += _run(os.path.join(raw, name), esc)
    return ["", "## Before and after", ""] + parts if parts else []


def _run(d, esc):
    """The part of one bench-against run (folder `d`), or [] without one."""
    listing = os.path.join(d, "commits.txt")
    if not os.path.exists(listing):
        return []
    commits = []
    with open(listing, encoding="utf-8") as f:
        for line in f:
            label, sha, subject = (line.rstrip("\n").split(" ", 2) + ["", ""])[:3]
            commits.append((label, sha, subject))
    meta = {}
    if os.path.exists(listing + ".meta"):
        with open(listing + ".meta", encoding="utf-8") as f:
            meta = dict(l.rstrip("\n").partition("=")[::2] for l in f if "=" in l)
    rounds = int(meta.get("rounds", "0") or 0)
    flags = meta.get("flags", "--quick")
    head = next((c for c in commits if c[0] == "head"), None)
    if head is None or rounds == 0:
        return []

    def runs(label, bench):
        return [_rows(p) for r in range(1, rounds + 1)
                if os.path.exists(p := os.path.join(d, f"{label}-{bench}-{r}.txt"))]

    old_labels = " ".join(c[1] for c in commits if c[0] != "head")
    benches = meta.get("benches", "tui solver").split()
    only = "".join(f" --bench {b}" for b in benches) if benches != ["tui", "solver"] else ""
    out = [f"`scripts/bench-against.sh --rounds {rounds}"
           f"{'' if flags == '--quick' else ' --full'}{only} {old_labels}`: the benches of each "
           f"commit below and of this checkout ({esc(head[1])}), built in release and run in turn "
           f"({rounds} rounds, {'`-- --quick`' if flags == '--quick' else 'full repetitions'}), load average {esc(meta.get('load_start', '?'))} at the start and "
           f"{esc(meta.get('load_end', '?'))} at the end. "
           "Each value is the median over the rounds of the row's median; the ratio is this "
           "checkout over that commit (median over the rounds, their range in brackets). "
           "Rows that exist in only one of the two builds are left out.", ""]
    for label, sha, subject in commits:
        if label == "head":
            continue
        out += [f"### Against {esc(sha)} ({esc(subject)})", "",
                f"| row | {esc(sha)} | {esc(head[1])} | ratio |", "|---|---|---|---|"]
        for bench in benches:
            old, new = runs(label, bench), runs("head", bench)
            if not old or not new:
                continue
            for measure in new[0]:
                pairs = [(o[measure], n[measure]) for o, n in zip(old, new)
                         if measure in o and measure in n and o[measure] > 0]
                if not pairs:
                    continue
                ratios = sorted(n / o for o, n in pairs)
                o_med = statistics.median(o for o, _ in pairs)
                n_med = statistics.median(n for _, n in pairs)
                out.append(f"| {bench}: {esc(measure)} | {o_med:.3f} ms | {n_med:.3f} ms | "
                           f"{statistics.median(ratios):.2f} [{ratios[0]:.2f}–{ratios[-1]:.2f}] |")
        out.append("")
    out += _moves(d, esc)
    return out


MOVE_MODES = {
    "inst": "instant level",
    "one": "instant and one-sample levels",
    "state": "state switch (1 ↔ 4): instant and one-sample levels",
    "full": "instant, one-sample and full levels",
    "all": "all 5 samples of state 4: instant, one-sample and full levels",
}


def _moves(d, esc):
    """The instructions-per-move table of scripts/bench-moves.sh, or [] when it has not run."""
    path = os.path.join(d, "moves.txt")
    if not os.path.exists(path):
        return []
    counts, order, moves = {}, [], "?"
    with open(path, encoding="utf-8") as f:
        for line in f:
            if line.startswith("moves="):
                moves = line.strip().partition("=")[2]
                continue
            label, sha, mode, n = line.split()
            if (label, sha) not in order:
                order.append((label, sha))
            counts[(label, mode)] = int(n)
    head = next((sha for label, sha in order if label == "head"), None)
    olds = [(label, sha) for label, sha in order if label != "head"]
    if head is None or not olds:
        return []
    out = ["### Instructions per slider move", "",
           f"`scripts/bench-moves.sh --moves {esc(moves)} {' '.join(s for _, s in olds)}`: the "
           "application's engine work for one slider move (α changed, or the state switched), "
           "without a terminal (`examples/worker_moves.rs`), counted by callgrind at each "
           "commit: millions of instructions per move, which the machine's load does not "
           "change; the ratio is this checkout over that commit.", "",
           "| move | " + " | ".join(esc(s) for _, s in olds) + f" | {esc(head)} | "
           + " | ".join(f"ratio to {esc(s)}" for _, s in olds) + " |",
           "|---" * (2 * len(olds) + 2) + "|"]
    for mode, name in MOVE_MODES.items():
        new = counts.get(("head", mode))
        if new is None:
            continue
        old = [counts.get((label, mode)) for label, _ in olds]
        cells = [f"{o / 1e6:.1f} M" if o else "—" for o in old]
        ratios = [f"{new / o:.3f}" if o else "—" for o in old]
        out.append(f"| {name} | " + " | ".join(cells) + f" | {new / 1e6:.1f} M | "
                   + " | ".join(ratios) + " |")
    out.append("")
    return out
