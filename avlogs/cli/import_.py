"""``avlogs import SRC --out flight.mcap``: a ROS bag or MCAP log as an avlogs flight.

Convert a real flight (ROS 1 .bag, ROS 2 bag folder with sqlite3 or mcap storage, or a
bare .mcap) into an avlogs flight log. Defaults follow the bebop_autonomy driver's
topics; raw images are encoded to JPEG, odometry becomes the camera pose. The summary
lists what was imported and what was skipped.
"""

from __future__ import annotations

import argparse
import json
from typing import TYPE_CHECKING, Any

from avlogs.cli._common import add_verb, flags, in_path, integer, name, out_file
from avlogs.io.schema import BEBOP_TOPICS as DEFAULT_TOPICS

if TYPE_CHECKING:
    from avlogs.io.bags import ImportReport

#: The verb's line in ``avlogs --help``.
SUMMARY = "convert a ROS 1 bag, ROS 2 bag folder or MCAP log into a flight log"


def add_parser(sub: Any) -> None:
    """Register the ``import`` verb."""
    p = add_verb(sub, "import", SUMMARY, __doc__ or "")
    p.add_argument("source", type=in_path, metavar="SRC", help="bag file, bag folder or .mcap")
    p.add_argument(
        "--out", type=out_file, required=True, metavar="FILE", help="flight log to write (.mcap)"
    )
    p.add_argument("--label", type=name, default="unknown", help="object class of the flight")
    p.add_argument(
        "--id", dest="flight_id", type=name, default=None, help="flight id (default: SRC's name)"
    )
    p.add_argument(
        "--image-topic",
        default=None,
        help=f"camera topic (default: the first of {list(DEFAULT_TOPICS['image'])} present)",
    )
    p.add_argument("--pose-topic", default=DEFAULT_TOPICS["pose"], help="Odometry/PoseStamped")
    p.add_argument("--cmd-topic", default=DEFAULT_TOPICS["cmd"], help="Twist commands")
    p.add_argument("--takeoff-topic", default=DEFAULT_TOPICS["takeoff"], help="Empty")
    p.add_argument("--land-topic", default=DEFAULT_TOPICS["land"], help="Empty")
    p.add_argument("--camera-info-topic", default=DEFAULT_TOPICS["camera_info"], help="CameraInfo")
    p.add_argument(
        "--jpeg-quality", type=integer(1, 100), default=95, help="for raw images (1-100)"
    )
    p.add_argument(
        "--pose-is-camera",
        action="store_true",
        help="the pose topic is already the camera optical frame (no body→camera rotation)",
    )
    p.add_argument("--json", action="store_true", help="print the report as JSON")


def _text(r: ImportReport) -> str:
    lines = [f"imported {r.source} ({r.source_format}) into {r.out}"]
    for topic, n in r.imported.items():
        lines.append(f"  + {topic:<28} {n:>7}")
    for topic, msgtype, n, why in r.skipped:
        lines.append(f"  - {topic:<28} {n:>7}  {msgtype}: skipped, {why}")
    lines.extend(f"  note: {n}" for n in r.notes)
    return "\n".join(lines)


def run(args: argparse.Namespace) -> int:
    """Import and print the summary."""
    from avlogs.io.bags import ImportConfig, import_log

    topics = "image_topic pose_topic cmd_topic takeoff_topic land_topic camera_info_topic"
    config = ImportConfig(**flags(args, f"label flight_id {topics} jpeg_quality pose_is_camera"))
    report = import_log(args.source, args.out, config)
    if args.json:
        print(
            json.dumps(
                {
                    "source": str(report.source),
                    "out": str(report.out),
                    "format": report.source_format,
                    "imported": report.imported,
                    "skipped": [list(x) for x in report.skipped],
                    "notes": list(report.notes),
                },
                sort_keys=True,
            )
        )
    else:
        print(_text(report))
    return 0
