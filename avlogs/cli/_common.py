"""What every verb's parser shares: how a verb is registered, and the flag types.

Every flag value is checked by its argparse ``type`` while the command line is parsed,
before any verb writes anything, so a bad value is refused with one ``error:`` line
naming the flag and leaves nothing behind. Numbers are finite and in range (sizes have an
upper bound, so no value runs the machine out of memory), lists have no repeats, names
have no path separators, output paths are checked for their kind and writability.
"""

from __future__ import annotations

import argparse
import math
import os
import re
from collections.abc import Callable, Sequence
from pathlib import Path
from typing import TYPE_CHECKING, Any, Final

if TYPE_CHECKING:
    from avlogs.executor import Executor

__all__ = [
    "EXECUTOR_KINDS",
    "SEED_MAX",
    "add_executor_flags",
    "add_verb",
    "choice_list",
    "executor_from",
    "flags",
    "in_dir",
    "in_path",
    "integer",
    "name",
    "name_list",
    "number",
    "number_list",
    "out_dir",
    "out_file",
    "plain",
    "ray_address",
    "seed",
]

#: Seeds are unsigned 32-bit integers (what every generator avlogs seeds accepts).
SEED_MAX = 2**32 - 1

#: ``--executor`` choices: :data:`avlogs.executor.EXECUTORS`, written out here so that
#: parsing does not import the executor (a test keeps the two equal).
EXECUTOR_KINDS: Final = ("local", "ray")

_HOST = re.compile(r"[A-Za-z0-9]([A-Za-z0-9.-]{0,252})?|\[[0-9A-Fa-f:.]{2,45}\]")

_ROLE = re.compile(r":[a-z]+:`~?([^`]+)`")


def plain(text: str) -> str:
    """A docstring as plain text for ``--help``: no reST roles or double backquotes."""
    text = _ROLE.sub(lambda m: f"`{m.group(1).rsplit('.', 1)[-1]}`", text)
    return text.replace("``", "`")


class _HelpFormatter(argparse.HelpFormatter):
    """Adds ``(default: X)`` only where a default means something and help lacks one."""

    def _get_help_string(self, action: argparse.Action) -> str | None:
        text = action.help or ""
        default = action.default
        shown = not (
            action.required
            or default is None
            or default is False
            or default == ""
            or default is argparse.SUPPRESS
            or not action.option_strings
            or "default" in text
            or "%(default)" in text
        )
        return f"{text} (default: %(default)s)" if shown else text


def add_verb(sub: Any, name: str, summary: str, description: str) -> argparse.ArgumentParser:
    """Register verb ``name`` (one line for ``avlogs --help``, a paragraph for its own)."""
    parser: argparse.ArgumentParser = sub.add_parser(
        name, help=summary, description=plain(description), formatter_class=_HelpFormatter
    )
    return parser


def add_action(sub: Any, name: str, summary: str) -> argparse.ArgumentParser:
    """Register the sub-action ``name`` of a verb (``avlogs data verify``)."""
    parser: argparse.ArgumentParser = sub.add_parser(
        name, help=summary, description=summary, formatter_class=_HelpFormatter
    )
    return parser


def flags(args: argparse.Namespace, names: str) -> dict[str, Any]:
    """The parsed values of the space-separated flag ``names`` (argparse dests), as
    keyword arguments for the library call a verb makes; ``progress`` is ``not quiet``."""
    out = {name: getattr(args, name) for name in names.split()}
    if hasattr(args, "quiet"):
        out["progress"] = not args.quiet
    return out


def _num(value: float) -> str:
    return str(int(value)) if float(value).is_integer() and abs(value) < 1e15 else f"{value:g}"


def _range(low: float | None, high: float | None, low_open: bool) -> str:
    if low is not None and high is not None:
        return f"in {'(' if low_open else '['}{_num(low)}, {_num(high)}]"
    if low is not None:
        return f"{'>' if low_open else '>='} {_num(low)}"
    return f"<= {_num(high)}" if high is not None else "finite"


def integer(low: int | None = 0, high: int | None = None) -> Callable[[str], int]:
    """An argparse type: a whole number in ``[low, high]`` (written as digits)."""

    def parse(text: str) -> int:
        try:
            value = int(text.strip(), 10)
        except ValueError:
            raise argparse.ArgumentTypeError(
                f"expected a whole number {_range(low, high, False)}, got {text!r}"
            ) from None
        if (low is not None and value < low) or (high is not None and value > high):
            raise argparse.ArgumentTypeError(
                f"expected a whole number {_range(low, high, False)}, got {text}"
            )
        return value

    parse.__name__ = "integer"
    return parse


def seed(text: str) -> int:
    """An argparse type: a seed, a whole number in ``[0, 2**32 - 1]``."""
    return integer(0, SEED_MAX)(text)


def seed_list(text: str) -> tuple[int, ...]:
    """An argparse type: a comma list of distinct seeds, at least one and at most 20."""
    items = _items(text)
    if not items:
        raise argparse.ArgumentTypeError(f"expected a comma list of seeds, got {text!r}")
    if len(items) > 20:
        raise argparse.ArgumentTypeError(f"{text!r} gives {len(items)} seeds; at most 20")
    values = tuple(seed(v) for v in items)
    _no_repeats(values, text)
    return values


def number(
    low: float | None = None, high: float | None = None, *, low_open: bool = False
) -> Callable[[str], float]:
    """An argparse type: a finite number in ``[low, high]`` (``(low, high]`` if open)."""
    what = f"a finite number {_range(low, high, low_open)}".replace(" finite", "")

    def parse(text: str) -> float:
        try:
            value = float(text)
        except ValueError:
            raise argparse.ArgumentTypeError(f"expected {what}, got {text!r}") from None
        ok = math.isfinite(value)
        if ok and low is not None:
            ok = value > low if low_open else value >= low
        if ok and high is not None:
            ok = value <= high
        if not ok:
            raise argparse.ArgumentTypeError(f"expected {what}, got {text}")
        return value

    parse.__name__ = "number"
    return parse


def _items(text: str) -> list[str]:
    return [v.strip() for v in text.split(",") if v.strip()]


def _no_repeats(items: Sequence[object], text: str) -> None:
    seen = [v for i, v in enumerate(items) if v in items[:i]]
    if seen:
        raise argparse.ArgumentTypeError(f"{seen[0]} is given twice in {text!r}")


def choice_list(choices: Sequence[str]) -> Callable[[str], tuple[str, ...]]:
    """An argparse type: a comma list of distinct members of ``choices``, at least one."""

    def parse(text: str) -> tuple[str, ...]:
        items = _items(text)
        if not items:
            raise argparse.ArgumentTypeError(f"expected a comma list of {', '.join(choices)}")
        bad = [v for v in items if v not in choices]
        if bad:
            raise argparse.ArgumentTypeError(
                f"{bad[0]!r} is not one of {', '.join(choices)} (in {text!r})"
            )
        _no_repeats(items, text)
        return tuple(items)

    parse.__name__ = "choice list"
    return parse


def number_list(
    low: float, high: float, *, low_open: bool = False, empty: bool = False
) -> Callable[[str], tuple[float, ...]]:
    """An argparse type: a comma list of distinct numbers in ``[low, high]`` (or
    ``(low, high]``); ``empty`` allows no number at all."""
    one = number(low, high, low_open=low_open)

    def parse(text: str) -> tuple[float, ...]:
        items = _items(text)
        if not items and not empty:
            raise argparse.ArgumentTypeError(
                f"expected numbers {_range(low, high, low_open)}, got {text!r}"
            )
        values = tuple(one(v) for v in items)
        _no_repeats(values, text)
        return values

    parse.__name__ = "number list"
    return parse


def name(text: str) -> str:
    """An argparse type: a name that is safe as part of a file name (a label, an id)."""
    if not text or text in {".", ".."} or any(c in text for c in "/\\\0") or text != text.strip():
        raise argparse.ArgumentTypeError(
            f"expected a name without path separators, '..' or surrounding spaces, got {text!r}"
        )
    return text


def name_list(text: str) -> tuple[str, ...]:
    """An argparse type: a comma list of distinct names, at least one."""
    items = _items(text)
    if not items:
        raise argparse.ArgumentTypeError("expected a comma list of names, got none")
    values = tuple(name(v) for v in items)
    _no_repeats(values, text)
    return values


def _writable_parent(path: Path) -> None:
    """Refuse ``path`` when its nearest existing ancestor is not a writable folder."""
    parent = path.absolute().parent
    while not parent.exists():
        parent = parent.parent
    if not parent.is_dir():
        raise argparse.ArgumentTypeError(f"{path}: {parent} is a file, not a folder")
    if not os.access(parent, os.W_OK | os.X_OK):
        raise argparse.ArgumentTypeError(
            f"{path}: cannot write in {parent} (read-only or no permission); choose another place"
        )


def out_dir(text: str) -> Path:
    """An argparse type: an output folder (created if missing; never an existing file)."""
    if not text:
        raise argparse.ArgumentTypeError("expected a folder, got ''")
    path = Path(text)
    if path.exists() and not path.is_dir():
        raise argparse.ArgumentTypeError(f"{path} is a file; --out is a folder here")
    if path.is_dir():
        if not os.access(path, os.W_OK | os.X_OK):
            raise argparse.ArgumentTypeError(
                f"cannot write in {path} (read-only or no permission); choose another folder"
            )
    else:
        _writable_parent(path)
    return path


def out_file(text: str) -> Path:
    """An argparse type: an output file (replaced if present; never an existing folder)."""
    if not text:
        raise argparse.ArgumentTypeError("expected a file name, got ''")
    path = Path(text)
    if path.is_dir():
        raise argparse.ArgumentTypeError(f"{path} is a folder; --out is a file here")
    _writable_parent(path)
    return path


def in_path(text: str) -> Path:
    """An argparse type: an input file or folder that exists."""
    path = Path(text)
    if not text or not path.exists():
        raise argparse.ArgumentTypeError(f"no such file or folder: {text!r}")
    return path


def in_dir(text: str) -> Path:
    """An argparse type: an input folder that exists."""
    path = in_path(text)
    if not path.is_dir():
        raise argparse.ArgumentTypeError(f"{path} is not a folder")
    return path


def ray_address(text: str) -> str:
    """An argparse type: a Ray head node's ``HOST:PORT`` (port 1-65535), or ``auto``."""
    if text == "auto":
        return text
    host, sep, port = text.rpartition(":")
    ok = bool(sep) and _HOST.fullmatch(host) is not None and port.isascii() and port.isdigit()
    if not ok or not 0 < int(port) < 65536:
        raise argparse.ArgumentTypeError(
            "expected HOST:PORT of a Ray head node (e.g. 10.0.0.5:6379, as `ray start"
            f" --head` prints it) or auto, got {text[:80]!r}"
        )
    return text


def add_executor_flags(parser: argparse.ArgumentParser, what: str) -> None:
    """Add ``--executor`` and ``--ray-address``: where ``what`` (the verb's tasks) run."""
    parser.add_argument(
        "--executor",
        choices=EXECUTOR_KINDS,
        default="local",
        help=f"where {what} run: local (a pool of --workers processes) or ray (Ray tasks, on"
        " a local Ray or the cluster of --ray-address; needs pip install 'avlogs[ray]')",
    )
    parser.add_argument(
        "--ray-address",
        type=ray_address,
        default=None,
        metavar="HOST:PORT",
        help="with --executor ray: the head node of a running Ray cluster, or auto;"
        " --workers tasks run at once (default: start a local Ray of --workers CPUs)",
    )


def executor_from(
    args: argparse.Namespace, initializer: Callable[[], None] | None = None
) -> Executor:
    """The executor that ``--executor``, ``--ray-address`` and ``--workers`` name; the
    caller closes it. A cluster is joined here, before the verb writes anything (a bad
    address or token fails first); a local Ray starts at the first task, if any.

    Raises:
        ConfigError: ``--ray-address`` without ``--executor ray``, or Ray not installed.
        ExecutorError: The cluster at ``--ray-address`` cannot be joined.
    """
    from avlogs.executor import RayExecutor, make_executor

    executor = make_executor(
        args.executor, args.workers, initializer=initializer, address=args.ray_address
    )
    if isinstance(executor, RayExecutor) and executor.address is not None:
        try:
            executor.start()
        except BaseException:
            executor.close()
            raise
    return executor
