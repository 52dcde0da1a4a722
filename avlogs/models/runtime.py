"""torch's run-time set-up, in one place: CPU threads, the device, determinism."""

from __future__ import annotations

from avlogs.errors import ConfigError

__all__ = ["make_deterministic", "resolve_device", "set_torch_threads", "single_thread"]


def set_torch_threads(threads: int) -> None:
    """Give torch ``threads`` CPU threads (intra-op).

    Raises:
        ConfigError: If ``threads < 1``.
    """
    if isinstance(threads, bool) or not isinstance(threads, int) or threads < 1:
        raise ConfigError(f"--threads must be >= 1, got {threads!r}.")
    import torch

    torch.set_num_threads(threads)


def single_thread() -> None:
    """One torch thread: the set-up of each process of a worker pool (no contention)."""
    set_torch_threads(1)


def resolve_device(name: str) -> str:
    """Map ``auto``/``cpu``/``cuda[:N]`` to a torch device string (``auto``: CUDA when
    available).

    Raises:
        ConfigError: If CUDA is asked for but not available, or the name is unknown.
    """
    import torch

    if name == "auto":
        return "cuda" if torch.cuda.is_available() else "cpu"
    if name.startswith("cuda") and not torch.cuda.is_available():
        raise ConfigError(f"--device {name}: CUDA is not available here; use --device cpu.")
    if name != "cpu" and not name.startswith("cuda"):
        raise ConfigError(f"--device {name!r} is unknown; use auto, cpu or cuda[:N].")
    return name


def make_deterministic(device: str) -> None:
    """Make cuDNN deterministic on CUDA devices (nothing to do on the CPU)."""
    if device.startswith("cuda"):
        import torch

        torch.backends.cudnn.deterministic = True
        torch.backends.cudnn.benchmark = False
