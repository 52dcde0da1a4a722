"""Present a flight log as a rosbag2 bag folder (``metadata.yaml`` beside the MCAP).

``ros2 bag`` and rosbags' ``AnyReader`` open rosbag2 *folders*; a flight log is a bare
MCAP file, which they need wrapped with a ``metadata.yaml``. The MCAP itself is shared
(hard link where possible, else copied), never rewritten.
"""

from __future__ import annotations

import os
import shutil
from pathlib import Path

import yaml

from avlogs.errors import LogError
from avlogs.io import schema as s
from avlogs.io.atomic import atomic_path, write_atomic
from avlogs.io.reader import open_flight

__all__ = ["make_rosbag2_folder"]


def make_rosbag2_folder(
    flight_path: str | os.PathLike[str], out_dir: str | os.PathLike[str]
) -> Path:
    """Write ``out_dir`` as a rosbag2 (version 8, storage ``mcap``) folder of a flight.

    Returns:
        The folder, openable with ``rosbags.highlevel.AnyReader([out_dir])``.
    """
    flight = open_flight(flight_path)
    out = Path(out_dir)
    if out.exists() and any(out.iterdir()):
        raise LogError(f"Bag folder {out} exists and is not empty; choose a new folder.")
    out.mkdir(parents=True, exist_ok=True)
    target = out / flight.path.name
    try:
        os.link(flight.path, target)
    except OSError:
        with atomic_path(target) as tmp:
            shutil.copyfile(flight.path, tmp)
    summary = flight.summary
    topics = [
        {
            "topic_metadata": {
                "name": t.topic,
                "type": t.msgtype,
                "serialization_format": s.MESSAGE_ENCODING,
                "offered_qos_profiles": [],
            },
            "message_count": t.count,
        }
        for t in summary.topics
    ]
    info = {
        "rosbag2_bagfile_information": {
            "version": 8,
            "storage_identifier": "mcap",
            "relative_file_paths": [target.name],
            "duration": {"nanoseconds": max(0, summary.end_ns - summary.start_ns)},
            "starting_time": {"nanoseconds_since_epoch": summary.start_ns},
            "message_count": summary.message_count,
            "topics_with_message_count": topics,
            "compression_format": "",
            "compression_mode": "",
            "files": [
                {
                    "path": target.name,
                    "starting_time": {"nanoseconds_since_epoch": summary.start_ns},
                    "duration": {"nanoseconds": max(0, summary.end_ns - summary.start_ns)},
                    "message_count": summary.message_count,
                }
            ],
            "custom_data": {},
            "ros_distro": "humble",
        }
    }
    write_atomic(out / "metadata.yaml", yaml.safe_dump(info, sort_keys=False))
    return out
