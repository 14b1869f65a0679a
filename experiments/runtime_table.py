"""The README's V2X runtime table from the replays `experiments/runtime_channel.sh` writes.

    .venv/bin/python experiments/runtime_table.py RUNS_DIR/results/runtime [METHOD ...]

Reads ``<method>-{fp32,fp16,int8}.yaml``, ``<method>-27mbps-agents{2,3,5}.yaml`` and ``<method>-27mbps-int8.yaml``
(default methods: attention, where2comm, bm2cp) and prints one markdown row per file found: AP in percent,
the mean bytes on the wire per frame, the share of messages that arrived by the deadline and the share of
collaborators whose messages all arrived (those the ego fused). "All agents" is `max_agents` 5, i.e. every
agent of the frame.
"""

from __future__ import annotations

import sys
from pathlib import Path

import yaml

SETTINGS = (("fp32", "fp32, perfect channel"), ("fp16", "fp16, perfect channel"), ("int8", "int8, perfect channel"),
            ("27mbps-agents2", "fp32, 27 Mbps, 2 agents"), ("27mbps-agents3", "fp32, 27 Mbps, 3 agents"),
            ("27mbps-agents5", "fp32, 27 Mbps, all agents"), ("27mbps-int8", "int8, 27 Mbps, all agents"))


def main(argv: list[str]) -> int:
    if not argv or not Path(argv[0]).is_dir():
        print(__doc__)
        return 2
    root = Path(argv[0])
    methods = argv[1:] or ["attention", "where2comm", "bm2cp"]
    print("| method | setting | AP@0.5 | AP@0.7 | bytes on the wire / frame | messages in time | collaborators used |")
    print("|---|---|---|---|---|---|---|")
    missing = []
    for m in methods:
        for stem, label in SETTINGS:
            path = root / f"{m}-{stem}.yaml"
            if not path.is_file():
                missing.append(path.name)
                continue
            r = yaml.safe_load(path.read_text())
            w = r["wire"]
            print(f"| {m} | {label} | {100 * r['ap']['0.5']:.2f} | {100 * r['ap']['0.7']:.2f} | "
                  f"{w['mean_bytes_on_wire']:,.0f} | {100 * w['delivered_fraction']:.1f} % | "
                  f"{100 * w['collaborators_used_fraction']:.1f} % |")
    if missing:
        print("\nNot found: " + ", ".join(missing))
    return 0


if __name__ == "__main__":
    raise SystemExit(main(sys.argv[1:]))
