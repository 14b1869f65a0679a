"""Simulator throughput: agent-frames per second and peak memory, for `opv2v-lite` and `opv2v`.

Each measurement runs in a fresh subprocess (so peak RSS is its own): it builds one scenario, renders
``--frames`` frames (the first, which pays for imports and scene set-up, is timed separately), and reports
agent-frames/s for sensing alone and for sensing + writing the OPV2V files, and the process CPU time per
agent-frame (sensing + writing; less sensitive than wall time to other jobs on the machine). With ``--workers 2`` it also times
`bm2cp simulate` end to end on two scenarios with two processes (the 2-core case).

    .venv/bin/python benchmarks/bench_sim.py [--frames 6] [--presets opv2v-lite opv2v] [--workers 2]

Targets (issue): opv2v-lite >= 10 agent-frames/s, opv2v >= 2 agent-frames/s on the 2-core machine.
"""

from __future__ import annotations

import argparse
import json
import os
import resource
import subprocess
import sys
import tempfile
import time


def _measure(preset: str, frames: int, seed: int) -> dict:
    from bm2cp.data.opv2v import OPV2VWriter
    from bm2cp.sim.config import load_sim_config
    from bm2cp.sim.scenario import ScenarioSimulator, make_spec

    cfg = load_sim_config(preset)
    t0 = time.perf_counter()
    sim = ScenarioSimulator(cfg=cfg, spec=make_spec(seed, "train", 0, frames + 1))
    setup = time.perf_counter() - t0
    it = sim.frames()
    first = next(it)
    n_agents = len(first.frame.agents)
    sense, write, agent_frames, cpu = 0.0, 0.0, 0, 0.0
    with tempfile.TemporaryDirectory() as tmp:
        writer = OPV2VWriter(tmp, pcd_encoding=cfg.pcd_encoding)
        while True:
            t, c = time.perf_counter(), time.process_time()
            try:
                sf = next(it)
            except StopIteration:
                break
            t1 = time.perf_counter()
            writer.write_frame(sf.frame)
            t2 = time.perf_counter()
            cpu += time.process_time() - c
            sense += t1 - t
            write += t2 - t1
            agent_frames += len(sf.frame.agents)
    rays = sum(c.width * c.height for c in cfg.cameras)
    return {"preset": preset, "agents": n_agents, "agent_frames": agent_frames, "setup_s": round(setup, 2),
            "sense_agent_frames_per_s": round(agent_frames / sense, 2),
            "sense_write_agent_frames_per_s": round(agent_frames / (sense + write), 2),
            "cpu_s_per_agent_frame": round(cpu / agent_frames, 3),
            "peak_rss_mb": round(resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024, 1),
            "camera_rays_per_agent": rays,
            "lidar_rays_per_agent": cfg.lidar.channels * round(360 / cfg.lidar.azimuth_resolution)}


def _end_to_end(preset: str, frames: int, workers: int) -> dict:
    with tempfile.TemporaryDirectory() as tmp:
        cmd = [sys.executable, "-m", "bm2cp.cli", "simulate", "--preset", preset, "--out", tmp, "--scenarios",
               str(workers), "--frames", str(frames), "--workers", str(workers), "--no-progress", "--seed", "11"]
        t = time.perf_counter()
        subprocess.run(cmd, check=True, capture_output=True)
        wall = time.perf_counter() - t
        agent_frames = sum(1 for _, _, files in os.walk(tmp) for f in files if f.endswith(".yaml")
                           and f != "data_protocol.yaml" and "config" not in f)
    return {"preset": preset, "workers": workers, "wall_s": round(wall, 1), "agent_frames": agent_frames,
            "agent_frames_per_s_incl_setup": round(agent_frames / wall, 2)}


def main() -> int:
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--frames", type=int, default=6)
    p.add_argument("--presets", nargs="+", default=["opv2v-lite", "opv2v"])
    p.add_argument("--workers", type=int, default=0, help="also time `bm2cp simulate` with this many workers")
    p.add_argument("--seed", type=int, default=5)
    p.add_argument("--_child", default=None, help=argparse.SUPPRESS)
    args = p.parse_args()
    if args._child:
        print(json.dumps(_measure(args._child, args.frames, args.seed)))
        return 0
    print(f"load average before: {os.getloadavg()[0]:.2f} (2 cores; other jobs slow every figure down)")
    for preset in args.presets:
        out = subprocess.run([sys.executable, __file__, "--_child", preset, "--frames", str(args.frames),
                              "--seed", str(args.seed)], check=True, capture_output=True, text=True)
        r = json.loads(out.stdout.strip().splitlines()[-1])
        print(f"{preset:12s} agents {r['agents']}  sensing {r['sense_agent_frames_per_s']:6.2f} agent-frames/s  "
              f"sensing+writing {r['sense_write_agent_frames_per_s']:6.2f} /s  "
              f"({r['cpu_s_per_agent_frame']:.3f} CPU-s per agent-frame)  peak RSS {r['peak_rss_mb']:.0f} MB  "
              f"(scenario set-up {r['setup_s']} s, {r['camera_rays_per_agent']} camera + "
              f"{r['lidar_rays_per_agent']} LiDAR primary rays per agent)")
        if args.workers > 1:
            e = _end_to_end(preset, args.frames, args.workers)
            print(f"{preset:12s} bm2cp simulate --workers {e['workers']}: {e['agent_frames']} agent-frames in "
                  f"{e['wall_s']} s = {e['agent_frames_per_s_incl_setup']} agent-frames/s (set-up included)")
    print(f"load average after: {os.getloadavg()[0]:.2f}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
