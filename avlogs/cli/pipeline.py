"""``avlogs pipeline --preset demo --out runs/demo``: the whole experiment in one command.

Stages: simulate (or regenerate the committed manifest) → train → offline eval →
passive / active / random / oracle replays (with an active threshold sweep) → the first
episodes of each grid flown in closed loop (passive, active) → report (with the replay
fidelity) → a rerun recording of a few episodes. Each stage runs the same code as its own verb and
records a marker ``OUT/.stages/NAME.json`` holding the key of its inputs; a rerun skips
every stage whose marker matches and whose outputs exist, so an interrupted pipeline
resumes where it stopped (training itself resumes from its last complete epoch).
"""

from __future__ import annotations

import argparse
import contextlib
import json
import sys
from pathlib import Path
from typing import TYPE_CHECKING, Any

from avlogs.cli._common import (
    add_executor_flags,
    add_verb,
    executor_from,
    in_path,
    integer,
    out_dir,
    seed,
)
from avlogs.cli.stages import (
    DEMO_MANIFEST,
    PIPELINE_PRESETS,
    Stages,
    run_stage,
    run_verb_in_process,
)
from avlogs.errors import ConfigError

if TYPE_CHECKING:
    from avlogs.executor import Executor


def add_parser(sub: Any) -> None:
    """Register the ``pipeline`` verb."""
    p = add_verb(
        sub,
        "pipeline",
        "simulate → train → evaluate → replay → report, resumable",
        __doc__,
    )
    p.add_argument(
        "--preset",
        choices=sorted(PIPELINE_PRESETS),
        default="demo",
        help="dataset size, training and replay settings (tiny: a minute; demo: the README's)",
    )
    p.add_argument(
        "--out",
        type=out_dir,
        default=None,
        metavar="DIR",
        help="output folder (default: runs/PRESET)",
    )
    p.add_argument(
        "--manifest",
        type=in_path,
        default=None,
        help="dataset manifest YAML to regenerate (demo default: the committed demo manifest)",
    )
    p.add_argument("--seed", type=seed, default=0, help="dataset seed (preset datasets)")
    p.add_argument(
        "--workers",
        type=integer(1, 256),
        default=2,
        help="tasks at once for simulation, the perception cache and closed loop",
    )
    add_executor_flags(p, "those tasks")
    p.add_argument("--threads", type=integer(1, 256), default=1, help="torch threads for training")
    p.add_argument("--no-view", action="store_true", help="skip the rerun recording")
    p.add_argument("--quiet", action="store_true", help="no progress lines")
    p.add_argument("--json", action="store_true", help="print where the outputs are as JSON")


def _argv(*parts: object) -> list[str]:
    return [str(p) for p in parts]


def run(args: argparse.Namespace) -> int:
    """Run (or resume) every stage; print where the report is."""
    # With --json, stdout holds the one JSON object: the stages' own lines go to stderr.
    quiet_stdout = contextlib.redirect_stdout(sys.stderr)
    with quiet_stdout if args.json else contextlib.nullcontext():
        out, page, rrd = _stages(args)
    if args.json:
        print(json.dumps({"out": str(out), "report": str(page), "recording": str(rrd)}))
    else:
        print(f"report: {page} (and report.md); recording: {rrd}")
    return 0


def _stages(args: argparse.Namespace) -> tuple[Path, Path, Path]:
    """Run (or resume) the stages; return the output folder, report page and recording."""
    # Built first, so bad executor flags are refused before any stage runs.
    with contextlib.closing(executor_from(args)) as shared:
        return _run_stages(args, shared)


def _on_executor(shared: Executor, argv: list[str]) -> None:
    """Run a verb whose tasks go to the executor. A Ray one is started (once) here, so
    every such stage's own executor shares it and its warm worker processes."""
    start = getattr(shared, "start", None)
    if callable(start):
        start()
    run_verb_in_process(argv)


def _run_stages(args: argparse.Namespace, shared: Executor) -> tuple[Path, Path, Path]:
    preset = PIPELINE_PRESETS[args.preset]
    out = Path(args.out or f"runs/{args.preset}")
    ctx = Stages(out, args.quiet)
    q = ["--quiet"] if args.quiet else []
    # Where tasks run is no input of a stage (results do not depend on it): not in keys.
    ex = ["--executor", args.executor]
    ex += ["--ray-address", args.ray_address] if args.ray_address is not None else []
    data = out / "data"
    manifest = args.manifest
    if manifest is None and preset["dataset"] == "manifest":
        manifest = str(DEMO_MANIFEST)
    if manifest is not None and not Path(manifest).exists():
        raise ConfigError(f"Manifest {manifest} does not exist; pass --manifest or a --preset.")
    if manifest is not None:
        sim = _argv("simulate", "--manifest", manifest, "--out", data)
        used_manifest = Path(manifest)
        sim_key: dict[str, Any] = {"manifest": Path(manifest).read_text()}
    else:
        sim = _argv("simulate", "--preset", args.preset, "--seed", args.seed, "--out", data)
        used_manifest = data / "manifest.yaml"
        sim_key = {"preset": args.preset, "seed": args.seed}
    sim += ["--workers", str(args.workers), *ex, *q]
    run_stage(ctx, "simulate", sim_key, [data], lambda: _on_executor(shared, sim))
    run_dir = out / "run"
    train_key = {**sim_key, "preset": args.preset}
    resume = ["--resume"] if (run_dir / "config.json").exists() else []
    train = _argv("train", "--manifest", used_manifest, "--root", data, "--out", run_dir)
    train += [*_argv("--preset", args.preset, "--threads", args.threads), *resume, *q]
    best = run_dir / "checkpoints" / "best.json"
    run_stage(ctx, "train", train_key, [best], lambda: run_verb_in_process(train))
    evaluate = ["eval", "--mode", "offline", "--run", str(run_dir), *q]
    offline = run_dir / "eval_offline" / "offline.json"
    run_stage(ctx, "eval", train_key, [offline], lambda: run_verb_in_process(evaluate))
    replay_dir = out / "replay"
    sweep = ",".join(str(t) for t in preset["sweep"] if t != preset["threshold"])
    replay_key = {
        **train_key,
        "episodes": preset["episodes_per_grid"],
        "threshold": preset["threshold"],
        "sweep": sweep,
    }
    replay = _argv("replay", "--run", run_dir, "--manifest", used_manifest, "--root", data)
    replay += _argv("--out", replay_dir, "--mode", "passive,active,random,oracle")
    replay += _argv("--threshold", preset["threshold"], "--sweep", sweep, "--workers", args.workers)
    replay += _argv("--episodes-per-grid", preset["episodes_per_grid"])
    replay += [*_argv("--save-episodes", preset["save_episodes"]), *ex, *q]
    results = replay_dir / "results.parquet"
    run_stage(ctx, "replay", replay_key, [results], lambda: _on_executor(shared, replay))
    # The first episodes of each grid flown in closed loop: the report's replay fidelity.
    flown_dir, k = out / "closed-loop", preset["closed_loop_episodes"]
    flown = _argv("replay", "--run", run_dir, "--manifest", used_manifest, "--root", data)
    flown += _argv(
        "--out", flown_dir, "--mode", "passive,active", "--threshold", preset["threshold"]
    )
    flown += _argv("--episodes-per-grid", preset["episodes_per_grid"], "--only-first", k)
    flown += [*_argv("--engine", "closed-loop", "--workers", args.workers), *ex, *q]
    flown_key = {**replay_key, "closed_loop_episodes": k}
    flown_out = [flown_dir / "results.parquet"]
    run_stage(ctx, "closed-loop", flown_key, flown_out, lambda: _on_executor(shared, flown))
    report_dir = out / "report"
    title = f"avlogs {args.preset} pipeline"
    report = _argv("report", replay_dir, flown_dir, "--out", report_dir)
    report += _argv("--bootstrap", preset["bootstrap"])
    report += ["--title", title]
    page = report_dir / "report.html"
    run_stage(ctx, "report", flown_key, [page], lambda: run_verb_in_process(report))
    rrd = report_dir / "episodes.rrd"
    episodes = sorted((replay_dir / "episodes").glob("*-active-*.mcap"))
    if not args.no_view and episodes:
        view = ["view", *map(str, episodes), "--out", str(rrd), *q]
        run_stage(ctx, "view", replay_key, [rrd], lambda: run_verb_in_process(view))
    return out, page, rrd
