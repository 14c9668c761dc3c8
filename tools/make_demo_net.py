"""Regenerate the embedded demo net ``sumo_net/demo/demo.net.xml``.

A Manhattan-like grid: 9 one-way avenues (north-south, 250 m apart, directions
alternating) and 31 streets (east-west, 80 m apart, directions alternating), of which
the streets 0, 10, 20 and 30 are two-way crosstown streets. That is 8 x 30 blocks.

``netgenerate`` builds a two-way grid; ``netconvert`` then removes the edges that point
against each street's one-way direction. Both commands are printed and stored in
``sumo_net/demo/COMMANDS.txt`` so the net can be rebuilt exactly.

Usage: ``python tools/make_demo_net.py [OUTPUT_DIR]``
"""

from __future__ import annotations

import shlex
import string
import subprocess
import sys
from pathlib import Path

N_AVENUES = 9
N_STREETS = 31
AVENUE_SPACING_M = 250.0
STREET_SPACING_M = 80.0
SPEED_MS = 11.18  # 25 mph, the Manhattan default speed limit
TWO_WAY_STREETS = (0, 10, 20, 30)


def junction(col: int, row: int) -> str:
    return f"{string.ascii_uppercase[col]}{row}"


def edges_against_one_way() -> list[str]:
    """Edges of the two-way grid that a one-way avenue or street does not allow."""
    removed = []
    for col in range(N_AVENUES):
        northbound = col % 2 == 0
        for row in range(N_STREETS - 1):
            south, north = junction(col, row), junction(col, row + 1)
            removed.append(f"{north}{south}" if northbound else f"{south}{north}")
    for row in range(N_STREETS):
        if row in TWO_WAY_STREETS:
            continue
        eastbound = row % 2 == 0
        for col in range(N_AVENUES - 1):
            west, east = junction(col, row), junction(col + 1, row)
            removed.append(f"{east}{west}" if eastbound else f"{west}{east}")
    return removed


def main(out_dir: Path) -> None:
    out_dir.mkdir(parents=True, exist_ok=True)
    grid = out_dir / "grid_twoway.net.xml"
    net = out_dir / "demo.net.xml"
    remove = out_dir / "removed_edges.txt"
    remove.write_text("\n".join(edges_against_one_way()) + "\n")
    generate = [
        "netgenerate",
        "--grid",
        "--grid.x-number",
        str(N_AVENUES),
        "--grid.y-number",
        str(N_STREETS),
        "--grid.x-length",
        str(AVENUE_SPACING_M),
        "--grid.y-length",
        str(STREET_SPACING_M),
        "--default.speed",
        str(SPEED_MS),
        "--default.lanenumber",
        "1",
        "--no-turnarounds.except-deadend",
        "true",
        "--output-file",
        str(grid),
    ]
    convert = [
        "netconvert",
        "--sumo-net-file",
        str(grid),
        "--remove-edges.input-file",
        str(remove),
        "--no-turnarounds.except-deadend",
        "true",
        "--output-file",
        str(net),
    ]
    for cmd in (generate, convert):
        print("$", shlex.join(cmd))
        subprocess.run(cmd, check=True)
    # Corner edges that can only be entered by a U-turn are unreachable once turnarounds
    # are removed: keep the largest strongly connected component only.
    outside = edges_outside_largest_scc(net)
    prune = [
        "netconvert",
        "--sumo-net-file",
        str(net),
        "--remove-edges.explicit",
        ",".join(outside),
        "--no-turnarounds.except-deadend",
        "true",
        "--output-file",
        str(net),
    ]
    print("$", shlex.join(prune))
    subprocess.run(prune, check=True)
    grid.unlink()
    (out_dir / "COMMANDS.txt").write_text(
        "# regenerate with: python tools/make_demo_net.py sumo_net/demo\n"
        + "\n".join(shlex.join(c) for c in (generate, convert, prune))
        + "\n"
    )


def edges_outside_largest_scc(net_file: Path) -> list[str]:
    import numpy as np
    import scipy.sparse as sp
    import sumolib
    from scipy.sparse import csgraph

    net = sumolib.net.readNet(str(net_file))
    edges = [e for e in net.getEdges() if e.allows("passenger")]
    index = {e.getID(): i for i, e in enumerate(edges)}
    rows, cols = [], []
    for e in edges:
        for target in e.getOutgoing():
            if target.getID() in index:
                rows.append(index[e.getID()])
                cols.append(index[target.getID()])
    g = sp.csr_matrix((np.ones(len(rows)), (rows, cols)), shape=(len(edges), len(edges)))
    _, labels = csgraph.connected_components(g, directed=True, connection="strong")
    biggest = np.bincount(labels).argmax()
    return sorted(e.getID() for e, lab in zip(edges, labels, strict=True) if lab != biggest)


if __name__ == "__main__":
    main(Path(sys.argv[1]) if len(sys.argv) > 1 else Path("sumo_net/demo"))
