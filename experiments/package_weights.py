"""Package a trained run's weights with its validation-chosen operating point stored in them.

    .venv/bin/python experiments/package_weights.py RUN_OR_WEIGHTS OUT.safetensors \
        [--operating-point SWEEP/chosen.yaml] [KEY=VALUE ...]

``RUN_OR_WEIGHTS``: a run folder, a checkpoint folder or a ``.safetensors`` (then the config it carries). A
packaged ``.safetensors`` carries the resolved experiment config it evaluates with (``bm2cp eval FILE`` builds
the model from it). This script writes the run's chosen weights (best checkpoint, else last) to ``OUT`` with that
config changed by the operating point that ``experiments/comm_sweep.py`` chose on validation (its
``chosen.yaml``: ``key`` (one key or a list, all set to ``value``)) and any further ``KEY=VALUE``, so that a
plain ``bm2cp eval OUT --split test`` reproduces the table's row at the chosen point. The weights are loaded
strictly into the model that the new config builds before anything is written (an operating point must not
change the architecture), ``OUT`` must not exist, and the metadata also records the operating point
(``operating_point``: its ``KEY=VALUE`` list; ``overrides``: the others) and the source checkpoint. Only the model's weights are copied:
never the optimiser state.
"""

from __future__ import annotations

import argparse
import sys
import tempfile
from pathlib import Path

import yaml
from safetensors.torch import load_file, save_file

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from bm2cp.engine import builders  # noqa: E402
from bm2cp.engine.checkpoint import load_model_weights, read_model_metadata, resolve_checkpoint  # noqa: E402
from bm2cp.engine.experiment import load_experiment, resolved_yaml  # noqa: E402
from bm2cp.errors import BM2CPError  # noqa: E402


def operating_point(chosen: Path) -> list[str]:
    """``KEY=VALUE`` overrides from a ``comm_sweep.py`` ``chosen.yaml``."""
    data = yaml.safe_load(chosen.read_text())
    if not isinstance(data, dict) or "key" not in data or "value" not in data:
        raise SystemExit(f"package_weights: {chosen}: not a comm_sweep chosen.yaml (needs 'key' and 'value')")
    keys = data["key"] if isinstance(data["key"], list) else [data["key"]]
    return [f"{k}={data['value']}" for k in keys]


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("run", type=Path)
    p.add_argument("out", type=Path)
    p.add_argument("overrides", nargs="*", metavar="KEY=VALUE")
    p.add_argument("--operating-point", type=Path, help="comm_sweep.py's chosen.yaml")
    args = p.parse_intermixed_args(argv)
    if args.out.exists():
        p.error(f"{args.out}: exists; packaging never writes over a file")
    chosen = operating_point(args.operating_point) if args.operating_point else []
    point = chosen + list(args.overrides)
    try:
        weights, run = resolve_checkpoint(args.run)
        if run is not None or args.run.is_dir():
            cfg = load_experiment((run or args.run) / "config.yaml", point)
        else:  # a packaged file: the config it carries
            with tempfile.TemporaryDirectory() as tmp:
                stored = Path(tmp) / "config.yaml"
                stored.write_text(read_model_metadata(weights)["config"])
                cfg = load_experiment(stored, point)
        model = builders.build_model(cfg)
        load_model_weights(model, weights, model_name=cfg.model.name)  # strict: the same architecture
        meta = dict(read_model_metadata(weights))
    except BM2CPError as exc:
        print(f"package_weights: error: {exc}", file=sys.stderr)
        return 2
    meta.update(config=resolved_yaml(cfg), operating_point=" ".join(chosen), overrides=" ".join(args.overrides),
                source=str(weights))
    args.out.parent.mkdir(parents=True, exist_ok=True)
    tmp = args.out.with_name(args.out.name + ".tmp")
    save_file(load_file(str(weights)), str(tmp), metadata=meta)
    tmp.replace(args.out)
    print(f"wrote {args.out} ({cfg.model.name}, operating point: {' '.join(chosen) or 'as trained'})")
    return 0


if __name__ == "__main__":
    sys.exit(main())
