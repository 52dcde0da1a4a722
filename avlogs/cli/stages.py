"""The pipeline's stages: presets, input keys and the markers that make it resumable.

A stage records ``OUT/.stages/NAME.json`` holding the key of its inputs; a rerun skips
every stage whose marker matches and whose outputs exist. Each stage runs a verb
in-process, as ``avlogs ARGV`` would.
"""

from __future__ import annotations

import hashlib
import json
import sys
import time
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path
from typing import Any, Final

from avlogs.io.atomic import write_atomic
from avlogs.io.jsonutil import dumps_strict
from avlogs.io.manifest import embedded_manifest

__all__ = [
    "DEMO_MANIFEST",
    "PIPELINE_PRESETS",
    "Stages",
    "marker_matches",
    "run_stage",
    "run_verb_in_process",
    "stage_key",
]

#: Pipeline presets: the dataset, training and replay settings of each.
PIPELINE_PRESETS: Final[dict[str, dict[str, Any]]] = {
    "tiny": {
        "dataset": "preset",
        "episodes_per_grid": 10,
        "threshold": 0.9,
        "sweep": (0.5, 0.7, 0.9),
        "save_episodes": 2,
        "bootstrap": 200,
        "closed_loop_episodes": 2,
    },
    "demo": {
        "dataset": "manifest",
        "episodes_per_grid": 100,
        "threshold": 0.9,
        "sweep": (0.5, 0.6, 0.7, 0.8, 0.9, 0.95),
        "save_episodes": 3,
        "bootstrap": 2000,
        "closed_loop_episodes": 12,
        # The default model trains on every train flight: the centred free flights and
        # those "as flown" (docs/sim.md); --ablation: on the centred ones only.
        "variant": "as-flown",
        "ablation_flights": "*-free*",
    },
    "paper": {
        "dataset": "preset",
        "episodes_per_grid": 200,
        "threshold": 0.9,
        "sweep": (0.5, 0.7, 0.8, 0.9, 0.95, 0.99),
        "save_episodes": 5,
        "bootstrap": 2000,
        "closed_loop_episodes": 4,
    },
}

#: The committed definition of the demo dataset, shipped inside the package.
DEMO_MANIFEST: Final = embedded_manifest()


@dataclass
class Stages:
    """Where the pipeline writes, and how it reports progress."""

    out: Path
    quiet: bool

    def log(self, text: str) -> None:
        """One progress line on stderr (unless quiet)."""
        if not self.quiet:
            print(f"pipeline: {text}", file=sys.stderr, flush=True)


def stage_key(parts: dict[str, Any]) -> str:
    """The 16-hex-digit key of a stage's inputs."""
    return hashlib.sha256(json.dumps(parts, sort_keys=True, default=str).encode()).hexdigest()[:16]


def run_stage(
    ctx: Stages, name: str, key: dict[str, Any], outputs: list[Path], work: Callable[[], None]
) -> None:
    """Run ``work`` unless the stage's marker matches ``key`` and ``outputs`` exist."""
    marker = ctx.out / ".stages" / f"{name}.json"
    k = stage_key(key)
    # A damaged marker does not match: the stage is redone.
    if all(p.exists() for p in outputs) and marker_matches(ctx, name, key):
        ctx.log(f"{name}: done already (skipped)")
        return
    ctx.log(f"{name}: running")
    t0 = time.time()
    work()
    record = {"key": k, "inputs": key, "seconds": round(time.time() - t0, 1)}
    write_atomic(marker, dumps_strict(record, default=str))
    ctx.log(f"{name}: done in {time.time() - t0:.0f} s")


def marker_matches(ctx: Stages, name: str, key: dict[str, Any]) -> bool:
    """Whether stage ``name`` last finished on exactly the inputs ``key``."""
    marker = ctx.out / ".stages" / f"{name}.json"
    try:
        return bool(json.loads(marker.read_text()).get("key") == stage_key(key))
    except (OSError, ValueError):
        return False


def run_verb_in_process(argv: list[str]) -> None:
    """Run ``avlogs ARGV`` in this process (errors propagate)."""
    from avlogs.cli.main import run_verb

    run_verb(argv)
