"""Dataset validation behind ``bm2cp check-dataset``: read every file of an OPV2V or DAIR-V2X-C folder the way
the readers do, keep going past errors, and collect counts, problems and warnings.

A *problem* makes a frame (or part of it) unusable: an unreadable, truncated or inconsistent file, a missing
key, a wrong shape, a non-finite value, an image without calibration. A *warning* is something the readers
handle but the user may want to know: a missing sensor file (the agent then has no LiDAR / fewer cameras), an
agent lacking some of the ego's frames, a missing ``data_protocol.yaml``. Each file is checked on its own so
one bad file never hides another. What a reader would leave out (sensor files without their frame YAML) and
a split without frames are problems too. ``quick`` skips decoding point clouds and images (only their presence
and image headers are checked); ``max_frames`` checks at most that many frames per split, spread evenly.

What stands where a frame's file should be is checked as a file: a folder, a FIFO, a link loop or an unreadable
file where a frame YAML, PCD or image is listed is a problem naming it (:func:`bm2cp.data.io.files.present`),
never a missing sensor, and an OS error on a folder (unreadable, a name too long) is a problem of that folder.
Scenario names that cannot be path components (:mod:`bm2cp.data.names`) are problems too.
"""

from __future__ import annotations

import re
from dataclasses import dataclass, field
from functools import partial
from pathlib import Path

import numpy as np
from tqdm import tqdm

from bm2cp.data.dair import DAIRReader, read_calib, read_labels
from bm2cp.data.dair_fields import read_intrinsic
from bm2cp.data.datasets import detect_format
from bm2cp.data.io import image_size, read_depth_png, read_image, read_pcd, read_yaml
from bm2cp.data.io.files import check_regular, os_problem, present
from bm2cp.data.opv2v import OPV2VReader, sort_agent_folders
from bm2cp.data.opv2v_fields import check_principal_point
from bm2cp.errors import DataFormatError

_CAMERA_FILE = re.compile(r"^([0-9]{1,18})_camera([0-9]{1,4})\.png$")
_WARNINGS_SHOWN = 30


@dataclass
class Issue:
    """One finding: the file (or folder) and what is wrong with it."""

    path: str
    problem: str

    def __str__(self) -> str:
        return f"{self.path}: {self.problem}"


@dataclass
class SplitCounts:
    """What one split holds (``frames``) and what was checked of it (the other counts)."""

    scenarios: int = 0
    frames: int = 0
    checked: int = 0
    agents: set[int] = field(default_factory=set)
    agent_frames: int = 0
    cameras: int = 0
    boxes: int = 0
    points: int = 0


@dataclass
class CheckReport:
    """Counts per split, problems (exit code 1) and warnings of one dataset folder."""

    root: str
    format: str
    quick: bool
    splits: dict[str, SplitCounts] = field(default_factory=dict)
    problems: list[Issue] = field(default_factory=list)
    warnings: list[Issue] = field(default_factory=list)

    @property
    def ok(self) -> bool:
        return not self.problems

    def problem(self, path: Path | str, text: str) -> None:
        self.problems.append(Issue(str(path), text))

    def error(self, exc: DataFormatError) -> None:
        self.problems.append(Issue(str(exc.path), exc.problem))

    def os_error(self, exc: OSError, where: Path | str) -> None:
        """An OS error met while checking ``where`` (the file it names, else ``where``) as a problem."""
        self.problems.append(Issue(str(exc.filename or where), os_problem(exc)))

    def warn(self, path: Path | str, text: str) -> None:
        self.warnings.append(Issue(str(path), text))

    def render(self) -> str:
        """The human-readable report: a table of counts, every problem, the first warnings."""
        lines = [f"dataset {self.root} (format {self.format}{', quick: files not decoded' if self.quick else ''})"]
        head = ("split", "scenarios", "frames", "checked", "agents", "agent-frames", "cameras", "boxes", "points")
        rows = [head] + [(name, c.scenarios, c.frames, c.checked, len(c.agents), c.agent_frames, c.cameras,
                          c.boxes, "-" if self.quick else c.points) for name, c in self.splits.items()]
        widths = [max(len(str(r[k])) for r in rows) for k in range(len(head))]
        lines += ["  " + "  ".join(str(v).rjust(w) if k else str(v).ljust(w) for k, (v, w) in
                                   enumerate(zip(r, widths))) for r in rows]
        lines.append(f"problems: {len(self.problems)}")
        lines += [f"  {p}" for p in self.problems]
        lines.append(f"warnings: {len(self.warnings)}")
        lines += [f"  {w}" for w in self.warnings[:_WARNINGS_SHOWN]]
        if len(self.warnings) > _WARNINGS_SHOWN:
            lines.append(f"  ... and {len(self.warnings) - _WARNINGS_SHOWN} more warnings")
        lines.append("result: OK" if self.ok else f"result: {len(self.problems)} problem(s) found")
        return "\n".join(lines)


def _select(frames: list, max_frames: int | None) -> list:
    if max_frames is None or len(frames) <= max_frames:
        return frames
    keep = np.unique(np.linspace(0, len(frames) - 1, max(max_frames, 1)).round().astype(int))
    return [frames[k] for k in keep]


def check_dataset(path: str | Path, *, max_frames: int | None = None, quick: bool = False,
                  progress: bool = False) -> CheckReport:
    """Validate the dataset at ``path`` (format auto-detected). Raises DataFormatError only when ``path`` is
    not a dataset folder at all; everything else becomes a problem or warning of the report."""
    fmt = detect_format(path)
    report = CheckReport(root=str(path), format=fmt, quick=quick)
    if fmt == "opv2v":
        _check_opv2v(Path(path), report, max_frames, progress)
    else:
        _check_dair(Path(path), report, max_frames, progress)
    if not report.problems and not any(c.frames for c in report.splits.values()):
        report.problem(path, "the dataset holds no frame in any split")
    return report


# -------------------------------------------------------------------------------------------------- OPV2V
def _check_opv2v(root: Path, report: CheckReport, max_frames: int | None, progress: bool) -> None:
    reader = OPV2VReader(root)
    for split in reader.splits():
        counts = report.splits.setdefault(split, SplitCounts())
        frames: list[tuple[str, int, list[int], dict[int, set[int]]]] = []
        try:
            scenarios = reader.scenarios(split)
            for exc in reader.bad_names(split):
                report.error(exc)
        except DataFormatError as exc:
            report.error(exc)
            scenarios = []
        for scenario in scenarios:
            folder = root / split / scenario
            counts.scenarios += 1
            try:
                listed = _check_opv2v_scenario(reader, split, scenario, report)
            except DataFormatError as exc:
                report.error(exc)
                continue
            except OSError as exc:  # an unreadable folder, a name too long: a problem of the scenario
                report.os_error(exc, folder)
                continue
            if listed is None:
                continue
            ids, stamps = listed
            counts.frames += len(stamps[ids[0]])
            frames += [(scenario, t, ids, stamps) for t in sorted(stamps[ids[0]])]
        if counts.frames == 0:
            report.problem(root / split, "split holds no frame (no scenario whose first agent has a frame YAML)")
        listings: dict[Path, dict[int, set[int]]] = {}
        for scenario, t, ids, stamps in tqdm(_select(frames, max_frames), desc=f"check {split}", unit="frame",
                                             disable=not progress, leave=False):
            counts.checked += 1
            for aid in ids:
                folder = root / split / scenario / str(aid)
                try:
                    if folder not in listings:
                        listings[folder] = _camera_files(folder)
                    if t in stamps[aid]:  # listed: whatever stands under the YAML's name is checked as one
                        _check_opv2v_agent(reader, split, scenario, aid, t, listings[folder], counts, report)
                except DataFormatError as exc:
                    report.error(exc)
                except OSError as exc:
                    report.os_error(exc, folder)


def _check_opv2v_scenario(reader: OPV2VReader, split: str, scenario: str, report: CheckReport
                          ) -> tuple[list[int], dict[int, set[int]]] | None:
    """Agent ids and each agent's listed timestamps of one scenario (``None``: no agent), with its problems and
    warnings reported."""
    folder = reader.root / split / scenario
    if not (folder / "data_protocol.yaml").is_file():
        report.warn(folder, "no data_protocol.yaml")
    names = [p.name for p in folder.iterdir() if p.is_dir()]
    for name in sorted(set(names) - set(sort_agent_folders(names))):
        report.warn(folder / name, "folder name is not an agent id (ignored)")
    ids = reader.agent_ids(split, scenario)
    if not ids:
        report.problem(folder, "scenario has no agent folders")
        return None
    stamps = {aid: set(reader.agent_timestamps(split, scenario, aid)) for aid in ids}
    ego_ts = stamps[ids[0]]
    if not ego_ts:
        report.problem(folder / str(ids[0]), "the first (ego) agent has no frame YAML")
    for aid in ids[1:]:
        lacking = sorted(ego_ts - stamps[aid])
        if lacking:
            report.warn(folder / str(aid), f"lacks {len(lacking)} of the ego's frames "
                                           f"(first {lacking[0]:06d}); it is left out of those frames")
    for exc in reader.left_out(split, scenario):
        report.error(exc)
    return ids, stamps


def _camera_files(folder: Path) -> dict[int, set[int]]:
    """Timestamp -> camera numbers with an image file, from one listing of an agent folder."""
    out: dict[int, set[int]] = {}
    for p in folder.iterdir():
        m = _CAMERA_FILE.match(p.name)
        if m:
            out.setdefault(int(m.group(1)), set()).add(int(m.group(2)))
    return out


def _check_opv2v_agent(reader: OPV2VReader, split: str, scenario: str, aid: int, t: int,
                       camera_files: dict[int, set[int]], counts: SplitCounts, report: CheckReport) -> None:
    ypath = reader.frame_path(split, scenario, aid, t, ".yaml")
    meta = agent = None
    try:
        meta = read_yaml(ypath)
        agent = reader.load_agent(split, scenario, aid, t, load_points=False, load_images=False)
        counts.agent_frames += 1
        counts.agents.add(aid)
        counts.boxes += len(agent.boxes)
    except DataFormatError as exc:
        report.error(exc)
    pcd = reader.frame_path(split, scenario, aid, t, ".pcd")
    _check_pcd(pcd, counts, report, warn_empty=True)
    files = camera_files.get(t, set())
    keys = set(reader.camera_indices(meta)) if meta is not None else set()
    for i in sorted(files | keys):
        image = reader.frame_path(split, scenario, aid, t, f"_camera{i}.png")
        if i not in keys:
            if meta is not None:
                report.problem(image, f"image has no camera{i} calibration in {ypath.name}")
            continue
        if i not in files:
            report.warn(ypath, f"camera{i} has no image file (the agent has fewer cameras)")
            continue
        intrinsic = None
        try:
            if agent is not None:
                intrinsic = reader.camera_calibration(ypath, meta, i, agent.lidar_pose)[0]
            counts.cameras += 1
        except DataFormatError as exc:
            report.error(exc)
        size_check = None if intrinsic is None else partial(check_principal_point, image, ypath, f"camera{i}",
                                                            intrinsic)
        if report.quick:
            try:
                if size_check is not None:
                    size_check(image_size(image))  # the header alone: nothing is decoded
            except DataFormatError as exc:
                report.error(exc)
            continue
        try:
            shape = read_image(image, check_size=size_check).shape[:2]
            depth = reader.frame_path(split, scenario, aid, t, f"_camera{i}_depth.png")
            if present(depth) and read_depth_png(depth).shape != shape:
                report.problem(depth, f"depth map size differs from the image's {shape}")
        except DataFormatError as exc:
            report.error(exc)


def _check_pcd(pcd: Path, counts: SplitCounts, report: CheckReport, *, warn_empty: bool) -> None:
    """A frame's point cloud: absent is a warning; anything else under its name is read (``quick``: checked to be
    a regular file of a plausible size), and every failure is a problem naming it."""
    if not present(pcd):
        report.warn(pcd, "no point cloud file (the agent has no LiDAR in this frame)")
        return
    try:
        if report.quick:
            check_regular(pcd, "pcd")
            return
        n = len(read_pcd(pcd))
        counts.points += n
        if n == 0 and warn_empty:
            report.warn(pcd, "point cloud has no finite point")
    except DataFormatError as exc:
        report.error(exc)


# --------------------------------------------------------------------------------------------------- DAIR
def _check_dair(root: Path, report: CheckReport, max_frames: int | None, progress: bool) -> None:
    try:
        reader = DAIRReader(root, strict=False)
        index = reader.index()
    except DataFormatError as exc:
        report.error(exc)
        return
    for exc in reader.problems():
        report.error(exc)
    for split, scenarios in index.timestamps.items():
        counts = report.splits.setdefault(split, SplitCounts())
        counts.scenarios = len(scenarios)
        frames = [(s, t) for s, ts in scenarios.items() for t in ts]
        counts.frames = len(frames)
        for _, fid in tqdm(_select(frames, max_frames), desc=f"check {split}", unit="frame",
                           disable=not progress, leave=False):
            counts.checked += 1
            try:
                _check_dair_frame(reader, fid, counts, report)
            except DataFormatError as exc:
                report.error(exc)
            except OSError as exc:  # a name too long, an unreadable folder
                report.os_error(exc, root)


def _check_dair_frame(reader: DAIRReader, fid: int, counts: SplitCounts, report: CheckReport) -> None:
    p = reader.frame_paths(fid)
    calib_ok = True
    for key in ("veh_novatel_to_world", "veh_lidar_to_novatel", "inf_to_world"):
        try:
            read_calib(p[key])
        except DataFormatError as exc:
            report.error(exc)
            calib_ok = False
    if calib_ok:
        try:
            reader.poses(fid)
        except DataFormatError as exc:
            report.error(exc)
    try:
        counts.boxes += len(read_labels(p["coop_label"], world=True)[0])
    except DataFormatError as exc:
        report.error(exc)
    for side, agent_id, label in (("veh", 0, "veh_label"), ("inf", 1, "inf_label")):
        counts.agents.add(agent_id)
        counts.agent_frames += 1
        if not present(p[label]):
            report.warn(p[label], "no single-side label file")
        else:
            try:
                read_labels(p[label], world=False)
            except DataFormatError as exc:
                report.error(exc)
        _check_pcd(p[f"{side}_pcd"], counts, report, warn_empty=False)
        image = p[f"{side}_image"]
        if not present(image):
            report.warn(image, "no image file (the agent has no camera in this frame)")
            continue
        counts.cameras += 1
        intrinsic = p[f"{side}_intrinsic"]
        camera = None
        try:
            camera = read_intrinsic(intrinsic)
        except DataFormatError as exc:
            report.error(exc)
        try:
            read_calib(p[f"{side}_lidar_to_camera"])
        except DataFormatError as exc:
            report.error(exc)
        try:
            shape = image_size(image) if report.quick else read_image(image).shape
            if camera is not None:
                camera.check_image(intrinsic, shape)
        except DataFormatError as exc:
            report.error(exc)
