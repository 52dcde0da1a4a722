"""Generate every flight of a manifest, resumably, in one or several processes.

A flight whose file already exists with the manifest's sha256 (or with the sha256 it
was accepted with, within tolerance, in ``ROOT/data_check.json``) is skipped, so an
interrupted run resumes where it stopped (files are written atomically, so a half file
never sits under its real name). A regenerated flight meets the dataset contract
(:mod:`avlogs.io.contract`): identical to the manifest's sha256, or within tolerance of
its fingerprint, or it is refused. One task per flight on an executor (spawned processes,
or Ray workers on a cluster), each building its own MuJoCo context; the bytes do not
depend on the number of workers or the executor.
"""

from __future__ import annotations

import sys
import time
from collections.abc import Callable, Mapping
from dataclasses import dataclass, field, replace
from pathlib import Path
from typing import TextIO

from avlogs.errors import ConfigError, SimError
from avlogs.executor import Executor, make_executor
from avlogs.io.contract import (
    Verdict,
    accepted_sha,
    load_data_check,
    recorded_verdicts,
    save_data_check,
)
from avlogs.io.fingerprint import FlightFingerprint, compare_fingerprints, fingerprint_flight
from avlogs.io.manifest import (
    Manifest,
    ManifestEntry,
    file_sha256,
    resolve_entry_path,
    save_manifest,
)

__all__ = ["GenerationReport", "Progress", "generate_dataset"]


@dataclass(frozen=True, slots=True)
class GenerationReport:
    """What :func:`generate_dataset` did.

    Attributes:
        manifest: The manifest with every entry's sha256 and frame count filled in.
        generated: Ids of flights rendered in this run.
        skipped: Ids of flights already present with the right sha256.
        seconds: Wall time of the run (s).
        verdicts: The contract each flight with a manifest sha256 met, by id.
        fingerprints: Fingerprints of the flights generated without a manifest sha256.
    """

    manifest: Manifest
    generated: tuple[str, ...]
    skipped: tuple[str, ...]
    seconds: float
    verdicts: dict[str, Verdict] = field(default_factory=dict)
    fingerprints: dict[str, FlightFingerprint] = field(default_factory=dict)


class Progress:
    """A one-line progress bar on a stream (stderr by default); silent when disabled."""

    def __init__(self, total_frames: int, enabled: bool = True, stream: TextIO | None = None):
        self.total = max(total_frames, 1)
        self.done = 0
        self.enabled = enabled
        self.stream = stream if stream is not None else sys.stderr
        self.start = time.perf_counter()
        self._last = 0.0

    def advance(self, frames: int, label: str = "") -> None:
        """Count ``frames`` more frames done and redraw (at most 10 times a second)."""
        self.done += frames
        now = time.perf_counter()
        if not self.enabled or (now - self._last < 0.1 and self.done < self.total):
            return
        self._last = now
        rate = self.done / max(now - self.start, 1e-9)
        eta = (self.total - self.done) / rate if rate > 0 else 0.0
        filled = int(30 * self.done / self.total)
        self.stream.write(
            f"\r[{'#' * filled}{'.' * (30 - filled)}] {self.done}/{self.total} frames "
            f"{rate:5.1f} fr/s ETA {eta:4.0f} s {label[:28]:<28}"
        )
        self.stream.flush()

    def close(self) -> None:
        """End the bar's line."""
        if self.enabled:
            self.stream.write("\n")
            self.stream.flush()


def _render_one(
    job: tuple[ManifestEntry, str],
) -> tuple[str, str, FlightFingerprint | None]:
    """Worker: render one entry to its path; return (id, sha256, fingerprint), the
    fingerprint only when the file is not the manifest's (new, or another sha256)."""
    from avlogs.sim.flights import generate_flight
    from avlogs.sim.presets import spec_from_entry

    entry, path = job
    sha = generate_flight(spec_from_entry(entry), path)
    return entry.flight_id, sha, None if sha == entry.sha256 else fingerprint_flight(path)


def generate_dataset(
    manifest: Manifest,
    root: str | Path,
    *,
    workers: int | Executor = 1,
    progress: bool = True,
    manifest_out: str | Path | None = None,
    strict_sha: bool = True,
    on_progress: Callable[[int], None] | None = None,
    fingerprints: Mapping[str, FlightFingerprint] | None = None,
) -> GenerationReport:
    """Generate (or resume) every flight of ``manifest`` under ``root``.

    Args:
        manifest: Flights to produce.
        root: Data root; entry paths are relative to it.
        workers: Processes rendering in parallel (1: in this process), or an
            :class:`~avlogs.executor.Executor` (which the caller closes).
        progress: Show a progress bar on stderr.
        manifest_out: Where to save the manifest with checksums, after each flight
            (resumable); None saves nothing.
        strict_sha: If an entry has a sha256 and the new file differs, raise unless its
            content is within tolerance of its fingerprint in ``fingerprints``.
        on_progress: Extra callback with frames completed (tests).
        fingerprints: The manifest's fingerprints (flight id → fingerprint); without
            one, a flight must regenerate byte-identical.

    Returns:
        The report, with the completed manifest.

    Raises:
        SimError: A regenerated flight is neither identical to its manifest sha256 nor
            within tolerance of its fingerprint.
        ConfigError: Bad worker count or an entry path outside ``root``.
    """
    from avlogs.sim.presets import spec_from_entry

    if isinstance(workers, bool) or not (isinstance(workers, int) or hasattr(workers, "map")):
        raise ConfigError(f"--workers must be >= 1, got {workers}.")
    if isinstance(workers, int) and workers < 1:
        raise ConfigError(f"--workers must be >= 1, got {workers}.")
    executor = make_executor("local", workers) if isinstance(workers, int) else workers
    t0 = time.perf_counter()
    base = Path(root)
    entries = list(manifest.entries)
    for e in entries:  # fail early on bad parameters, before any rendering or writing
        spec_from_entry(e)
    base.mkdir(parents=True, exist_ok=True)
    shas: dict[str, str | None] = {e.flight_id: e.sha256 for e in entries}
    prints = dict(fingerprints or {})
    # Every flight's record in the root, this manifest's or not (an --only run keeps the
    # others'); the ones this run makes replace theirs.
    recorded = recorded_verdicts(load_data_check(base))
    verdicts: dict[str, Verdict] = {}
    new_prints: dict[str, FlightFingerprint] = {}
    todo: list[tuple[ManifestEntry, str]] = []
    skipped: list[str] = []
    for e in entries:
        file = resolve_entry_path(base, e)
        have = file_sha256(file) if e.sha256 is not None and file.is_file() else None
        if have is not None and have == e.sha256:
            skipped.append(e.flight_id)
            verdicts[e.flight_id] = recorded[e.flight_id] = Verdict(
                e.flight_id, "identical", have, have, 0.0
            )
        elif have is not None and have == accepted_sha(recorded, e.flight_id, e.sha256):
            skipped.append(e.flight_id)
            verdicts[e.flight_id] = recorded[e.flight_id]
        else:
            todo.append((e, str(file)))
    bar = Progress(sum(e.frames for e, _ in todo), enabled=progress)

    def finished(fid: str, sha: str, got: FlightFingerprint | None) -> None:
        want = shas[fid]
        if want is None:
            if got is not None:
                new_prints[fid] = got
        elif want == sha:
            verdicts[fid] = recorded[fid] = Verdict(fid, "identical", sha, want, 0.0)
        elif strict_sha:
            verdicts[fid] = recorded[fid] = _check_content(fid, sha, want, prints.get(fid), got)
            save_data_check(base, recorded)  # resumable: accepted files are not redone
            return
        shas[fid] = sha
        if manifest_out is not None:
            save_manifest(_with_shas(manifest, shas), manifest_out)

    generated: list[str] = []
    frames_of = {e.flight_id: e.frames for e in entries}

    def done(_i: int, result: tuple[str, str, FlightFingerprint | None]) -> None:
        fid, sha, got = result
        bar.advance(frames_of[fid], fid)
        if on_progress is not None:
            on_progress(frames_of[fid])
        finished(fid, sha, got)
        generated.append(fid)

    executor.map(_render_one, todo, on_result=done)
    bar.close()
    if verdicts:
        save_data_check(base, recorded)
    order = {e.flight_id: i for i, e in enumerate(entries)}
    generated.sort(key=order.__getitem__)
    return GenerationReport(
        manifest=_with_shas(manifest, shas),
        generated=tuple(generated),
        skipped=tuple(skipped),
        seconds=time.perf_counter() - t0,
        verdicts=verdicts,
        fingerprints=new_prints,
    )


def _check_content(
    fid: str,
    sha: str,
    want: str,
    reference: FlightFingerprint | None,
    got: FlightFingerprint | None,
) -> Verdict:
    """The contract for a flight that regenerated with another sha256, or SimError."""
    head = f"Flight {fid} regenerated with sha256 {sha[:16]}…, the manifest says {want[:16]}…"
    todo = (
        "the simulator or its libraries changed. Regenerate the manifest with `avlogs"
        " simulate --preset …` or install the lock file (`make venv`)."
    )
    if reference is None or got is None:
        raise SimError(f"{head}, and the manifest has no fingerprint to check it by: {todo}")
    result = compare_fingerprints(reference, got)
    if not result.within:
        raise SimError(f"{head} and is not within tolerance ({result.reason}): {todo}")
    return Verdict(fid, "within_tolerance", sha, want, float(result.max_abs_diff or 0.0))


def _with_shas(manifest: Manifest, shas: dict[str, str | None]) -> Manifest:
    return replace(
        manifest,
        entries=tuple(replace(e, sha256=shas.get(e.flight_id, e.sha256)) for e in manifest.entries),
    )
