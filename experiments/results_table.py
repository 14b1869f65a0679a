"""One markdown table from `bm2cp eval` result files: AP@0.3/0.5/0.7 (percent), log2 volumes, bytes.

    .venv/bin/python experiments/results_table.py no_fusion=runs/lite/results/no_fusion.yaml \
        bm2cp=runs/lite/results/bm2cp.yaml ...

Each argument is LABEL=FILE. Columns as experiments/lite_report.py: "log2 L0" is the paper's Comm (log2 of the
non-zero feature values a frame's collaborators send to the ego, 0 when nothing is sent), "log2 values" counts
every sent feature value, zeros included.
"""

from __future__ import annotations

import sys
from pathlib import Path

import yaml
from lite_report import header, row  # beside this script, whose folder Python puts on sys.path


def main(argv: list[str]) -> int:
    if not argv or any("=" not in a for a in argv):
        print(__doc__)
        return 2
    print(header("method"))
    for arg in argv:
        label, path = arg.split("=", 1)  # labels cannot hold "=", paths can
        if not Path(path).is_file():
            print(f"results_table: {path}: no such result file (argument {arg!r})", file=sys.stderr)
            return 2
        print(row(label, yaml.safe_load(Path(path).read_text())))
    return 0


if __name__ == "__main__":
    raise SystemExit(main(sys.argv[1:]))
