"""``avlogs replay``: counterfactual episodes of controllers over logged grid scans.

Loads a trained run (``--run``), the test grids of a manifest (or ``--flights``), and
replays each mode (``--mode passive,active,random,oracle``) at each threshold
(``--threshold``; several for a sweep). Writes ``results.parquet`` (one row per episode)
and ``config.json`` (everything needed to reproduce) into ``--out``; with
``--save-episodes K``, K episodes per mode as flight logs under ``--out/episodes``.
"""

from __future__ import annotations

import argparse
import sys
from dataclasses import asdict, replace
from pathlib import Path
from typing import Any, cast

import pandas as pd

from avlogs._version import __version__
from avlogs.cli._common import add_verb
from avlogs.errors import ConfigError
from avlogs.io import load_manifest, manifest_root, open_flight, resolve_entry_path
from avlogs.models import load_run_config
from avlogs.replay.controllers import ActiveConfig
from avlogs.replay.engine import EpisodeConfig
from avlogs.replay.index import load_or_build_view_index
from avlogs.replay.model import perceiver_from_run
from avlogs.replay.results import save_results
from avlogs.replay.run import (
    MODES,
    GridReplay,
    Mode,
    ReplayConfig,
    prepare_caches,
    replay,
    save_episode,
)
from avlogs.types import FlightKind


def add_parser(sub: Any) -> None:
    """Register the ``replay`` verb."""
    p = add_verb(
        sub,
        "replay",
        "replay controllers (passive, active, random, oracle) over logged grid scans",
        __doc__,
    )
    p.add_argument("--run", required=True, help="a run folder made by `avlogs train`")
    p.add_argument("--checkpoint", default="best", help="best, last or a checkpoint path")
    p.add_argument("--manifest", default=None, help="manifest (default: the run's)")
    p.add_argument("--root", default=None, help="data root (default: the manifest's)")
    p.add_argument("--split", default="test", help="replay the grid scans of this split")
    p.add_argument("--flights", nargs="*", default=None, help="grid-scan files instead")
    p.add_argument("--out", required=True, help="results folder")
    p.add_argument("--mode", default="passive,active", help=f"comma list of {list(MODES)}")
    p.add_argument("--threshold", default="0.9", help="decision threshold(s), comma list")
    p.add_argument(
        "--sweep", default="", help="extra thresholds for the active mode only (comma list)"
    )
    p.add_argument("--episodes-per-grid", type=int, default=100)
    p.add_argument("--seed", type=int, default=0)
    p.add_argument("--budget", type=int, default=10, help="largest number of moves")
    p.add_argument("--step-px", type=float, default=10.0, help="one step in image pixels")
    p.add_argument("--off-grid", default="clamp", choices=["clamp", "stay", "nearest", "terminate"])
    p.add_argument("--fusion", default="none", choices=["none", "mean", "product"])
    p.add_argument("--axes", default="xy", choices=["xy", "x"])
    p.add_argument("--max-steps-per-move", type=int, default=10)
    p.add_argument("--no-ior", action="store_true", help="no inhibition of return")
    p.add_argument(
        "--first-frame-only",
        action="store_true",
        help="decide at the start cell on its first frame, not on all its frames fused",
    )
    p.add_argument("--start-max-px", type=float, default=None, help="start cells near centre")
    p.add_argument("--tolerance", type=float, default=0.3, help="view snap (spacings)")
    p.add_argument("--no-cache", action="store_true", help="perceive every step (slow)")
    p.add_argument("--cache-dir", default=None, help="perception cache (default: --out/cache)")
    p.add_argument("--workers", type=int, default=1)
    p.add_argument("--threads", type=int, default=1, help="torch threads per process")
    p.add_argument("--save-episodes", type=int, default=0, metavar="K")
    p.add_argument("--quiet", action="store_true")


def _floats(text: str, flag: str) -> list[float]:
    try:
        return [float(v) for v in text.split(",") if v.strip()]
    except ValueError as err:
        raise ConfigError(f"{flag} must be numbers separated by commas, got {text!r}.") from err


def grid_flights(manifest: str, root: str | None, split: str) -> list[Path]:
    """The grid-scan files of ``split`` in a manifest."""
    m = load_manifest(manifest)
    data_root = manifest_root(Path(manifest), m, None if root is None else Path(root))
    paths = [
        resolve_entry_path(data_root, e)
        for e in m.entries
        if e.kind is FlightKind.GRID_SCAN and e.split.value == split
    ]
    if not paths:
        raise ConfigError(
            f"Manifest {manifest} has no {split} grid scans; pass --split or --flights."
        )
    return paths


def run(args: argparse.Namespace) -> int:
    """Replay every mode × threshold; write the results."""
    import torch

    if args.threads < 1:
        raise ConfigError(f"--threads must be >= 1, got {args.threads}.")
    torch.set_num_threads(args.threads)
    names = [m.strip() for m in args.mode.split(",") if m.strip()]
    bad = [m for m in names if m not in MODES]
    if bad or not names:
        raise ConfigError(f"--mode {args.mode!r}: unknown {bad}; choose from {list(MODES)}.")
    modes = [cast(Mode, m) for m in names]
    thresholds = _floats(args.threshold, "--threshold")
    sweep = [v for v in _floats(args.sweep, "--sweep") if v not in thresholds]
    if not thresholds:
        raise ConfigError("--threshold needs at least one value, e.g. 0.9.")
    run_cfg = load_run_config(args.run)
    flights = (
        [Path(f) for f in args.flights]
        if args.flights
        else grid_flights(
            args.manifest or run_cfg["data"]["manifest"],
            args.root if args.manifest else (args.root or run_cfg["data"].get("root")),
            args.split,
        )
    )
    perceiver = perceiver_from_run(args.run, checkpoint=args.checkpoint)
    out = Path(args.out)
    cache = Path(args.cache_dir) if args.cache_dir else out / "cache"
    base = ReplayConfig(
        episode=EpisodeConfig(
            threshold=thresholds[0] if thresholds else 0.9,
            budget=args.budget,
            step_px=args.step_px,
            off_grid=args.off_grid,
            fusion=args.fusion,
            all_frames_at_start=not args.first_frame_only,
        ),
        active=ActiveConfig(
            axes=args.axes,
            max_steps_per_move=args.max_steps_per_move,
            inhibition_of_return=not args.no_ior,
        ),
        episodes_per_grid=args.episodes_per_grid,
        seed=args.seed,
        start_max_px=args.start_max_px,
        cache=not args.no_cache,
        tolerance=args.tolerance,
    )
    tables: list[pd.DataFrame] = []
    configs: list[ReplayConfig] = []
    grids_by_mode: dict[Mode, list[GridReplay]] = {}
    if base.cache:
        prepare_caches(
            flights,
            perceiver,
            tolerance=base.tolerance,
            cache_dir=cache,
            workers=args.workers,
            progress=None if args.quiet else lambda f: print(f"cached {f}", file=sys.stderr),
        )
    plan = [(m, t) for m in modes for t in thresholds]
    if "active" in modes:
        plan += [("active", t) for t in sweep]
    for mode, thr in plan:
        cfg = replace(base, mode=mode, episode=replace(base.episode, threshold=thr))
        configs.append(cfg)
        if not args.quiet:
            print(f"replay: {mode} at threshold {thr} on {len(flights)} grids", file=sys.stderr)
        workers = 1 if base.cache else args.workers  # cached replays are look-ups
        table, grids = replay(flights, perceiver, cfg, cache_dir=cache, workers=workers)
        tables.append(table)
        grids_by_mode.setdefault(mode, list(grids))
    results = pd.concat(tables, ignore_index=True)
    config = {
        "avlogs_version": __version__,
        "run": str(args.run),
        "checkpoint": args.checkpoint,
        "model_key": perceiver.model_key,
        "perceiver_key": perceiver.key,
        "perception": perceiver.config.to_dict(),
        "decode_scale": perceiver.decode_scale,
        "class_names": list(perceiver.class_names),
        "flights": [str(f) for f in flights],
        "modes": modes,
        "thresholds": thresholds,
        "sweep": sweep,
        "replay": [asdict(c) for c in configs],
    }
    save_results(out, results, config)
    if args.save_episodes > 0:
        saved = _save_episodes(
            out, flights, grids_by_mode, perceiver.class_names, base, args.save_episodes
        )
        _record(saved, out / "episodes" / "episodes.rrd", args.quiet)
    _print_summary(results)
    print(f"results in {out / 'results.parquet'}")
    return 0


def _save_episodes(
    out: Path,
    flights: list[Path],
    grids_by_mode: dict[Mode, list[GridReplay]],
    class_names: tuple[str, ...],
    base: ReplayConfig,
    count: int,
) -> list[Path]:
    """Write ``count`` episodes per mode (first threshold), round-robin over the grids."""
    folder = out / "episodes"
    folder.mkdir(parents=True, exist_ok=True)
    paths: list[Path] = []
    opened = [open_flight(f) for f in flights]
    indexes = [load_or_build_view_index(f, tolerance=base.tolerance) for f in opened]
    for mode, grids in grids_by_mode.items():
        order = [
            (k, i)
            for k in range(max(len(g.episodes) for g in grids))
            for i, g in enumerate(grids)
            if k < len(g.episodes)
        ]
        cfg = replace(base, mode=mode)
        for k, i in order[:count]:
            g = grids[i]
            path = folder / f"{g.flight_id}-{mode}-{k:04d}.mcap"
            save_episode(path, opened[i], indexes[i], g.episodes[k], class_names, cfg, k)
            paths.append(path)
    return paths


def _record(paths: list[Path], out: Path, quiet: bool) -> None:
    """A rerun recording of the saved episodes (skipped, with a warning, without rerun)."""
    from avlogs.errors import ViewError
    from avlogs.viz import record_flights

    def warn(text: str) -> None:
        print(f"warning: {text}", file=sys.stderr)

    try:
        record_flights(paths, out, warn=None if quiet else warn)
    except ViewError as err:
        warn(f"no rerun recording of the episodes: {err}")


def _print_summary(results: pd.DataFrame) -> None:
    g = results.groupby(["mode", "threshold"], sort=False)
    summary = g.agg(
        episodes=("correct", "size"),
        accuracy=("correct", "mean"),
        decided=("decided", "mean"),
        moves=("moves", "mean"),
    )
    print(summary.to_string(float_format=lambda v: f"{v:.3f}"))
