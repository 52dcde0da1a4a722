"""What a flight log holds, as one JSON-ready record (``avlogs info``)."""

from __future__ import annotations

import json
from typing import Any

from avlogs.io import schema as s
from avlogs.io.poses import match_pose
from avlogs.io.reader import Flight

__all__ = ["describe_flight"]


def describe_flight(
    flight: Flight, image_topic: str, pose_topic: str, pose_tolerance_ns: int
) -> dict[str, Any]:
    """Return the ``info`` record of a flight (a JSON-ready dict)."""
    summ = flight.summary
    meta = flight.meta
    image = summ.topic(image_topic)
    frames = image.count if image else 0
    out: dict[str, Any] = {
        "path": str(flight.path),
        "flight_id": meta.flight_id if meta else None,
        "label": meta.label if meta else None,
        "kind": meta.kind.value if meta else None,
        "source": meta.source.value if meta else None,
        "instance": meta.instance if meta else None,
        "split": meta.split.value if meta else None,
        "size_bytes": summ.size_bytes,
        "library": summ.library,
        "start_ns": summ.start_ns,
        "end_ns": summ.end_ns,
        "duration_s": round(summ.duration_s, 6),
        "frames": frames,
        "frame_rate_hz": None,
        "poses": 0,
        "pose_coverage": None,
        "chunks": summ.chunk_count,
        "topics": [{"topic": t.topic, "type": t.msgtype, "count": t.count} for t in summ.topics],
        "grid": None,
        "camera": None,
        "generator": None,
    }
    if meta is not None:
        out["camera"] = json.loads(meta.camera.to_json())
        out["generator"] = {
            "name": meta.generator,
            "version": meta.generator_version,
            "seed": meta.seed,
        }
        if meta.grid is not None:
            g = meta.grid
            out["grid"] = json.loads(g.to_json()) | {"cells": g.cell_count, "shape": list(g.shape)}
    if image is None or frames == 0:
        return out
    flight.require_topic(image_topic, s.TYPE_COMPRESSED_IMAGE, "--image-topic")
    # Frame stamps come from the index-ordered raw messages; images are not decoded.
    stamps = [
        f.stamp_ns
        for f in flight.iter_frames(image_topic=image_topic, pose_topic=None, decode=False)
    ]
    if len(stamps) > 1 and stamps[-1] > stamps[0]:
        out["frame_rate_hz"] = round((len(stamps) - 1) / ((stamps[-1] - stamps[0]) / 1e9), 3)
    if summ.topic(pose_topic) is not None:
        track = flight.read_poses(pose_topic)
        out["poses"] = len(track)
        covered = sum(
            1 for t in stamps if match_pose(track, t, "nearest", pose_tolerance_ns)[0] is not None
        )
        out["pose_coverage"] = round(covered / len(stamps), 6)
    return out
