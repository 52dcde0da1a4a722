"""The paper's exact lattice: one 89 x 53 = 4,717-cell grid scan per class, end to end.

The ``paper`` preset's grid scans at ``step_multiple=1`` (one cell per 10-px paper step
over +-440 x +-260 px; docs/sim.md): the first grid-scan entry of each class in
``build_preset("paper", 0)`` (its object, scene and sensor, masks included) with the
lattice made exact, rendered with ``generate_flight`` on the executor. Each grid's view
index and perception cache are built (the paper's CNN at the default 120x214 input with
random weights — speed does not depend on them — behind the real perception pipeline,
``ViewPerceiver`` / ``build_perception_table``), then replayed (passive and active).

Figures: render cost per cell (one frame per cell; ms per frame in one process), view
index and perception-cache cost per cell, the cached replay's marginal cost per episode
on the demo's 13 x 7 = 91-cell lattice (the same scene, 60-px cells) vs the 4,717-cell
one (target <= 1.5x: flat in the grid's size; per episode for passive, per step for
active, whose episodes take about twice the steps on the finer lattice), the replay's
fixed cost per call, and the peak memory (``VmHWM``) of a fresh process that loads the
largest 4,717-cell flight's view index and perception cache and replays on it, beside a
bound derived from what it must hold (the imports floor, the replay's own
working set measured on the 91-cell grid, and the index and cache of the extra views as
measured in memory): it must not grow with the flight file (the frames are never held).

Rendered grids are kept between runs in ``results/paper_lattice-grids/`` (a folder that
ignores itself in git; ``--grids DIR`` for another), one ``.mcap`` per spec, named by a
hash of the spec and the simulator's version, with the seconds it took to render beside
it (``.render.json``): a run that finds them reuses them and reports the render cost
recorded then. ``--quick`` (the smoke test of ``make test``) runs the same pipeline on an
11 x 7-cell lattice of one class and a 5 x 3 one, into the harness's results folder.

It is part of ``make bench``: the first run takes ~22 min on 2 cores, 19 of them
rendering the five grids (23,585 frames with masks, 1.1 GB, kept for later runs); a run
that finds them cached ~2 min. Alone: ``.venv/bin/python benchmarks/paper_lattice.py
[--workers 2] [--episodes 200]`` or ``benchmarks/run_all.py paper_lattice``. Results:
``results/paper_lattice.json``; docs/sim.md quotes them.
"""

from __future__ import annotations

import argparse
import contextlib
import hashlib
import json
import os
import subprocess
import sys
import tempfile
import time
import tracemalloc
from collections.abc import Iterator
from dataclasses import asdict, replace
from pathlib import Path
from typing import Any

import torch

sys.path.insert(0, str(Path(__file__).resolve().parent))
from _harness import Row, interleave, median, print_table, results_dir, write_result

import avlogs.replay.index as index_module
from avlogs.executor import make_executor
from avlogs.io import open_flight
from avlogs.models import CnnConfig, FastClassifier, build_model
from avlogs.models.runtime import single_thread
from avlogs.perception import PerceptionConfig
from avlogs.replay.engine import EpisodeConfig
from avlogs.replay.index import ViewIndex, index_path, load_or_build_view_index
from avlogs.replay.run import ReplayConfig, replay
from avlogs.replay.views import PerceptionTable, ViewPerceiver, load_or_build_table
from avlogs.sim.flight_config import GENERATOR, SIM_VERSION, FlightSpec, GridScanConfig
from avlogs.sim.flights import generate_flight
from avlogs.sim.presets import build_preset, spec_from_entry
from avlogs.types import DEFAULT_CLASSES, FlightKind

HERE = Path(__file__).resolve().parent
#: The paper's lattice and the demo's, as changes to the paper preset's grid config.
PAPER_LATTICE: dict[str, Any] = {"step_multiple": 1}
DEMO_LATTICE: dict[str, Any] = {"step_multiple": 6, "extent_px": (360.0, 200.0)}  # 13 x 7
#: --quick: the same pipeline on 11 x 7 and 5 x 3 cells of one class.
QUICK_LATTICE: dict[str, Any] = {"step_multiple": 1, "extent_px": (50.0, 30.0)}
QUICK_SMALL: dict[str, Any] = {"step_multiple": 6, "extent_px": (120.0, 60.0)}
#: The demo's replay settings (docs/demo.md): threshold 0.9, 10 moves.
EPISODE = EpisodeConfig(threshold=0.9, budget=10)
#: Fixed allowance of the memory bound: allocator slack and pandas/MCAP temporaries.
SLACK_MB = 16.0
MODEL_KEY = "random-seed-0"

#: The measured process: ``imports`` (the floor) or ``replay FLIGHT CACHE EPISODES``.
CHILD = """
import sys
sys.path.insert(0, sys.argv[1])
import paper_lattice
paper_lattice.child_main(sys.argv[2:])
"""


# -- specs and the grid cache ------------------------------------------------------------


def preset_grids() -> dict[str, FlightSpec]:
    """The first grid scan of each class of the ``paper`` preset (seed 0), as it has them."""
    first: dict[str, FlightSpec] = {}
    for e in build_preset("paper", 0).entries:
        if e.kind is FlightKind.GRID_SCAN and e.label not in first:
            first[e.label] = spec_from_entry(e)
    return {c: first[c] for c in DEFAULT_CLASSES if c in first}


def paper_specs(quick: bool) -> tuple[list[FlightSpec], FlightSpec]:
    """The exact-lattice grids (one per class; quick: the mug's, small) and the mug's
    grid on the demo's 13 x 7 lattice (quick: 5 x 3), the same scene."""
    grids = preset_grids()
    if quick:
        mug = grids["mug"]
        return [relattice(mug, QUICK_LATTICE, "quick")], relattice(mug, QUICK_SMALL, "quick-small")
    big = [relattice(s, PAPER_LATTICE, "10px") for s in grids.values()]
    return big, relattice(grids["mug"], DEMO_LATTICE, "60px")


def relattice(spec: FlightSpec, change: dict[str, Any], tag: str) -> FlightSpec:
    """``spec`` with its grid config changed (same object, scene and sensor)."""
    assert spec.grid is not None
    grid: GridScanConfig = replace(spec.grid, **change)
    return replace(spec, flight_id=f"{spec.flight_id}-{tag}", grid=grid)


def spec_key(spec: FlightSpec) -> str:
    """Names a rendered grid: the spec and the simulator's version (same key, same bytes)."""
    text = json.dumps(
        {"spec": asdict(spec), "generator": GENERATOR, "version": SIM_VERSION},
        sort_keys=True,
        default=str,
    )
    return hashlib.sha256(text.encode()).hexdigest()[:16]


def grid_path(folder: Path, spec: FlightSpec) -> Path:
    return folder / f"{spec.flight_id}-{spec_key(spec)}.mcap"


def _render(job: tuple[FlightSpec, str]) -> float:
    spec, path = job
    t0 = time.perf_counter()
    generate_flight(spec, path)
    return time.perf_counter() - t0


def ensure_grids(specs: list[FlightSpec], folder: Path, workers: int) -> dict[str, Any]:
    """Render the grids not in ``folder`` yet; return each grid's render record."""
    folder.mkdir(parents=True, exist_ok=True)
    ignore = folder / ".gitignore"
    if not ignore.exists():  # hundreds of MB of flights: never to be committed
        ignore.write_text("# rendered grids of benchmarks/paper_lattice.py\n*\n")
    todo = [s for s in specs if not grid_path(folder, s).exists()]
    todo.sort(key=lambda s: -s.frame_count)  # longest first: fewer idle workers at the end
    wall = None
    if todo:
        frames = sum(s.frame_count for s in todo)
        print(f"rendering {len(todo)} grids ({frames:,} frames, {workers} workers)", flush=True)

        def done(i: int, seconds: float) -> None:
            s = todo[i]
            record = {
                "flight_id": s.flight_id,
                "frames": s.frame_count,
                "seconds": seconds,
                "workers": workers,
                "date": time.strftime("%Y-%m-%d %H:%M:%S"),
            }
            grid_path(folder, s).with_suffix(".render.json").write_text(json.dumps(record))
            print(f"  {s.flight_id}: {seconds:.0f} s", flush=True)

        executor = make_executor("local", workers, initializer=single_thread)
        t0 = time.perf_counter()
        executor.map(_render, [(s, str(grid_path(folder, s))) for s in todo], on_result=done)
        wall = time.perf_counter() - t0
    records = {
        s.flight_id: json.loads(grid_path(folder, s).with_suffix(".render.json").read_text())
        for s in specs
    }
    return {"grids": records, "rendered_now": [s.flight_id for s in todo], "wall_s": wall}


# -- perception ---------------------------------------------------------------------------


def make_perceiver() -> ViewPerceiver:
    """The paper's CNN (120x214 input, random weights) behind the real perception."""
    cfg = CnnConfig()
    model = build_model(cfg, seed=0)
    return ViewPerceiver(
        FastClassifier(model),
        PerceptionConfig(),
        MODEL_KEY,
        input_hw=(cfg.height_px, cfg.width_px),
    ).for_frames((480, 856))


def _prepare(job: tuple[str, ViewPerceiver, str]) -> dict[str, Any]:
    """Build one grid's view index (afresh) and perception cache; time each."""
    path, perceiver, cache_dir = job
    flight = open_flight(path)
    index_path(flight.path).unlink(missing_ok=True)  # time the build, not a reload
    t0 = time.perf_counter()
    index = load_or_build_view_index(flight)
    t1 = time.perf_counter()
    table = load_or_build_table(flight, index, perceiver, Path(cache_dir))
    t2 = time.perf_counter()
    return {
        "flight_id": index.flight_id,
        "cells": index.grid.cell_count,
        "views": len(table.log_times_ns),
        "index_s": t1 - t0,
        "cache_s": t2 - t1,
    }


def table_path(index: ViewIndex, perceiver: ViewPerceiver, cache_dir: Path) -> Path:
    """Where ``load_or_build_table`` keeps a grid's perception cache."""
    return cache_dir / f"{index.flight_sha256[:20]}-{perceiver.key}.npz"


def artefact_sizes(flight: Path, perceiver: ViewPerceiver, cache_dir: Path) -> dict[str, Any]:
    """Sizes on disk and in memory of a grid's view index and perception cache.

    In memory: what stays allocated after loading (``tracemalloc``, numpy's buffers
    included) and the peak while loading (the JSON text and its parse).
    """
    ipath = index_path(flight)
    index = ViewIndex.from_json(ipath.read_text())
    tpath = table_path(index, perceiver, cache_dir)
    tracemalloc.start()
    base = tracemalloc.get_traced_memory()[0]
    index = ViewIndex.from_json(ipath.read_text())
    index_mem = tracemalloc.get_traced_memory()[0] - base
    table = PerceptionTable.load(tpath)
    now, peak = tracemalloc.get_traced_memory()
    tracemalloc.stop()
    arrays = table.log_times_ns.nbytes + table.probabilities.nbytes + table.regions.nbytes
    return {
        "views": len(table.log_times_ns),
        "flight_disk": flight.stat().st_size,
        "index_disk": ipath.stat().st_size,
        "index_mem": index_mem,
        "cache_disk": tpath.stat().st_size,
        "cache_mem": now - base - index_mem,
        "cache_arrays": arrays,
        "load_peak": peak - base,
        "index": index,  # not saved
    }


# -- replay -------------------------------------------------------------------------------


def replay_config(mode: str, episodes: int) -> ReplayConfig:
    return ReplayConfig(mode=mode, episode=EPISODE, episodes_per_grid=episodes)  # type: ignore[arg-type]


def child_main(argv: list[str]) -> None:
    """The measured fresh process: build the perceiver, replay (unless ``imports``)."""
    torch.set_num_threads(1)
    perceiver = make_perceiver()
    if argv[0] == "replay":
        path, cache, episodes = argv[1], Path(argv[2]), int(argv[3])
        for mode in ("passive", "active"):
            replay([path], perceiver, replay_config(mode, episodes), cache_dir=cache)
    with open("/proc/self/status") as f:
        kib = next(int(line.split()[1]) for line in f if line.startswith("VmHWM:"))
    print(f"VmHWM {kib}", file=sys.stderr)


def peak_rss_mb(*args: str) -> float:
    """Run :data:`CHILD` with ``args`` in a fresh process; return its peak RSS (MB)."""
    cmd = [sys.executable, "-c", CHILD, str(HERE), *args]
    res = subprocess.run(cmd, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
    if res.returncode != 0:
        raise SystemExit(f"error: child {' '.join(args)} failed:\n{res.stderr[-2000:]}")
    return int(res.stderr.strip().splitlines()[-1].split()[1]) / 1024


@contextlib.contextmanager
def checksums_memoised() -> Iterator[None]:
    """Checksum each flight file once (per size and mtime) while this is active.

    Every replay call checksums its flight (``load_or_build_view_index``): for a
    300 MB grid ~1 s, varying by +-0.5 s on this VM, which would drown the
    episodes' milliseconds in the marginal cost. It is a per-call fixed cost; measured
    by itself in :func:`flat_cost`.
    """
    real = index_module.file_sha256
    memo: dict[tuple[str, int, int], str] = {}

    def sha(path: Any) -> str:
        st = os.stat(path)
        key = (str(path), st.st_size, st.st_mtime_ns)
        if key not in memo:
            memo[key] = real(path)
        return memo[key]

    index_module.file_sha256 = sha  # type: ignore[assignment]
    try:
        yield
    finally:
        index_module.file_sha256 = real  # type: ignore[assignment]


def flat_cost(
    small: Path, big: Path, perceiver: ViewPerceiver, cache: Path, n1: int, n2: int, repeats: int
) -> dict[str, Any]:
    """Marginal cost per episode (and per step) of the cached replay on two grids.

    Each case is a whole ``replay`` call (open, load index and cache, episodes, table);
    the median over rounds of ``(t(n2) - t(n1)) / (n2 - n1)`` (paired in each round)
    cancels the per-call fixed cost. The checksum is memoised there, and the fixed cost
    with it is timed apart (one-episode calls, as every call pays it).
    """
    steps: dict[str, int] = {}

    def case(path: Path, mode: str, n: int) -> Any:
        def run() -> None:
            table, _ = replay([path], perceiver, replay_config(mode, n), cache_dir=cache)
            steps[f"{path.name}-{mode}-{n}"] = int(table["steps"].sum())

        return run

    grids = (("small", small), ("big", big))
    warmup = 1 if repeats > 1 else 0
    fixed = interleave({g: case(p, "passive", 1) for g, p in grids}, repeats=repeats, warmup=warmup)
    cases = {
        f"{g}-{mode}-{n}": case(p, mode, n)
        for g, p in grids
        for mode in ("passive", "active")
        for n in (n1, n2)
    }
    with checksums_memoised():
        t = interleave(cases, repeats=repeats, warmup=warmup)
    out: dict[str, Any] = {"seconds": t, "fixed_seconds": fixed}
    for g, p in grids:
        out[f"{g}-fixed_s"] = median(fixed[g])
        for mode in ("passive", "active"):
            a, b = t[f"{g}-{mode}-{n2}"], t[f"{g}-{mode}-{n1}"]
            d = median([x - y for x, y in zip(a, b, strict=True)])
            dsteps = steps[f"{p.name}-{mode}-{n2}"] - steps[f"{p.name}-{mode}-{n1}"]
            out[f"{g}-{mode}"] = {
                "per_episode_s": d / (n2 - n1),
                "per_step_s": d / max(dsteps, 1),
                "steps_per_episode": steps[f"{p.name}-{mode}-{n2}"] / n2,
                "fixed_memoised_s": median(b) - n1 * d / (n2 - n1),
            }
    return out


# -- the run ------------------------------------------------------------------------------


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("--quick", action="store_true", help="smoke run: 11x7 and 5x3 cells")
    ap.add_argument("--workers", type=int, default=None, help="processes (default 2; quick 1)")
    ap.add_argument("--episodes", type=int, default=200, help="episodes per grid and mode")
    ap.add_argument("--grids", type=Path, default=None, help="folder of rendered grids")
    args = ap.parse_args()
    t_start = time.perf_counter()
    torch.set_num_threads(1)
    quick = args.quick
    workers = args.workers or (1 if quick else 2)
    episodes = 4 if quick else args.episodes
    n1, n2 = (2, 6) if quick else (100, 3000)
    repeats = 1 if quick else 3
    folder = args.grids or results_dir() / "paper_lattice-grids"

    specs, small_spec = paper_specs(quick)
    render = ensure_grids([*specs, small_spec], folder, workers)
    paths = [grid_path(folder, s) for s in specs]
    small = grid_path(folder, small_spec)
    big = next(p for p, s in zip(paths, specs, strict=True) if s.label == "mug")

    perceiver = make_perceiver()
    with tempfile.TemporaryDirectory() as tmp:
        cache = Path(tmp) / "cache"
        cache.mkdir()
        print(f"view index and perception cache of {len(paths) + 1} grids", flush=True)
        executor = make_executor("local", workers, initializer=single_thread)
        t0 = time.perf_counter()
        prep = executor.map(_prepare, [(str(p), perceiver, str(cache)) for p in [*paths, small]])
        prep_wall = time.perf_counter() - t0

        print(f"replay: {episodes} episodes per grid, passive and active", flush=True)
        modes: dict[str, Any] = {}
        for mode in ("passive", "active"):
            t0 = time.perf_counter()
            table, _ = replay(paths, perceiver, replay_config(mode, episodes), cache_dir=cache)
            modes[mode] = {
                "seconds": time.perf_counter() - t0,
                "episodes": len(table),
                "steps_per_episode": float(table["steps"].mean()),
                "end_reasons": {k: int(v) for k, v in table["end_reason"].value_counts().items()},
                "on_recorded": float(table["on_recorded"].mean()),
            }

        print(f"flat: marginal cost per episode, {n1} vs {n2} episodes", flush=True)
        flat = flat_cost(small, big, perceiver, cache, n1, n2, repeats)

        print("peak memory in fresh processes", flush=True)
        largest = max(paths, key=lambda p: p.stat().st_size)  # the most frames not to hold
        sizes = {
            g: artefact_sizes(p, perceiver, cache) for g, p in (("small", small), ("big", largest))
        }
        sizes["disk_per_cell"] = sum(p.stat().st_size for p in paths) / sum(
            s.frame_count for s in specs
        )
        floor = [peak_rss_mb("imports") for _ in range(repeats)]
        rss_small = [peak_rss_mb("replay", str(small), str(cache), str(n2)) for _ in range(repeats)]
        rss_big = [peak_rss_mb("replay", str(largest), str(cache), str(n2)) for _ in range(repeats)]

    total_s = time.perf_counter() - t_start
    rows = build_rows(render, prep, prep_wall, modes, flat, sizes, floor, rss_small, rss_big)
    rows.append(Row("total run time (this run)", f"{total_s:.0f} s", "", None, "report", None))
    cells = sizes["big"]["index"].grid
    print_table(rows, f"paper lattice ({cells.cell_count:,} cells per grid, {len(paths)} grids)")
    for g in ("small", "big"):
        sizes[g].pop("index")
    write_result(
        "paper_lattice",
        rows,
        {
            "render": render,
            "prepare": prep,
            "prepare_wall_s": prep_wall,
            "replay": modes,
            "flat": flat,
            "sizes": sizes,
            "floor_mb": floor,
            "rss_small_mb": rss_small,
            "rss_big_mb": rss_big,
            "episodes": episodes,
            "workers": workers,
            "total_s": total_s,
            "quick": quick,
        },
    )


def build_rows(
    render: dict[str, Any],
    prep: list[dict[str, Any]],
    prep_wall: float,
    modes: dict[str, Any],
    flat: dict[str, Any],
    sizes: dict[str, Any],
    floor: list[float],
    rss_small: list[float],
    rss_big: list[float],
) -> list[Row]:
    big_cells = max(p["cells"] for p in prep)
    bigs = [p for p in prep if p["cells"] == big_cells]
    grids = [render["grids"][p["flight_id"]] for p in bigs]
    ms_cell = [g["seconds"] / g["frames"] * 1e3 for g in grids]
    frames = sum(g["frames"] for g in grids)
    when = (
        f"{render['wall_s'] / 60:.1f} min wall for {len(render['rendered_now'])} grids"
        if render["rendered_now"]
        else f"cached; rendered {grids[0]['date']}"
    )
    disk_kb = sizes["disk_per_cell"] / 1e3
    rows = [
        Row(
            f"render cost per cell, {len(grids)} grids x {big_cells:,} cells, masks (ms/cell,"
            " one process)",
            f"{median(ms_cell):.1f} ({min(ms_cell):.1f}–{max(ms_cell):.1f})",
            "",
            None,
            "report",
            None,
        ),
        Row(
            f"render total: {frames:,} frames, {grids[0]['workers']} workers",
            when,
            "",
            None,
            "report",
            None,
        ),
        Row(
            "flight log on disk per cell (JPEG + mask PNG + pose), KB",
            f"{disk_kb:.1f}",
            "",
            None,
            "report",
            None,
        ),
    ]
    idx_ms = [p["index_s"] / p["cells"] * 1e3 for p in bigs]
    cache_ms = [p["cache_s"] / p["views"] * 1e3 for p in bigs]
    rows += [
        Row(
            "view index build per cell (ms/cell, incl. checksum)",
            f"{median(idx_ms):.2f} ({min(idx_ms):.2f}–{max(idx_ms):.2f})",
            "",
            None,
            "report",
            None,
        ),
        Row(
            "perception cache per view (ms/view, one process; decode 1/4, segment, saliency, CNN)",
            f"{median(cache_ms):.1f} ({min(cache_ms):.1f}–{max(cache_ms):.1f})",
            "",
            None,
            "report",
            None,
        ),
        Row(
            f"index + cache, all {len(prep)} grids, wall",
            f"{prep_wall:.0f} s",
            "",
            None,
            "report",
            None,
        ),
    ]
    for mode, m in modes.items():
        eps = m["episodes"] / m["seconds"]
        rows.append(
            Row(
                f"replay {mode}, {len(bigs)} grids x {m['episodes'] // len(bigs)} episodes"
                f" (episodes/s incl. opening; {m['steps_per_episode']:.1f} steps/episode)",
                f"{eps:,.0f}",
                "",
                None,
                "report",
                None,
            )
        )
    small_cells = min(p["cells"] for p in prep)
    # A passive episode is one step on any grid; an active one takes more steps on the
    # 10-px lattice (a move of n steps is n cells there, often 0 on 60-px cells), so its
    # cost per episode is reported and flatness is judged per step.
    for mode in ("passive", "active"):
        b, s = flat[f"big-{mode}"], flat[f"small-{mode}"]
        ratio = b["per_episode_s"] / s["per_episode_s"]
        judged = mode == "passive"
        rows.append(
            Row(
                f"replay {mode} marginal cost per episode, {big_cells:,} vs {small_cells} cells"
                f" ({b['steps_per_episode']:.1f} vs {s['steps_per_episode']:.1f} steps)",
                f"{b['per_episode_s'] * 1e3:.3f} ms",
                f"{s['per_episode_s'] * 1e3:.3f} ms",
                ratio,
                "<= 1.5x (flat)" if judged else "report (steps differ; per step below)",
                ratio <= 1.5 if judged else None,
            )
        )
    b, s = flat["big-active"], flat["small-active"]
    rows.append(
        Row(
            f"replay active marginal cost per step, {big_cells:,} vs {small_cells} cells",
            f"{b['per_step_s'] * 1e6:.0f} µs",
            f"{s['per_step_s'] * 1e6:.0f} µs",
            b["per_step_s"] / s["per_step_s"],
            "<= 1.5x (flat)",
            b["per_step_s"] / s["per_step_s"] <= 1.5,
        )
    )
    rows.append(
        Row(
            f"replay fixed cost per call, {big_cells:,} vs {small_cells} cells (open,"
            " checksum the flight, load index and cache; one episode)",
            f"{flat['big-fixed_s'] * 1e3:.0f} ms",
            f"{flat['small-fixed_s'] * 1e3:.0f} ms",
            None,
            "report",
            None,
        )
    )
    big, sm = sizes["big"], sizes["small"]
    mb = 1 / 2**20
    rows += [
        Row(
            f"view index of {big['views']:,} views: in memory / on disk (MB)",
            f"{big['index_mem'] * mb:.2f} / {big['index_disk'] * mb:.2f}",
            "",
            None,
            "report",
            None,
        ),
        Row(
            f"perception cache of {big['views']:,} views: in memory / on disk (MB)",
            f"{big['cache_mem'] * mb:.2f} / {big['cache_disk'] * mb:.2f}",
            "",
            None,
            "report",
            None,
        ),
    ]
    # The bound: the floor (imports, the model), plus the replay's own working set as
    # measured on the 91-cell grid (pandas table, episodes, the MCAP summary), plus what
    # the extra views of the big grid hold while loading (index and cache, JSON text and
    # parse included: the tracemalloc peak), plus a fixed slack for the allocator.
    floor_mb, small_mb, big_mb = median(floor), median(rss_small), median(rss_big)
    extra_mb = (big["load_peak"] - sm["load_peak"]) * mb
    bound = small_mb + extra_mb + SLACK_MB
    rows += [
        Row(
            f"replay peak RSS, fresh process, {big['views']:,}-cell grid (MB; flight"
            f" {big['flight_disk'] / 1e6:,.0f} MB)",
            f"{big_mb:.0f}",
            f"{bound:.0f}",
            big_mb / bound,
            "<= bound (1.00x)",
            big_mb <= bound,
        ),
        Row(
            f"  bound = {sm['views']}-cell replay {small_mb:.0f} MB (imports floor"
            f" {floor_mb:.0f}) + index/cache load peak of the extra views {extra_mb:.1f} MB"
            f" + {SLACK_MB:.0f} MB slack",
            f"{bound:.0f}",
            "",
            None,
            "report",
            None,
        ),
    ]
    return rows


if __name__ == "__main__":
    main()
