"""Run an iterator ahead in a background thread, so reading overlaps decoding.

JPEG decoding (``cv2.imdecode``) and CRC checks (``zlib.crc32``) release the GIL, so
on two or more cores the MCAP parsing and CDR decoding of the next frames proceed
while the current frame decodes.
"""

from __future__ import annotations

import queue
import threading
from collections.abc import Iterator
from typing import TypeVar

__all__ = ["prefetch"]

T = TypeVar("T")

_DONE = object()


def prefetch(items: Iterator[T], depth: int) -> Iterator[T]:
    """Yield ``items`` in order, produced up to ``depth`` ahead by a worker thread.

    An exception in the producer is re-raised in the consumer at the position it
    happened. Closing the returned generator early stops the producer.
    ``depth <= 0`` yields directly, without a thread.
    """
    if depth <= 0:
        yield from items
        return
    q: queue.Queue[object] = queue.Queue(maxsize=depth)
    stop = threading.Event()

    def put(item: object) -> bool:
        while not stop.is_set():
            try:
                q.put(item, timeout=0.05)
                return True
            except queue.Full:
                continue
        return False

    def produce() -> None:
        try:
            for item in items:
                if not put(item):
                    return
        except BaseException as err:  # forwarded to the consumer, raised there
            put(_Raised(err))
            return
        put(_DONE)

    worker = threading.Thread(target=produce, name="avlogs-prefetch", daemon=True)
    worker.start()
    try:
        while True:
            item = q.get()
            if item is _DONE:
                return
            if isinstance(item, _Raised):
                raise item.err
            yield item  # type: ignore[misc]
    finally:
        stop.set()
        worker.join()


class _Raised:
    __slots__ = ("err",)

    def __init__(self, err: BaseException) -> None:
        self.err = err
