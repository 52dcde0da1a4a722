"""Pose matching: nearest and interpolated, within tolerance (documented rule)."""

from __future__ import annotations

import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st

from avlogs.errors import LogFormatError
from avlogs.io.poses import PoseTrack, match_pose, slerp


def _track(stamps: list[int], xs: list[float]) -> PoseTrack:
    return PoseTrack.build(stamps, [(x, 0.0, 1.0) for x in xs], [(0, 0, 0, 1)] * len(xs))


def test_exact_stamp():
    tr = _track([0, 100, 200], [0.0, 1.0, 2.0])
    pose, dt = match_pose(tr, 100)
    assert pose.position_m == (1.0, 0.0, 1.0) and dt == 0


def test_interpolates_between_bracketing_poses():
    tr = _track([0, 100], [0.0, 1.0])
    pose, dt = match_pose(tr, 25, "interpolate", tolerance_ns=100)
    assert pose.position_m[0] == pytest.approx(0.25)
    assert dt == 75


def test_nearest_picks_closest():
    tr = _track([0, 100], [0.0, 1.0])
    pose, dt = match_pose(tr, 70, "nearest", tolerance_ns=100)
    assert pose.position_m[0] == 1.0 and dt == 30


def test_interpolate_falls_back_to_nearest_when_one_side_is_far():
    tr = _track([0, 1000], [0.0, 1.0])
    pose, dt = match_pose(tr, 10, "interpolate", tolerance_ns=50)
    assert pose.position_m[0] == 0.0 and dt == 10


def test_outside_tolerance_is_none():
    tr = _track([0, 1000], [0.0, 1.0])
    assert match_pose(tr, 500, "interpolate", tolerance_ns=100) == (None, None)
    assert match_pose(_track([], []), 5) == (None, None)


def test_backward_stamps_refused():
    with pytest.raises(
        LogFormatError, match=r"non-monotonic stamps: message 2 at 5 ns comes after 9 ns"
    ):
        _track([0, 9, 5], [0.0, 1.0, 2.0])


def test_slerp_halfway_about_z():
    q0 = np.array([0.0, 0.0, 0.0, 1.0])
    q1 = np.array([0.0, 0.0, np.sin(np.pi / 4), np.cos(np.pi / 4)])  # 90 degrees
    q = slerp(q0, q1, 0.5)
    assert q == pytest.approx([0, 0, np.sin(np.pi / 8), np.cos(np.pi / 8)])


@given(
    st.lists(st.integers(0, 10**6), min_size=1, max_size=30, unique=True),
    st.integers(-1000, 10**6 + 1000),
    st.integers(0, 10**5),
)
def test_nearest_is_within_tolerance_and_closest(stamps: list[int], t: int, tol: int):
    stamps.sort()
    tr = _track(stamps, [float(s) for s in stamps])
    pose, dt = match_pose(tr, t, "nearest", tol)
    best = min(abs(s - t) for s in stamps)
    if best > tol:
        assert pose is None
    else:
        assert dt == best and abs(pose.position_m[0] - t) == best


@given(st.integers(0, 10**6), st.integers(1, 10**6), st.floats(0, 1))
def test_interpolation_is_linear_in_time(t0: int, gap: int, frac: float):
    tr = _track([t0, t0 + gap], [0.0, 1.0])
    t = t0 + round(frac * gap)
    pose, _ = match_pose(tr, t, "interpolate", tolerance_ns=gap)
    assert pose.position_m[0] == pytest.approx((t - t0) / gap, abs=1e-9)
