"""CDR encoding and decoding of the ROS 2 messages of a flight log.

We use rosbags' typestore as the one CDR codec of avlogs, rather than
mcap-ros2-support, because (1) the same typestore decodes ROS 1 bags for ``avlogs
import``, so one codec covers every input; (2) it serialises as well as deserialises,
with typed message classes, where mcap-ros2-support's writer cannot share its
decoder's types; (3) its ``generate_msgdef`` gives the exact ``ros2msg`` schema text. The
two produce byte-identical CDR (checked in the tests with mcap-ros2-support's decoder).
It plugs into the ``mcap`` reader through :class:`CdrDecoderFactory`.
"""

from __future__ import annotations

from collections.abc import Callable
from functools import cache
from typing import TYPE_CHECKING, Any

from mcap.decoder import DecoderFactory
from mcap.records import Schema

if TYPE_CHECKING:
    from rosbags.typesys.store import Typestore

from avlogs.io import schema as s

__all__ = ["CdrDecoderFactory", "deserialize", "msgdef", "serialize", "typestore"]


@cache
def typestore() -> Typestore:
    """Return the shared ROS 2 (Humble) typestore (built on first use: 0.1 s)."""
    from rosbags.typesys import Stores, get_typestore

    return get_typestore(Stores.ROS2_HUMBLE)


@cache
def msgdef(typename: str) -> str:
    """Return the ``ros2msg`` schema text of ``typename`` (with its dependencies)."""
    text, _ = typestore().generate_msgdef(typename, ros_version=2)
    return text


def serialize(msg: Any, typename: str) -> bytes:
    """Encode a typestore message object as CDR (little endian)."""
    return bytes(typestore().serialize_cdr(msg, typename))


def deserialize(data: bytes | memoryview, typename: str) -> Any:
    """Decode CDR bytes into a typestore message object."""
    return typestore().deserialize_cdr(data, typename)


class CdrDecoderFactory(DecoderFactory):
    """Decode ``cdr`` messages of ``ros2msg`` schemas known to the ROS 2 typestore."""

    def decoder_for(
        self, message_encoding: str, schema: Schema | None
    ) -> Callable[[bytes], Any] | None:
        if message_encoding != s.MESSAGE_ENCODING or schema is None:
            return None
        if schema.encoding != s.SCHEMA_ENCODING or schema.name not in typestore().types:
            return None
        name = schema.name
        return lambda data: deserialize(data, name)
