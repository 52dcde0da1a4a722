"""How dense must a grid scan be? Replay against closed-loop flight at 60, 20 and 10 px.

For one test grid per class of the demo dataset (the committed manifest's first test grid
of each class: its object, scene and sensor), the same scene is logged as a grid scan at
each spacing (60, 20 and 10 px cells, i.e. 6, 2 and 1 paper steps), replayed (passive
and active, the demo's threshold and budget) and flown in closed loop from the same
start cells with the same seeds, without and with actuation noise. Per spacing it prints
the frames logged and the time to log and cache them, and per mode the accuracy under
each engine, their paired difference with a grid-resampled 95% interval, and the share
of episodes with the same final class. The CNN is a trained run's (default: the demo's,
``runs/demo/run`` from ``make demo``).

This is an experiment, minutes long, not part of ``make bench``'s default set: run
``.venv/bin/python benchmarks/fidelity.py [--run RUN] [--episodes N]`` (``--quick``:
a smoke run on tiny grids with an untrained CNN). Results: ``results/fidelity.json``
and the figure ``docs/fidelity.png``; ``docs/fidelity.md`` discusses them.
"""

from __future__ import annotations

import argparse
import json
import sys
import tempfile
import time
from dataclasses import replace
from pathlib import Path
from typing import Any

import torch

sys.path.insert(0, str(Path(__file__).resolve().parent))
from _harness import Row, print_table, results_dir, write_result

from avlogs.eval.fidelity import replay_fidelity
from avlogs.executor import make_executor
from avlogs.io import load_manifest, open_flight
from avlogs.io.manifest import embedded_manifest
from avlogs.models import CnnConfig, FastClassifier, build_model
from avlogs.models.runtime import single_thread
from avlogs.perception import PerceptionConfig
from avlogs.replay.engine import EpisodeConfig
from avlogs.replay.model import perceiver_from_run
from avlogs.replay.run import ReplayConfig, prepare_caches, replay
from avlogs.replay.views import ViewPerceiver
from avlogs.sim.flights import generate_flight
from avlogs.sim.presets import spec_from_entry
from avlogs.types import FlightKind

ROOT = Path(__file__).resolve().parents[1]


def _render(job: tuple[Any, str]) -> tuple[str, float]:
    spec, path = job
    t0 = time.perf_counter()
    generate_flight(spec, path)
    return path, time.perf_counter() - t0


def _grid_specs(manifest: Path, quick: bool) -> list[Any]:
    entries = [e for e in load_manifest(manifest).entries if e.kind is FlightKind.GRID_SCAN]
    first: dict[str, Any] = {}
    for e in entries:
        if e.split.value == "test" and e.label not in first:
            first[e.label] = spec_from_entry(e)
    specs = list(first.values())
    if quick:
        s = specs[0]
        return [replace(s, grid=replace(s.grid, extent_px=(60.0, 40.0)))]
    return specs


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("--quick", action="store_true", help="smoke run (tiny grids, random CNN)")
    ap.add_argument("--run", type=Path, default=ROOT / "runs" / "demo" / "run")
    ap.add_argument("--manifest", type=Path, default=embedded_manifest())
    ap.add_argument("--episodes", type=int, default=40, help="episodes per grid and mode")
    ap.add_argument("--noise-px", type=float, default=5.0, help="actuation noise σ (px)")
    ap.add_argument("--workers", type=int, default=2)
    ap.add_argument("--figure", type=Path, default=ROOT / "docs" / "fidelity.png")
    args = ap.parse_args()
    torch.set_num_threads(1)
    spacings = (60, 20) if args.quick else (60, 20, 10)
    episodes = 3 if args.quick else args.episodes
    if args.quick:
        model = build_model(CnnConfig(height_px=60, width_px=107), seed=0)
        perceiver = ViewPerceiver(FastClassifier(model), PerceptionConfig(), "random-seed-0")
    elif not (args.run / "config.json").is_file():
        sys.exit(f"error: no trained run at {args.run}; run `make demo` first or pass --run.")
    else:
        perceiver = perceiver_from_run(args.run)
    specs = _grid_specs(args.manifest, args.quick)
    executor = make_executor("local", args.workers, initializer=single_thread)
    base = ReplayConfig(
        episode=EpisodeConfig(threshold=0.9, budget=10), episodes_per_grid=episodes, seed=0
    )
    records: list[dict[str, Any]] = []
    rows: list[Row] = []
    with tempfile.TemporaryDirectory() as tmp:
        for spacing in spacings:
            grids = [
                replace(
                    s,
                    flight_id=f"{s.flight_id}-{spacing}px",
                    grid=replace(s.grid, step_multiple=spacing // 10),
                )
                for s in specs
            ]
            jobs = [(g, str(Path(tmp) / f"{g.flight_id}.mcap")) for g in grids]
            t0 = time.perf_counter()
            executor.map(_render, jobs)
            sim_s = time.perf_counter() - t0
            paths = [p for _, p in jobs]
            frames = sum(
                open_flight(p).summary.topic("/camera/image/compressed").count for p in paths
            )  # type: ignore[union-attr]
            t0 = time.perf_counter()
            cache = Path(tmp) / f"cache-{spacing}"
            prepare_caches(paths, perceiver, cache_dir=cache, workers=executor)
            cache_s = time.perf_counter() - t0
            by_id = {g.flight_id: g for g in grids}
            for mode in ("passive", "active"):
                cfg = replace(base, mode=mode)
                replayed, _ = replay(paths, perceiver, cfg, cache_dir=cache)
                for noise in (0.0, args.noise_px):
                    flown_cfg = replace(cfg, engine="closed-loop", motion_noise_px=noise)
                    t0 = time.perf_counter()
                    flown, _ = replay(paths, perceiver, flown_cfg, workers=executor, specs=by_id)
                    fly_s = time.perf_counter() - t0
                    (rec,) = replay_fidelity(replayed, flown, n_boot=1000)
                    rec |= {
                        "spacing_px": spacing,
                        "noise_px": noise,
                        "frames_logged": frames,
                        "simulate_s": sim_s,
                        "cache_s": cache_s,
                        "closed_loop_s": fly_s,
                    }
                    records.append(rec)
                    within = abs(rec["difference"]) <= 0.01
                    rows.append(
                        Row(
                            f"fidelity {mode} {spacing}-px grid, noise {noise:g} px:"
                            f" closed loop vs replay accuracy ({frames} frames logged)",
                            f"{100 * rec['closed_loop_accuracy']:.1f}%",
                            f"{100 * rec['replay_accuracy']:.1f}%",
                            None,
                            "|diff| <= 1 point",
                            within,
                        )
                    )
    print_table(rows, "fidelity")
    write_result("fidelity", rows, {"records": records, "episodes": episodes})
    out = results_dir() / "fidelity-records.json"
    out.write_text(json.dumps(records, indent=1))
    _figure(records, args.figure if not args.quick else Path(tempfile.mkdtemp()) / "f.png")
    for r in records:
        pct = {k: 100 * r[k] for k in ("replay_accuracy", "closed_loop_accuracy", "same_class")}
        diff = (
            f"{100 * r['difference']:+5.1f} ({100 * r['ci_low']:+.1f}..{100 * r['ci_high']:+.1f})"
        )
        print(
            f"{r['spacing_px']:>3} px  noise {r['noise_px']:>3g}  {r['mode']:<8}"
            f" replay {pct['replay_accuracy']:5.1f}%  closed {pct['closed_loop_accuracy']:5.1f}%"
            f"  diff {diff}  same class {pct['same_class']:5.1f}%"
            f"  end {r['end_divergence_px']:5.1f} px  frames {r['frames_logged']}"
            f"  sim {r['simulate_s']:.0f} s  cache {r['cache_s']:.0f} s"
            f"  flown {r['closed_loop_s']:.0f} s"
        )


def _figure(records: list[dict[str, Any]], path: Path) -> None:
    import matplotlib

    matplotlib.use("Agg", force=True)
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(figsize=(6.5, 4))
    for (mode, noise), marker in zip(
        sorted({(r["mode"], r["noise_px"]) for r in records}), "osD^", strict=False
    ):
        rs = sorted(
            (r for r in records if r["mode"] == mode and r["noise_px"] == noise),
            key=lambda r: r["spacing_px"],
        )
        x = [r["spacing_px"] for r in rs]
        y = [100 * r["difference"] for r in rs]
        lo = [100 * (r["difference"] - r["ci_low"]) for r in rs]
        hi = [100 * (r["ci_high"] - r["difference"]) for r in rs]
        ax.errorbar(
            x, y, yerr=[lo, hi], marker=marker, capsize=3, label=f"{mode}, noise {noise:g} px"
        )
    ax.axhspan(-1, 1, color="0.9", label="within 1 point")
    ax.axhline(0, color="0.5", lw=0.8)
    ax.set_xscale("log")
    ax.set_xticks([10, 20, 60], ["10", "20", "60"])
    ax.xaxis.set_minor_formatter(matplotlib.ticker.NullFormatter())
    ax.set_xlabel("grid spacing (px per cell)")
    ax.set_ylabel("replay − closed-loop accuracy (points)")
    ax.set_title("Replay fidelity against grid density")
    ax.legend(fontsize=8)
    fig.tight_layout()
    path.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(path, dpi=110)
    plt.close(fig)


if __name__ == "__main__":
    main()
