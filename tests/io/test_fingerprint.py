"""Fingerprints and the contract's files, from their documented rules (io/fingerprint.py,
io/contract.py): block means against an independent reference, the tolerance's bounds,
round trips without pickle."""

from __future__ import annotations

from fractions import Fraction
from pathlib import Path

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from avlogs.errors import ConfigError, LogFormatError
from avlogs.io.contract import (
    Verdict,
    accepted_sha,
    load_data_check,
    load_fingerprints,
    recorded_verdicts,
    save_data_check,
    save_fingerprints,
)
from avlogs.io.fingerprint import (
    TOLERANCE,
    FlightFingerprint,
    block_means,
    compare_fingerprints,
)


def _reference_means(image: np.ndarray, rows: int, cols: int) -> np.ndarray:
    """Block (j, i) spans [floor(j*H/rows), floor((j+1)*H/rows)) and likewise across;
    its mean rounded half up, in exact fractions."""
    h, w = image.shape
    out = np.zeros((rows, cols), np.int64)
    for j in range(rows):
        for i in range(cols):
            block = image[j * h // rows : (j + 1) * h // rows, i * w // cols : (i + 1) * w // cols]
            mean = Fraction(int(block.astype(np.int64).sum()), block.size)
            out[j, i] = int(mean + Fraction(1, 2))  # floor(mean + 1/2): half up
    return out


@settings(max_examples=40, deadline=None)
@given(
    h=st.integers(9, 70),
    w=st.integers(16, 90),
    seed=st.integers(0, 2**31),
    grid=st.sampled_from([(9, 16), (4, 8), (1, 1), (9, 9)]),
)
def test_block_means_match_an_exact_reference(h: int, w: int, seed: int, grid: tuple[int, int]):
    rows, cols = grid
    if h < rows or w < cols:
        return
    image = np.random.default_rng(seed).integers(0, 256, (h, w), dtype=np.uint8)
    assert np.array_equal(block_means(image, grid), _reference_means(image, rows, cols))


def test_block_means_round_half_up_and_refuse_a_tiny_image():
    image = np.zeros((9, 16), np.uint8)
    image[0, 0] = 1
    assert block_means(image, (1, 1))[0, 0] == 0  # 1/144 rounds down
    two = np.array([[1, 2]], np.uint8)
    assert block_means(two, (1, 1))[0, 0] == 2  # 1.5 rounds up
    with pytest.raises(LogFormatError, match="smaller than the 16x9 grid"):
        block_means(np.zeros((8, 100), np.uint8))


def _fp(seed: int = 0, exact: str = "a" * 64, n: int = 4) -> FlightFingerprint:
    rng = np.random.default_rng(seed)
    return FlightFingerprint(
        exact=exact,
        frames=rng.integers(10, 240, (n, 9, 16), dtype=np.uint8),
        colour=rng.integers(10, 240, (n, 3), dtype=np.uint8),
        masks=rng.integers(0, 255, (1, 9, 16), dtype=np.uint8),
    )


def test_compare_bounds():
    want = _fp()
    same = compare_fingerprints(want, want)
    assert same.within and same.max_abs_diff == 0 and same.mean_abs_diff == 0

    def with_frames(frames: np.ndarray) -> FlightFingerprint:
        return FlightFingerprint(want.exact, frames, want.colour, want.masks)

    # One block off by the bound passes (a local rasterizer difference); past it fails.
    frames = want.frames.astype(np.int16)
    frames[0, 0, 0] += TOLERANCE.block_max
    ok = compare_fingerprints(want, with_frames(frames.astype(np.uint8)))
    assert ok.within and ok.max_abs_diff == TOLERANCE.block_max
    frames[0, 0, 0] += 1
    bad = compare_fingerprints(want, with_frames(frames.astype(np.uint8)))
    assert not bad.within and f"grey block mean |Δ| {TOLERANCE.block_max + 1} >" in bad.reason
    # Every block off by 1: each within every bound but the mean over the flight.
    spread = compare_fingerprints(want, with_frames(want.frames + 1))
    assert not spread.within and "mean grey block |Δ| 1 > 0.25" in spread.reason
    # 3% of blocks moved by 5 (mean 0.15, under 0.25): too many blocks moved.
    n = want.frames.size
    many = want.frames.reshape(-1).astype(np.int16)
    many[: int(0.03 * n)] += TOLERANCE.moved + 1
    moved = compare_fingerprints(
        want, with_frames(many.reshape(want.frames.shape).astype(np.uint8))
    )
    assert not moved.within and "share of grey blocks moved" in moved.reason
    colour = FlightFingerprint(want.exact, want.frames, want.colour + 3, want.masks)
    assert "colour" in compare_fingerprints(want, colour).reason
    masks = FlightFingerprint(want.exact, want.frames, want.colour, want.masks + 9)
    assert "mask" in compare_fingerprints(want, masks).reason


def test_compare_needs_the_same_content_and_frame_count():
    want = _fp()
    other = compare_fingerprints(want, _fp(exact="b" * 64))
    assert not other.within and other.max_abs_diff is None and "seed" in other.reason
    fewer = compare_fingerprints(want, _fp(n=3))
    assert not fewer.within and "frames: 3 against 4" in fewer.reason


def test_fingerprints_round_trip_without_pickle(tmp_path: Path):
    prints = {"b-flight": _fp(1), "a-flight": _fp(2, exact="c" * 64)}
    path = save_fingerprints(prints, tmp_path / "m.fingerprints.npz")
    with np.load(path, allow_pickle=False) as data:
        assert data["ids"].tolist() == ["a-flight", "b-flight"]
        assert len(data["frames"]) == 8 and data["frames"].dtype == np.uint8
    back = load_fingerprints(path)
    assert set(back) == set(prints)
    for k, v in prints.items():
        assert back[k].exact == v.exact
        assert np.array_equal(back[k].frames, v.frames)
        assert np.array_equal(back[k].masks, v.masks)
    assert load_fingerprints(tmp_path / "none.npz") == {}
    empty = save_fingerprints({}, tmp_path / "empty.npz")
    assert load_fingerprints(empty) == {}
    with np.load(path, allow_pickle=False) as data:
        parts = {k: data[k] for k in data.files}
    np.savez(tmp_path / "short.npz", **{**parts, "frames": parts["frames"][:-1]})
    with pytest.raises(ConfigError, match="do not add up"):
        load_fingerprints(tmp_path / "short.npz")
    (tmp_path / "bad.npz").write_bytes(b"not a zip")
    with pytest.raises(ConfigError, match="is not a fingerprints file"):
        load_fingerprints(tmp_path / "bad.npz")


def test_data_check_records_and_accepts_only_the_recorded_bytes(tmp_path: Path):
    assert load_data_check(tmp_path)["entries"] == {}
    verdicts = {
        "f1": Verdict("f1", "identical", "s1", "s1", 0.0),
        "f2": Verdict("f2", "within_tolerance", "got2", "want2", 1.0),
    }
    save_data_check(tmp_path, verdicts)
    check = load_data_check(tmp_path)
    assert (check["flights"], check["identical"], check["within_tolerance"]) == (2, 1, 1)
    assert check["max_abs_diff"] == 1.0
    assert recorded_verdicts(check) == verdicts
    accepted = recorded_verdicts(check)
    assert accepted_sha(accepted, "f2", "want2") == "got2"
    assert accepted_sha(accepted, "f2", "another manifest sha") is None
    assert accepted_sha(accepted, "f3", "want2") is None
    # A malformed record accepts nothing.
    check["entries"]["f2"] = {"sha256": "got2", "manifest_sha256": "want2"}
    assert accepted_sha(recorded_verdicts(check), "f2", "want2") is None
    (tmp_path / "data_check.json").write_text("{broken")
    assert load_data_check(tmp_path)["entries"] == {}
