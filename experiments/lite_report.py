"""Every markdown table of the lite comparison from the result files `experiments/lite_comparison.sh` writes.

    .venv/bin/python experiments/lite_report.py runs/lite/results > report.md

Reads (each optional; a missing file is left out of its table and listed at the end): ``<m>.yaml`` for every
method and ``late.yaml``; ``bm2cp_sendall.yaml``; ``where2comm_sweep/``, ``bm2cp_sweep/`` and ``bm2cp_sweep_all/``
(``validate-<v>.yaml``, ``test-<v>.yaml``, ``chosen.yaml``); ``table2/ego=<s>,nearby=<s>.yaml``;
``bm2cp_dropout.yaml`` and ``table2_dropout/ego=<s>,nearby=<s>.yaml`` (BM2CP trained with sensor drop-out);
``table3/<variant>.yaml`` (the ablations at their common schedule); ``agents/<n>.yaml``; ``cameras/<n>.yaml``;
``depth_eval/<mode>.yaml``; ``train_time.yaml`` and ``table3/train_time.yaml`` (``train_time.py``); ``noise/<m>-<std>.yaml``,
``noise/where2comm-<threshold>-<std>.yaml``; ``robust/<m>-<std>.yaml`` and ``robust/bm2cp-all-<std>.yaml`` (std 0 too)
(``--pose-correction`` runs). AP is in percent; "log2 L0" is the paper's Comm (Sec. 4.1: log2 of the non-zero
feature values a frame's collaborators send to the ego, ``communication.log2_l0``); "log2 values" counts every
sent feature value, zeros included (``log2_value_elements``); KiB counts everything sent to the ego; an AP with a
bootstrap interval over scenes (``bm2cp eval`` writes ``ap_interval``) shows it in brackets. Results
without an L0 count (written before it existed) show "n/a" there.
"""

from __future__ import annotations

import functools
import sys
from pathlib import Path

import yaml

#: Table 1's rows: the paper's order (no fusion, late, When2com ... Where2comm, BM2CP), with this project's extra
#: baselines early / max / concat after late fusion and attention before Where2comm.
METHODS = ("no_fusion", "late", "early", "max", "concat", "when2com", "v2vnet", "disconet", "cobevt", "v2xvit",
           "attention", "where2comm", "bm2cp")
#: The paper's Table 1 on the real datasets (Comm = log2 L0, AP@0.5, AP@0.7; OPV2V then DAIR-V2X), printed beside
#: ours and labelled as such: a different dataset, scale and schedule, so a reference for the ranking only.
PAPER_TABLE1 = {
    "no_fusion": ((0, 61.65, 43.26), (0, 52.75, 45.63)),
    "late": ((18.43, 74.27, 57.45), (18.62, 53.88, 38.12)),
    "when2com": ((20.17, 69.12, 53.76), (20.31, 51.88, 37.05)),
    "v2vnet": ((22.56, 78.54, 59.42), (22.90, 58.80, 43.75)),
    "disconet": ((21.61, 77.01, 58.50), (21.85, 55.17, 39.84)),
    "cobevt": ((21.07, 81.37, 61.32), (21.31, 50.70, 39.39)),
    "v2xvit": ((20.21, 80.92, 61.23), (20.45, 56.75, 39.90)),
    "where2comm": ((15.64, 79.67, 60.15), (16.54, 60.85, 46.48)),
    "bm2cp": ((11.13, 83.72, 63.17), (11.01, 64.03, 48.99)),
}
AGENTS = ("1", "2", "3", "4", "5")
CAMERAS = ("1", "2", "3", "4")
SENSOR_ROWS = ("both,nearby=both", "camera,nearby=lidar", "camera,nearby=both", "lidar,nearby=lidar",
               "lidar,nearby=both", "both,nearby=camera", "both,nearby=lidar")
NOISE = ("0.2", "0.4", "0.6")
#: Table 3's rows: (zoo name, what it changes), BM2CP itself first; all trained at one common schedule.
ABLATIONS = (("bm2cp", "BM2CP (LiDAR-guided modal fusion, cooperative depth, attention)"),
             ("bm2cp_modal_equal", "3a: equal (unguided) modal fusion"),
             ("bm2cp_modal_none", "3a: camera and LiDAR cells added"),
             ("bm2cp_depth_none", "3b: no cooperative depth"),
             ("bm2cp_depth_ego", "3b: the ego's own depth only"),
             ("bm2cp_collab_max", "3c: max collaborative fusion"),
             ("bm2cp_collab_concat", "3c: concat collaborative fusion"))
COLUMNS = ("AP@0.3", "AP@0.5", "AP@0.7", "log2 values", "log2 L0 (paper)", "KiB / frame")


def header(label: str, extra: tuple[str, ...] = ()) -> str:
    """The markdown header of a :func:`row` table, with ``extra`` columns after the measured ones."""
    cols = (label, *COLUMNS, *extra)
    return "| " + " | ".join(cols) + " |\n" + "|---" * len(cols) + "|"



class Results:
    """Loads result YAMLs below ``root`` and remembers which were missing."""

    def __init__(self, root: Path) -> None:
        self.root = root
        self.missing: list[str] = []

    def get(self, rel: str) -> dict | None:
        path = self.root / rel
        if not path.is_file():
            self.missing.append(rel)
            return None
        return yaml.safe_load(path.read_text())


def ap(r: dict, iou: str) -> str:
    """AP in percent, with its bootstrap 95 % interval when the result has one (``ap_interval``)."""
    text = f"{100 * r['ap'][iou]:.2f}"
    interval = r.get("ap_interval") or {}
    lo, hi = (interval.get("lower") or {}).get(iou), (interval.get("upper") or {}).get(iou)
    return text if lo is None or hi is None else f"{text} [{100 * lo:.1f}, {100 * hi:.1f}]"


def row(label: str, r: dict, extra: str = "") -> str:
    comm = r.get("communication") or {}
    return (f"| {label} | {ap(r, '0.3')} | {ap(r, '0.5')} | {ap(r, '0.7')} | "
            f"{comm.get('log2_value_elements') or 0.0:.2f} | {l0(comm)} | "
            f"{(comm.get('mean_bytes') or 0.0) / 1024:.1f} |{extra}")


def l0(comm: dict) -> str:
    """The paper's log2 L0 volume of a result's ``communication``; n/a for results without the count."""
    return "n/a" if "log2_l0" not in comm else f"{comm['log2_l0'] or 0.0:.2f}"


def train_hours(times: dict, m: str) -> str:
    """A ``train h`` cell from ``train_time.py``'s mapping; late fusion runs the no_fusion detector."""
    t = times.get("no_fusion" if m == "late" else m)
    return f" {t['hours']:.2f} |" if t else " - |"


def sweep(res: Results, folder: str) -> tuple[list[str], str | None]:
    """Rows of a comm_sweep.py folder (test metrics, validation AP@0.5 last) and the chosen value."""
    if not (res.root / folder).is_dir():
        return [], None
    chosen = res.get(f"{folder}/chosen.yaml")
    pick = None if chosen is None else float(chosen["value"])
    values = sorted({p.stem.split("-", 1)[1] for p in (res.root / folder).glob("test-*.yaml")}, key=float)
    rows = []
    for v in values:
        test, val = res.get(f"{folder}/test-{v}.yaml"), res.get(f"{folder}/validate-{v}.yaml")
        if test is None:
            continue
        mark = " *" if pick is not None and float(v) == pick else ""
        rows.append(row(f"{v}{mark}", test, f" {ap(val, '0.5') if val else '-'} |"))
    return rows, (None if pick is None else next((v for v in values if float(v) == pick), str(pick)))


def main(argv: list[str]) -> int:
    if len(argv) != 1 or not Path(argv[0]).is_dir():
        print(__doc__)
        return 2
    res = Results(Path(argv[0]))
    w2c_rows, w2c = sweep(res, "where2comm_sweep")
    b2c_rows, b2c = sweep(res, "bm2cp_sweep")
    all_rows, _ = sweep(res, "bm2cp_sweep_all")

    times = res.get("train_time.yaml") or {}
    hours = functools.partial(train_hours, times)

    print("## Methods (test split)\n\n\"train h\" is the wall-clock training time (`train_time.py`; late fusion: "
          "the no_fusion detector's). The last columns are the paper's Table 1 on the real OPV2V and DAIR-V2X "
          "(Comm / AP@0.5 / AP@0.7), not measured here.\n")
    print(header("method", ("train h", "paper OPV2V", "paper DAIR-V2X")))
    for m in METHODS:
        r = res.get(f"{m}.yaml")
        if r is not None:
            paper = PAPER_TABLE1.get(m)
            extra = " - | - |" if paper is None else "".join(f" {c:g} / {a:.2f} / {b:.2f} |" for c, a, b in paper)
            print(row(m + (" (threshold of training)" if m == "where2comm" else ""), r, hours(m) + extra))
        if m == "where2comm" and w2c is not None:
            r = res.get(f"where2comm_sweep/test-{w2c}.yaml")
            if r is not None:
                print(row(f"where2comm, threshold {w2c} (chosen on validation)", r, hours(m) + " - | - |"))
        if m == "bm2cp" and b2c is not None:
            r = res.get(f"bm2cp_sweep/test-{b2c}.yaml")
            if r is not None:
                print(row(f"bm2cp, hybrid threshold {b2c} (chosen on validation)", r, hours(m) + " - | - |"))
        if m == "bm2cp" and (res.root / "bm2cp_sendall.yaml").is_file():
            print(row("bm2cp, every cell sent (all preference thresholds 0)", res.get("bm2cp_sendall.yaml"),
                      hours(m) + " - | - |"))

    for title, rows in (("Where2comm threshold sweep", w2c_rows),
                        ("BM2CP hybrid-cell threshold sweep (`model.params.preference.hybrid_threshold`)", b2c_rows),
                        ("BM2CP, every preference threshold set to the value (hybrid, LiDAR, camera, normal and "
                         "no-hybrid; its bandwidth curve below the paper's thresholds)", all_rows)):
        if rows:
            print(f"\n## {title}\n\n* = chosen on validation (largest value within 1 AP@0.5 point of the best).\n")
            print(header("value", ("val AP@0.5",)))
            print("\n".join(rows))

    for title, main_file, folder in (
            ("Missing sensors (BM2CP weights, no fine-tuning)", "bm2cp.yaml", "table2"),
            ("Missing sensors, BM2CP trained with sensor drop-out (LiDAR 0.1 / camera 0.1 per agent)",
             "bm2cp_dropout.yaml", "table2_dropout")):
        if folder == "table2_dropout" and not (res.root / folder).is_dir():
            continue
        print(f"\n## {title}\n\n" + header("ego / nearby"))
        for s in SENSOR_ROWS:
            r = res.get(main_file if s == "both,nearby=both" else f"{folder}/ego={s}.yaml")
            if r is not None:
                print(row(s.replace(",nearby=", " / "), r))

    if (res.root / "table3").is_dir():
        t3_times = res.get("table3/train_time.yaml") or {}
        rows = [row(f"{name}: {what}", r, train_hours(t3_times, name)) for name, what in ABLATIONS
                if (r := res.get(f"table3/{name}.yaml")) is not None]
        print("\n## Ablations (Table 3; every row trained at the same shorter schedule, BM2CP included)\n\n"
              + header("variant", ("train h",)) + "\n" + "\n".join(rows))

    for title, folder, values in (
            ("Number of agents (BM2CP, `--max-agents N`: the ego and its N - 1 nearest; test frames have 2 or 4)",
             "agents", AGENTS),
            ("Number of cameras per agent (BM2CP, `--max-cameras N`: each agent's first N)", "cameras", CAMERAS)):
        rows = [row(v, r) for v in values if (r := res.get(f"{folder}/{v}.yaml")) is not None]
        if rows:
            print(f"\n## {title}\n\n" + header(folder) + "\n" + "\n".join(rows))

    print("\n## Cooperative depth switched at evaluation time\n\n" + header("depth_mode"))
    for mode, rel in (("all (as trained)", "bm2cp.yaml"), ("ego", "depth_eval/ego.yaml"),
                      ("none", "depth_eval/none.yaml")):
        r = res.get(rel)
        if r is not None:
            print(row(mode, r))

    print("\n## Localization noise (AP@0.5 / AP@0.7; std in m on x, y and in degrees on yaw)\n")
    print("| model | 0 | " + " | ".join(NOISE) + " |\n|---|---|" + "---|" * len(NOISE))
    lines = [("attention", "attention.yaml", "noise/attention-{}.yaml"),
             ("attention + pose correction", "robust/attention-0.yaml", "robust/attention-{}.yaml"),
             (f"where2comm, threshold {w2c}", f"where2comm_sweep/test-{w2c}.yaml", f"noise/where2comm-{w2c}-{{}}.yaml"),
             ("bm2cp", "bm2cp.yaml", "noise/bm2cp-{}.yaml"),
             ("bm2cp-robust (LiDAR-only boxes)", "robust/bm2cp-0.yaml", "robust/bm2cp-{}.yaml"),
             ("bm2cp-robust (boxes from all sensors)", "robust/bm2cp-all-0.yaml", "robust/bm2cp-all-{}.yaml")]
    errors = []
    for label, clean, pattern in lines:
        cells = []
        for rel in [clean] + [pattern.format(n) for n in NOISE]:
            path = None if rel is None else res.root / rel
            r = yaml.safe_load(path.read_text()) if path is not None and path.is_file() else None
            cells.append(f"{ap(r, '0.5')} / {ap(r, '0.7')}" if r else "")
            if r and r.get("pose_errors"):
                e = r["pose_errors"]
                errors.append(f"| {label} | {r['noise_xy_std']} | {e['xy_error_before_m']:.3f} -> "
                              f"{e['xy_error_after_m']:.3f} | {e['yaw_error_before_deg']:.3f} -> "
                              f"{e['yaw_error_after_deg']:.3f} |")
        if any(cells):
            print(f"| {label} | " + " | ".join(cells) + " |")
    if errors:
        print("\nMean collaborator pose error against the clean poses, before -> after correction:\n")
        print("| run | noise | xy error, m | yaw error, deg |\n|---|---|---|---|\n" + "\n".join(errors))
    if res.missing:
        print("\nNot found: " + ", ".join(sorted(set(res.missing))))
    return 0


if __name__ == "__main__":
    raise SystemExit(main(sys.argv[1:]))
