"""Execute a notebook from top to bottom (nbclient, the current interpreter's kernel) and
fail on the first cell that raises; the outputs are not written back.

Usage: python python/tests/run_notebook.py examples/python/cemented-sand.ipynb
"""

import sys
import time
from pathlib import Path

import nbformat
from nbclient import NotebookClient


def main(path: str) -> int:
    nb = nbformat.read(path, as_version=4)
    if any(c.get("outputs") for c in nb.cells if c.cell_type == "code"):
        print(f"{path}: outputs are committed (clear them)", file=sys.stderr)
        return 1
    t0 = time.monotonic()
    client = NotebookClient(
        nb,
        timeout=600,
        kernel_name="python3",
        resources={"metadata": {"path": str(Path(path).parent)}},
    )
    client.execute()
    print(f"{path}: {len(nb.cells)} cells executed in {time.monotonic() - t0:.1f} s")
    return 0


if __name__ == "__main__":
    if len(sys.argv) != 2:
        print(__doc__, file=sys.stderr)
        sys.exit(2)
    sys.exit(main(sys.argv[1]))
