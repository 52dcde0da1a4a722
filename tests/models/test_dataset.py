"""Training frames from real flight logs: decode scale, cache, hold-out, errors."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from avlogs.errors import ConfigError, ModelError
from avlogs.io import decode_image
from avlogs.io.manifest import Manifest, ManifestEntry, save_manifest
from avlogs.models import (
    CnnConfig,
    FlightRef,
    choose_decode_scale,
    hold_out_flights,
    load_flight_refs,
    load_frame_set,
    to_batch_array,
)
from avlogs.types import FlightKind, FlightMeta, FlightSource, Split

CFG = CnnConfig(height_px=60, width_px=107, class_names=("pen", "mug"))


def _refs(make_flight, n: int = 4) -> list[FlightRef]:
    refs = []
    for i, (label, split) in enumerate(
        [("pen", Split.TRAIN), ("mug", Split.TRAIN), ("mug", Split.TEST)]
    ):
        meta = FlightMeta(f"f{i}", label, FlightKind.FREE_FLIGHT, FlightSource.SIM, split=split)
        w = make_flight(f"f{i}.mcap", n=n + i, meta=meta, commands=False)
        refs.append(FlightRef(f"f{i}", w.path, label, split))
    return refs


@pytest.mark.parametrize(
    ("frame", "inp", "scale"),
    [
        ((480, 856), (120, 214), 4),
        ((480, 856), (121, 214), 2),
        ((480, 856), (60, 107), 8),
        ((480, 856), (460, 856), 1),
        ((480, 856), (71, 128), 4),
    ],
)
def test_choose_decode_scale(frame, inp, scale):
    assert choose_decode_scale(frame, inp) == scale


def test_load_and_cache(tmp_path: Path, make_flight):
    refs = _refs(make_flight)
    fs = load_frame_set(refs, CFG, cache_dir=tmp_path / "cache")
    assert fs.images.shape == (4 + 5 + 6, 60, 107, 3) and fs.images.dtype == np.uint8
    assert fs.labels.tolist() == [0] * 4 + [1] * 11
    assert fs.class_counts() == {"pen": 4, "mug": 11}
    # Same pixels as decoding the frame at 1/8 and preprocessing it.
    from avlogs.io import open_flight

    raw = next(open_flight(refs[1].path).iter_frames(decode=False)).data
    np.testing.assert_array_equal(fs.images[4], to_batch_array(decode_image(raw, scale=8), CFG)[0])
    folders = list((tmp_path / "cache").iterdir())
    assert [f.name for f in folders] == [f"frames-{fs.key}"]  # no temporary left behind
    again = load_frame_set(refs, CFG, cache_dir=tmp_path / "cache")
    assert isinstance(again.images, np.memmap)
    np.testing.assert_array_equal(again.images, fs.images)
    grey = load_frame_set(refs, CnnConfig(60, 107, 1, ("pen", "mug")), cache_dir=tmp_path / "cache")
    assert grey.key != fs.key and grey.images.shape[-1] == 1
    test = fs.split(Split.TEST)
    assert len(test) == 6 and [f.flight_id for f in test.flights] == ["f2"]
    assert test.flight_index.tolist() == [0] * 6
    par = load_frame_set(refs, CFG, workers=2)
    np.testing.assert_array_equal(par.images, fs.images)


def test_damaged_cache_is_rebuilt(tmp_path: Path, make_flight):
    refs = _refs(make_flight)
    fs = load_frame_set(refs, CFG, cache_dir=tmp_path)
    (tmp_path / f"frames-{fs.key}" / "labels.npy").write_bytes(b"junk")
    again = load_frame_set(refs, CFG, cache_dir=tmp_path)
    np.testing.assert_array_equal(again.labels, fs.labels)


def test_segmenter_is_applied_and_keyed(tmp_path: Path, make_flight):
    refs = _refs(make_flight)[:1]
    calls = []

    def blank(image):
        calls.append(image.shape)
        return np.zeros_like(image)

    fs = load_frame_set(refs, CFG, cache_dir=tmp_path, segment=blank, segmentation="blank")
    assert calls[0] == (60, 107, 3) and not fs.images.any()
    assert fs.key != load_frame_set(refs, CFG, cache_dir=tmp_path).key
    with pytest.raises(ModelError, match="Pass a segmentation name"):
        load_frame_set(refs, CFG, segment=blank)


def test_hold_out_flights():
    refs = [FlightRef(f"{c}{i}", Path("x"), c) for c in ("pen", "mug") for i in range(5)]
    train, val = hold_out_flights(refs, 0.4, seed=1)
    assert len(val) == 4 and {r.label for r in val} == {"pen", "mug"}
    assert {r.flight_id for r in train}.isdisjoint(r.flight_id for r in val)
    assert hold_out_flights(refs, 0.4, seed=1) == (train, val)
    one = [FlightRef("a", Path("x"), "pen")]
    assert hold_out_flights(one, 0.5, seed=0) == (tuple(one), ())
    with pytest.raises(ModelError, match=r"Validation fraction must be in \[0, 1\), got 1.0"):
        hold_out_flights(refs, 1.0, seed=0)


def test_load_flight_refs(tmp_path: Path, make_flight):
    refs = _refs(make_flight)
    entries = [
        ManifestEntry(
            r.flight_id, r.path.name, r.label, f"{r.label}-00", FlightKind.FREE_FLIGHT, r.split, 0
        )
        for r in refs
    ]
    save_manifest(
        Manifest(tuple(entries), classes=("pen", "box", "mug")), tmp_path / "manifest.yaml"
    )
    got, classes, root = load_flight_refs(tmp_path / "manifest.yaml")
    assert [r.flight_id for r in got] == ["f0", "f1", "f2"] and classes == ("pen", "box", "mug")
    assert got[2].split == Split.TEST and root == tmp_path
    assert load_flight_refs(tmp_path / "manifest.yaml", kinds=("grid-scan",))[0] == ()
    with pytest.raises(ConfigError, match="Flight kinds \\['bogus'\\]"):
        load_flight_refs(tmp_path / "manifest.yaml", kinds=("bogus",))
    refs[0].path.unlink()
    with pytest.raises(ModelError, match=r"Flight 'f0' of .* is missing at .*f0\.mcap"):
        load_flight_refs(tmp_path / "manifest.yaml")


def test_errors(tmp_path: Path, make_flight):
    refs = _refs(make_flight)
    with pytest.raises(ModelError, match="No flights to load frames from"):
        load_frame_set([], CFG)
    with pytest.raises(ModelError, match=r"Flight ids repeat: \['f0'\]"):
        load_frame_set([refs[0], refs[0]], CFG)
    with pytest.raises(ModelError, match=r"labels \['pen'\] are not among the model's classes"):
        load_frame_set(refs, CnnConfig(60, 107, 3, ("box", "mug")))
    with pytest.raises(ModelError, match=r"input 900x500 \(WxH\) does not fit .* 856x480"):
        load_frame_set(refs[:1], CnnConfig(500, 900, 3, ("pen", "mug")))
    with pytest.raises(ModelError, match="workers must be >= 1, got 0"):
        load_frame_set(refs, CFG, workers=0)
    bad = tmp_path / "bad.mcap"
    bad.write_bytes(b"not an mcap file at all")
    with pytest.raises(ModelError, match="Cannot read training flight 'bad'"):
        load_frame_set([FlightRef("bad", bad, "pen")], CFG)
    fs = load_frame_set(refs[:1], CFG)
    with pytest.raises(ModelError, match=r"Flights \['f1'\] are not in this frame set"):
        fs.subset(refs[1:2])
    with pytest.raises(ModelError, match="non-empty flight_id"):
        FlightRef("", Path("x"), "pen")
