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
from typing import Any, cast

from avlogs.cli._common import add_verb, flags
from avlogs.errors import ConfigError
from avlogs.replay.run import MODES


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
    engines = ["replay", "closed-loop"]
    help_engine = "answer moves with the logged views, or fly them in the simulator"
    p.add_argument("--only-first", type=int, default=None, metavar="N", help="of each grid")
    p.add_argument("--engine", choices=engines, default="replay", help=help_engine)
    p.add_argument(
        "--motion-noise-px",
        type=float,
        default=0.0,
        metavar="SIGMA",
        help="closed loop: actuation noise per axis and move (image px)",
    )
    p.add_argument("--quiet", action="store_true")


def _floats(text: str, flag: str) -> tuple[float, ...]:
    try:
        return tuple(float(v) for v in text.split(",") if v.strip())
    except ValueError as err:
        raise ConfigError(f"{flag} must be numbers separated by commas, got {text!r}.") from err


def run(args: argparse.Namespace) -> int:
    """Replay every mode × threshold; write the results."""
    from avlogs.replay.controllers import ActiveConfig
    from avlogs.replay.engine import EpisodeConfig
    from avlogs.replay.experiment import Experiment, run_experiment
    from avlogs.replay.run import ReplayConfig

    thresholds = _floats(args.threshold, "--threshold")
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
        engine=args.engine,
        motion_noise_px=args.motion_noise_px,
        only_first=args.only_first,
    )
    experiment = Experiment(
        modes=cast(Any, tuple(m.strip() for m in args.mode.split(",") if m.strip())),
        thresholds=thresholds,
        sweep=_floats(args.sweep, "--sweep"),
        base=base,
        save_episodes=args.save_episodes,
    )
    names = "flights manifest root split checkpoint cache_dir workers threads"
    say = None if args.quiet else lambda text: print(text, file=sys.stderr)
    kwargs = flags(args, names) | {"progress": say}
    result = run_experiment(args.run, experiment, args.out, **kwargs)
    if result.episodes:
        _record(list(result.episodes), result.out / "episodes" / "episodes.rrd", args.quiet)
    g = result.results.groupby(["mode", "threshold"], sort=False)
    summary = g.agg(
        episodes=("correct", "size"),
        accuracy=("correct", "mean"),
        decided=("decided", "mean"),
        moves=("moves", "mean"),
    )
    print(summary.to_string(float_format=lambda v: f"{v:.3f}"))
    print(f"results in {result.out / 'results.parquet'}")
    return 0


def _record(paths: list[Any], out: Any, quiet: bool) -> None:
    """A rerun recording of the saved episodes (skipped, with a warning, without rerun)."""
    from avlogs.errors import ViewError
    from avlogs.viz import record_flights

    def warn(text: str) -> None:
        print(f"warning: {text}", file=sys.stderr)

    try:
        record_flights(paths, out, warn=None if quiet else warn)
    except ViewError as err:
        warn(f"no rerun recording of the episodes: {err}")
