"""``avlogs pipeline --preset demo --out runs/demo``: the whole experiment in one command.

Stages: simulate (or regenerate the committed manifest) → train → offline eval →
passive / active / random / oracle replays (with an active threshold sweep) → report →
a rerun recording of a few episodes. Each stage runs the same code as its own verb and
records a marker ``OUT/.stages/NAME.json`` holding the key of its inputs; a rerun skips
every stage whose marker matches and whose outputs exist, so an interrupted pipeline
resumes where it stopped (training itself resumes from its last complete epoch).
"""

from __future__ import annotations

import argparse
import hashlib
import json
import sys
import time
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path
from typing import Any, Final

from avlogs.cli._common import add_verb
from avlogs.errors import ConfigError
from avlogs.io.atomic import write_atomic

#: Pipeline presets: the dataset, training and replay settings of each.
PIPELINE_PRESETS: Final[dict[str, dict[str, Any]]] = {
    "tiny": {
        "dataset": "preset",
        "episodes_per_grid": 10,
        "threshold": 0.9,
        "sweep": (0.5, 0.7, 0.9),
        "save_episodes": 2,
        "bootstrap": 200,
    },
    "demo": {
        "dataset": "manifest",
        "episodes_per_grid": 100,
        "threshold": 0.9,
        "sweep": (0.5, 0.6, 0.7, 0.8, 0.9, 0.95),
        "save_episodes": 3,
        "bootstrap": 2000,
    },
    "paper": {
        "dataset": "preset",
        "episodes_per_grid": 200,
        "threshold": 0.9,
        "sweep": (0.5, 0.7, 0.8, 0.9, 0.95, 0.99),
        "save_episodes": 5,
        "bootstrap": 2000,
    },
}

#: The committed definition of the demo dataset, relative to the repository root.
DEMO_MANIFEST: Final = Path(__file__).resolve().parents[2] / "data" / "manifest.yaml"


def add_parser(sub: Any) -> None:
    """Register the ``pipeline`` verb."""
    p = add_verb(
        sub,
        "pipeline",
        "simulate → train → evaluate → replay → report, resumable",
        __doc__,
    )
    p.add_argument("--preset", choices=sorted(PIPELINE_PRESETS), default="demo")
    p.add_argument("--out", default=None, help="output folder (default: runs/PRESET)")
    p.add_argument(
        "--manifest",
        default=None,
        help="dataset manifest to regenerate (demo default: the committed data/manifest.yaml)",
    )
    p.add_argument("--seed", type=int, default=0, help="dataset seed (preset datasets)")
    p.add_argument("--workers", type=int, default=2, help="processes for simulation/replay")
    p.add_argument("--threads", type=int, default=1, help="torch threads for training")
    p.add_argument("--no-view", action="store_true", help="skip the rerun recording")
    p.add_argument("--quiet", action="store_true")


@dataclass
class _Ctx:
    out: Path
    quiet: bool

    def log(self, text: str) -> None:
        if not self.quiet:
            print(f"pipeline: {text}", file=sys.stderr, flush=True)


def _key(parts: dict[str, Any]) -> str:
    return hashlib.sha256(json.dumps(parts, sort_keys=True, default=str).encode()).hexdigest()[:16]


def _stage(
    ctx: _Ctx, name: str, key: dict[str, Any], outputs: list[Path], work: Callable[[], None]
) -> None:
    marker = ctx.out / ".stages" / f"{name}.json"
    k = _key(key)
    if marker.exists() and all(p.exists() for p in outputs):
        try:
            if json.loads(marker.read_text()).get("key") == k:
                ctx.log(f"{name}: done already (skipped)")
                return
        except ValueError:
            pass  # a damaged marker: redo the stage
    ctx.log(f"{name}: running")
    t0 = time.time()
    work()
    record = {"key": k, "inputs": key, "seconds": round(time.time() - t0, 1)}
    write_atomic(marker, json.dumps(record, default=str))
    ctx.log(f"{name}: done in {time.time() - t0:.0f} s")


def _verb(argv: list[str]) -> None:
    from avlogs.cli.main import run_verb

    run_verb(argv)


def run(args: argparse.Namespace) -> int:
    """Run (or resume) every stage; print where the report is."""
    preset = PIPELINE_PRESETS[args.preset]
    out = Path(args.out or f"runs/{args.preset}")
    ctx = _Ctx(out, args.quiet)
    q = ["--quiet"] if args.quiet else []
    data = out / "data"
    manifest = args.manifest
    if manifest is None and preset["dataset"] == "manifest":
        manifest = str(DEMO_MANIFEST)
    if manifest is not None and not Path(manifest).exists():
        raise ConfigError(f"Manifest {manifest} does not exist; pass --manifest or a --preset.")
    if manifest is not None:
        sim = ["simulate", "--manifest", manifest, "--out", str(data)]
        used_manifest = Path(manifest)
        sim_key: dict[str, Any] = {"manifest": Path(manifest).read_text()}
    else:
        sim = ["simulate", "--preset", args.preset, "--seed", str(args.seed), "--out", str(data)]
        used_manifest = data / "manifest.yaml"
        sim_key = {"preset": args.preset, "seed": args.seed}
    _stage(
        ctx,
        "simulate",
        sim_key,
        [data],
        lambda: _verb([*sim, "--workers", str(args.workers), *q]),
    )
    run_dir = out / "run"
    train_key = {**sim_key, "preset": args.preset}
    _stage(
        ctx,
        "train",
        train_key,
        [run_dir / "checkpoints" / "best.json"],
        lambda: _verb(
            [
                "train",
                "--manifest",
                str(used_manifest),
                "--root",
                str(data),
                "--out",
                str(run_dir),
                "--preset",
                args.preset,
                "--threads",
                str(args.threads),
                *(["--resume"] if (run_dir / "config.json").exists() else []),
                *q,
            ]
        ),
    )
    _stage(
        ctx,
        "eval",
        train_key,
        [run_dir / "eval_offline" / "offline.json"],
        lambda: _verb(["eval", "--mode", "offline", "--run", str(run_dir), *q]),
    )
    replay_dir = out / "replay"
    sweep = ",".join(str(t) for t in preset["sweep"] if t != preset["threshold"])
    replay_key = {
        **train_key,
        "episodes": preset["episodes_per_grid"],
        "threshold": preset["threshold"],
        "sweep": sweep,
    }
    _stage(
        ctx,
        "replay",
        replay_key,
        [replay_dir / "results.parquet"],
        lambda: _verb(
            [
                "replay",
                "--run",
                str(run_dir),
                "--manifest",
                str(used_manifest),
                "--root",
                str(data),
                "--out",
                str(replay_dir),
                "--mode",
                "passive,active,random,oracle",
                "--threshold",
                str(preset["threshold"]),
                "--sweep",
                sweep,
                "--episodes-per-grid",
                str(preset["episodes_per_grid"]),
                "--workers",
                str(args.workers),
                "--save-episodes",
                str(preset["save_episodes"]),
                *q,
            ]
        ),
    )
    report_dir = out / "report"
    _stage(
        ctx,
        "report",
        replay_key,
        [report_dir / "report.html"],
        lambda: _verb(
            [
                "report",
                str(replay_dir),
                "--out",
                str(report_dir),
                "--bootstrap",
                str(preset["bootstrap"]),
                "--title",
                f"avlogs {args.preset} pipeline",
            ]
        ),
    )
    if not args.no_view:
        episodes = sorted((replay_dir / "episodes").glob("*-active-*.mcap"))
        if episodes:
            _stage(
                ctx,
                "view",
                replay_key,
                [report_dir / "episodes.rrd"],
                lambda: _verb(
                    ["view", *map(str, episodes), "--out", str(report_dir / "episodes.rrd"), *q]
                ),
            )
    print(
        f"report: {report_dir / 'report.html'} (and report.md); recording: "
        f"{report_dir / 'episodes.rrd'}"
    )
    return 0
