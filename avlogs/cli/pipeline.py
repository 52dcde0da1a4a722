"""``avlogs pipeline --preset demo --out runs/demo``: the whole experiment in one command.

Stages: simulate (or regenerate the committed manifest) → per training seed (``--seeds``):
train → offline eval → replays of every mode from uniform starts (with an active
threshold sweep) and from near starts (the paper's protocol), each followed by
active-plus's settings chosen on the validation grids from that replay's settings
(:mod:`avlogs.replay.tune`) and active-plus replayed with them → the first episodes of
each grid flown in closed loop (first seed) → with ``--ablation``, the same for a model
trained on the centred free flights only → report (with the replay fidelity, the seeds'
spread and the ablation) → a rerun recording of a few episodes. Each stage runs the same
code as its own verb and records a marker ``OUT/.stages/NAME.json`` holding the key of
its inputs; a rerun skips every stage whose marker matches and whose outputs exist, so
an interrupted pipeline resumes where it stopped (training itself resumes from its last
complete epoch).
"""

from __future__ import annotations

import argparse
import contextlib
import json
import shutil
import sys
from dataclasses import asdict
from functools import partial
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
    seed_list,
)
from avlogs.cli.stages import (
    DEMO_MANIFEST,
    PIPELINE_PRESETS,
    Stages,
    marker_matches,
    run_stage,
    run_verb_in_process,
    stage_key,
)
from avlogs.errors import ConfigError
from avlogs.io.atomic import write_atomic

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
        "--seeds",
        type=seed_list,
        default=(0,),
        metavar="S1,S2,...",
        help="training seeds: one model per seed, each replayed; the report gives the mean"
        " and spread across them (default 0)",
    )
    p.add_argument(
        "--ablation",
        action="store_true",
        help="also train (first seed) on the centred free flights only and report beside"
        " the default training views",
    )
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


def _tune(
    ctx: Stages,
    name: str,
    key: dict[str, Any],
    run_dir: Path,
    manifest: Path,
    root: Path,
    replay_dir: Path,
    out: Path,
    cache: Path,
    shared: Executor,
) -> dict[str, Any]:
    """The tuning stage: active-plus's stopping rules and fusion, chosen on the
    manifest's validation grids (never the test grids) by
    :func:`~avlogs.replay.tune.choose_settings`, starting from the settings of the test
    replay in ``replay_dir``; write ``out`` (``tuning-STARTS.json``) and return it.

    A dataset without a validation split (the tiny preset) has nothing to tune on:
    ``out`` says so, and the stage is not marked done, so a rerun on a manifest that has
    validation grids by then tunes. A manifest that cannot be read, or has a validation
    split without grid scans, is an error (nothing is written)."""
    from avlogs.io.jsonutil import dumps_strict
    from avlogs.replay import tune

    flights = tune.load_validation_grids(manifest, root)
    base = tune.load_replay_base(replay_dir)
    if not flights:
        drop = "off" if base.active_plus.max_drop is None else base.active_plus.max_drop
        note = (
            f"{manifest} has no validation split: nothing to choose active-plus's settings"
            f" on; it runs on the test replay's own (--plus-min-strength"
            f" {base.active_plus.min_relative_strength}, --plus-max-drop {drop}, --fusion"
            f" {base.episode.fusion})."
        )
        record = tune.Tuning.untuned(base, note).to_dict()
        write_atomic(out, dumps_strict(record, indent=1))
        (ctx.out / ".stages" / f"{name}.json").unlink(missing_ok=True)
        ctx.log(f"{name}: nothing to tune ({manifest} has no validation split)")
        return record
    tune_key = {
        **key,
        "replay": base.to_dict(),
        "flights": [str(f) for f in flights],
        "fusions": list(tune.FUSIONS),
        "candidates": [asdict(c) for c in tune.DEFAULT_CANDIDATES],
    }

    def work() -> None:
        _start(shared)
        tuned = tune.choose_for_run(run_dir, flights, base, cache_dir=cache, workers=shared)
        write_atomic(out, dumps_strict(tuned.to_dict(), indent=1, default=str))

    run_stage(ctx, name, tune_key, [out], work)
    chosen: dict[str, Any] = json.loads(out.read_text())
    return chosen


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
    _start(shared)
    run_verb_in_process(argv)


def _start(shared: Executor) -> None:
    """Start a Ray executor (once; a local pool has nothing to start)."""
    start = getattr(shared, "start", None)
    if callable(start):
        start()


def _run_stages(args: argparse.Namespace, shared: Executor) -> tuple[Path, Path, Path]:
    preset = PIPELINE_PRESETS[args.preset]
    if args.ablation and not preset.get("ablation_flights"):
        raise ConfigError(
            f"--ablation needs a preset whose training flights come in two kinds (demo);"
            f" {args.preset!r} has one. Drop --ablation or use --preset demo."
        )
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
    results: list[Path] = []
    first: dict[str, Path] = {}
    arms = [(sd, str(preset.get("variant", "default")), None) for sd in args.seeds]
    if args.ablation:
        arms.append((args.seeds[0], "centred", preset["ablation_flights"]))
    for n, (sd, variant, pattern) in enumerate(arms):
        tag = "" if n == 0 else (f"-seed{sd}" if pattern is None else f"-{variant}")
        run_dir = out / f"run{tag}"
        train_key = {**sim_key, "preset": args.preset, "train_seed": sd, "variant": variant}
        # A run folder is resumed only when it was started on these inputs (its stamp,
        # written before training); one trained or begun on others starts afresh.
        stamp = run_dir / ".pipeline-train-key"
        key = stage_key(train_key)
        if not marker_matches(ctx, f"train{tag}", train_key) and run_dir.exists():
            started = stamp.read_text() if stamp.is_file() else None
            if started != key:
                shutil.rmtree(run_dir)
        if not run_dir.exists():
            write_atomic(stamp, key)
        resume = ["--resume"] if (run_dir / "config.json").exists() else []
        train = _argv("train", "--manifest", used_manifest, "--root", data, "--out", run_dir)
        train += _argv("--preset", args.preset, "--threads", args.threads, "--seed", sd)
        train += ["--variant", variant]
        if pattern is not None:
            train += ["--train-flights", pattern]
        best = run_dir / "checkpoints" / "best.json"
        run_stage(
            ctx,
            f"train{tag}",
            train_key,
            [best],
            partial(run_verb_in_process, [*train, *resume, *q]),
        )
        evaluate = ["eval", "--mode", "offline", "--run", str(run_dir), *q]
        offline = run_dir / "eval_offline" / "offline.json"
        run_stage(ctx, f"eval{tag}", train_key, [offline], partial(run_verb_in_process, evaluate))
        for starts in ("uniform", "near"):
            name = "replay" + ("" if starts == "uniform" else f"-{starts}") + tag
            replay_dir = out / name
            sweep = preset["sweep"] if starts == "uniform" else ()
            sweep_text = ",".join(str(t) for t in sweep if t != preset["threshold"])
            replay_key = {
                **train_key,
                "episodes": preset["episodes_per_grid"],
                "threshold": preset["threshold"],
                "sweep": sweep_text,
                "starts": starts,
            }
            common = _argv("--run", run_dir, "--manifest", used_manifest, "--root", data)
            common += _argv("--threshold", preset["threshold"], "--workers", args.workers)
            common += _argv("--episodes-per-grid", preset["episodes_per_grid"], "--starts", starts)
            common += [*_argv("--cache-dir", out / "cache"), *ex, *q]
            # The paper's modes and the bounds decide on the current view (the paper).
            replay = _argv("replay", *common, "--out", replay_dir)
            replay += _argv("--mode", "passive,active,random,oracle")
            replay += _argv("--sweep", sweep_text) if sweep_text else []
            if n == 0 and starts == "uniform":
                replay += _argv("--save-episodes", preset["save_episodes"])
            table = replay_dir / "results.parquet"
            run_stage(ctx, name, replay_key, [table], partial(_on_executor, shared, replay))
            # active-plus's settings, chosen on the validation grids for these starts
            # from that replay's own settings (so only what is tuned differs).
            tuned = _tune(
                ctx,
                f"tune-{starts}{tag}",
                train_key,
                run_dir,
                used_manifest,
                data,
                replay_dir,
                out / f"tuning-{starts}{tag}.json",
                out / "cache",
                shared,
            )
            plus, fusion = tuned["chosen"], tuned["fusion"]
            drop = "off" if plus["max_drop"] is None else plus["max_drop"]
            # active-plus, with its stopping rules and fusion as chosen on validation.
            plus_dir = out / name.replace("replay", "replay-plus", 1)
            plus_run = _argv("replay", *common, "--out", plus_dir, "--mode", "active-plus")
            plus_run += _argv("--plus-min-strength", plus["min_relative_strength"])
            plus_run += _argv("--plus-max-drop", drop, "--fusion", fusion)
            plus_key = {**replay_key, "sweep": "", "active_plus": plus, "fusion": fusion}
            plus_table = plus_dir / "results.parquet"
            run_stage(
                ctx, plus_dir.name, plus_key, [plus_table], partial(_on_executor, shared, plus_run)
            )
            results.append(plus_dir)
            results.append(replay_dir)
            first.setdefault(starts, replay_dir)
    # The first episodes of each grid flown in closed loop: the report's replay fidelity.
    run_dir = out / "run"
    replay_key = {**sim_key, "preset": args.preset, "train_seed": args.seeds[0]}
    flown_dir, k = out / "closed-loop", preset["closed_loop_episodes"]
    flown = _argv("replay", "--run", run_dir, "--manifest", used_manifest, "--root", data)
    flown += _argv(
        "--out", flown_dir, "--mode", "passive,active", "--threshold", preset["threshold"]
    )
    flown += _argv("--episodes-per-grid", preset["episodes_per_grid"], "--only-first", k)
    flown += [*_argv("--engine", "closed-loop", "--workers", args.workers), *ex, *q]
    flown_key = {**replay_key, "closed_loop_episodes": k, "episodes": preset["episodes_per_grid"]}
    flown_out = [flown_dir / "results.parquet"]
    run_stage(ctx, "closed-loop", flown_key, flown_out, lambda: _on_executor(shared, flown))
    report_dir = out / "report"
    title = f"avlogs {args.preset} pipeline"
    report = _argv("report", *results, flown_dir, "--out", report_dir)
    report += _argv("--bootstrap", preset["bootstrap"])
    report += ["--title", title]
    page = report_dir / "report.html"
    report_key = {**flown_key, "results": [str(r) for r in results], "arms": str(arms)}
    run_stage(ctx, "report", report_key, [page], lambda: run_verb_in_process(report))
    rrd = report_dir / "episodes.rrd"
    episodes = sorted((first["uniform"] / "episodes").glob("*-active-[0-9]*.mcap"))
    if not args.no_view and episodes:
        view = ["view", *map(str, episodes), "--out", str(rrd), *q]
        run_stage(ctx, "view", flown_key, [rrd], lambda: run_verb_in_process(view))
    return out, page, rrd
