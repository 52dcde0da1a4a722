"""The avlogs error hierarchy: one root, one error type per layer.

Every error raised for bad input is a subclass of :class:`AvlogsError`, mixed with the
fitting built-in where one fits, so ``except ValueError`` still works for callers that
expect it. Messages say what was wrong, show the value, and say what to do. The CLI
catches :class:`AvlogsError` only and prints one ``error:`` line; anything else is a bug.
"""

from __future__ import annotations

__all__ = [
    "AvlogsError",
    "ConfigError",
    "EvalError",
    "ExecutorError",
    "LogError",
    "LogFormatError",
    "LogTruncatedError",
    "ModelError",
    "PerceptionError",
    "ReplayError",
    "ReportError",
    "SimError",
    "TopicNotFoundError",
    "ViewError",
]


class AvlogsError(Exception):
    """Root of every error avlogs raises for bad input or a bad environment."""


class ConfigError(AvlogsError, ValueError):
    """A configuration or command-line value is invalid (cli and config layer)."""


class ExecutorError(AvlogsError):
    """Tasks cannot run: a cluster that cannot be reached, or a task lost more often than
    its retries allow (a worker process or node that keeps dying)."""


class LogError(AvlogsError):
    """A flight log cannot be read or written (io layer)."""


class LogFormatError(LogError, ValueError):
    """A file is not a valid flight log: not MCAP, empty, or with bad content."""


class LogTruncatedError(LogFormatError):
    """An MCAP file that starts well but ends early (crash, battery, copy cut short)."""


class TopicNotFoundError(LogError, KeyError):
    """A topic the operation needs is not in the log."""

    def __str__(self) -> str:  # KeyError would quote the message; keep it readable
        return str(self.args[0]) if self.args else ""


class SimError(AvlogsError):
    """The simulator cannot build, render or record a flight (sim layer)."""


class PerceptionError(AvlogsError, ValueError):
    """An image or perception config is unusable (perception layer)."""


class ModelError(AvlogsError):
    """A model, checkpoint or training setup is unusable (models layer)."""


class ReplayError(AvlogsError):
    """A replay cannot run: bad view index, grid, or controller setup (replay layer)."""


class EvalError(AvlogsError, ValueError):
    """Results cannot be evaluated: bad tables, labels or metric arguments (eval layer)."""


class ReportError(AvlogsError):
    """A report cannot be produced from the given results (report layer)."""


class ViewError(AvlogsError):
    """A rerun recording cannot be produced (viz layer)."""
