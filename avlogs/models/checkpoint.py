"""Checkpoints: weights as safetensors, everything else as JSON, written atomically.

A checkpoint ``NAME`` is three files in one folder:

- ``NAME.safetensors``: the model's ``state_dict`` (float tensors, no pickle);
- ``NAME.optim.safetensors``: the optimizer's tensor state flattened to
  ``state.<param index>.<name>`` (absent for a weights-only checkpoint);
- ``NAME.json``: format tag, the model config, the sha256 of both tensor files, and a
  free ``meta`` mapping (training config, class names, dataset key, epoch, history,
  optimizer hyper-parameters and non-tensor state); strict JSON, so a NaN or infinite
  number in ``meta`` is saved as ``null`` and comes back as None.

Each file is written to a temporary name and moved into place with ``os.replace``; the
JSON goes last and records the sha256 of the tensor files, so a checkpoint torn by a
crash between two renames is detected on load instead of silently mixing two epochs.
Loading reads JSON and safetensors only: it never unpickles anything.
"""

from __future__ import annotations

import hashlib
import json
import os
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Final

import torch
from safetensors import SafetensorError
from safetensors.torch import load as st_load
from safetensors.torch import save as st_save
from torch import nn

from avlogs.errors import ModelError
from avlogs.io.atomic import write_atomic
from avlogs.io.jsonutil import dumps_strict
from avlogs.models.config import CnnConfig
from avlogs.models.network import PaperCnn, build_model

__all__ = [
    "CHECKPOINT_FORMAT",
    "Checkpoint",
    "checkpoint_paths",
    "load_checkpoint",
    "load_model",
    "optimizer_state_from_tensors",
    "optimizer_state_to_tensors",
    "save_checkpoint",
]

#: Value of the ``format`` key of a checkpoint's JSON.
CHECKPOINT_FORMAT: Final = "avlogs-checkpoint/1"


@dataclass(frozen=True, slots=True, eq=False)
class Checkpoint:
    """A loaded checkpoint.

    Attributes:
        path: The ``NAME.json`` file.
        model_config: The network's shape.
        state_dict: Model weights by parameter name (CPU tensors).
        optimizer_tensors: Flattened optimizer tensors (empty for weights only).
        meta: The free ``meta`` mapping saved with it.
    """

    path: Path
    model_config: CnnConfig
    state_dict: dict[str, torch.Tensor]
    optimizer_tensors: dict[str, torch.Tensor] = field(default_factory=dict)
    meta: dict[str, Any] = field(default_factory=dict)

    def build_model(self) -> PaperCnn:
        """Return a :class:`PaperCnn` with these weights, in eval mode."""
        model = build_model(self.model_config, seed=0)
        model.load_state_dict(self.state_dict, strict=True)
        return model.eval()


def checkpoint_paths(stem: str | os.PathLike[str]) -> tuple[Path, Path, Path]:
    """Return (weights, optimizer, json) paths of checkpoint ``stem`` (no suffix)."""
    s = Path(stem)
    if s.suffix in (".json", ".safetensors"):
        s = s.with_suffix("")
    return (
        s.with_name(s.name + ".safetensors"),
        s.with_name(s.name + ".optim.safetensors"),
        s.with_name(s.name + ".json"),
    )


def _write_atomic(path: Path, data: bytes) -> None:
    write_atomic(path, data)


def optimizer_state_to_tensors(
    state: dict[str, Any],
) -> tuple[dict[str, torch.Tensor], dict[str, Any]]:
    """Flatten ``optimizer.state_dict()`` into tensors and JSON-ready data.

    Returns:
        (tensors keyed ``state.<param>.<name>``, {"param_groups": ..., "scalars": ...})
        where scalars are non-tensor per-parameter values (e.g. SGD's ``momentum_buffer``
        None) keyed the same way.
    """
    tensors: dict[str, torch.Tensor] = {}
    scalars: dict[str, Any] = {}
    for pid, pstate in state["state"].items():
        for name, value in pstate.items():
            key = f"state.{pid}.{name}"
            if isinstance(value, torch.Tensor):
                tensors[key] = value.detach().cpu().contiguous()
            else:
                scalars[key] = value
    return tensors, {"param_groups": state["param_groups"], "scalars": scalars}


def optimizer_state_from_tensors(
    tensors: dict[str, torch.Tensor], info: dict[str, Any]
) -> dict[str, Any]:
    """Rebuild an ``optimizer.state_dict()`` from :func:`optimizer_state_to_tensors` output.

    Raises:
        ModelError: If a key does not have the ``state.<param>.<name>`` form.
    """
    state: dict[int, dict[str, Any]] = {}
    for key, value in [*tensors.items(), *info.get("scalars", {}).items()]:
        parts = key.split(".", 2)
        if len(parts) != 3 or parts[0] != "state" or not parts[1].isdigit():
            raise ModelError(f"Bad optimizer state key {key!r}; expected 'state.<int>.<name>'.")
        state.setdefault(int(parts[1]), {})[parts[2]] = value
    # JSON turned tuples (Adam's betas) into lists; torch's own state_dict has tuples.
    groups = [
        {k: (tuple(v) if isinstance(v, list) and k != "params" else v) for k, v in g.items()}
        for g in info["param_groups"]
    ]
    return {"state": state, "param_groups": groups}


def save_checkpoint(
    stem: str | os.PathLike[str],
    model: PaperCnn,
    *,
    optimizer: torch.optim.Optimizer | None = None,
    meta: dict[str, Any] | None = None,
) -> Path:
    """Write checkpoint ``stem`` (three files, each atomically; the JSON last).

    Args:
        stem: Path without suffix, e.g. ``runs/x/checkpoints/last``.
        model: The network (its ``config`` is saved).
        optimizer: Optimizer whose state to save for resuming, or None.
        meta: JSON-ready data stored under ``meta``.

    Returns:
        The JSON path.

    Raises:
        ModelError: If ``model`` is not a PaperCnn or ``meta`` is not JSON-serialisable.
    """
    if not isinstance(model, PaperCnn):
        raise ModelError(f"Checkpoints hold a PaperCnn, got {type(model).__name__}.")
    weights, optim, js = checkpoint_paths(stem)
    weights.parent.mkdir(parents=True, exist_ok=True)
    state = {k: v.detach().cpu().contiguous() for k, v in model.state_dict().items()}
    wbytes = st_save(state)
    record: dict[str, Any] = {
        "format": CHECKPOINT_FORMAT,
        "model_config": model.config.to_dict(),
        "weights_sha256": hashlib.sha256(wbytes).hexdigest(),
        "optimizer_sha256": None,
        "optimizer": None,
        "meta": meta or {},
    }
    obytes: bytes | None = None
    if optimizer is not None:
        tensors, info = optimizer_state_to_tensors(optimizer.state_dict())
        obytes = st_save(tensors)
        record["optimizer_sha256"] = hashlib.sha256(obytes).hexdigest()
        record["optimizer"] = info
    try:
        # Strict JSON: NaN (val_loss without a validation set) is written null.
        text = dumps_strict(record, indent=1, sort_keys=True)
    except (TypeError, ValueError, RecursionError) as err:
        raise ModelError(f"Checkpoint meta is not JSON-serialisable: {err}.") from err
    _write_atomic(weights, wbytes)
    if obytes is not None:
        _write_atomic(optim, obytes)
    else:
        optim.unlink(missing_ok=True)
    _write_atomic(js, text.encode())
    return js


def _read_tensors(path: Path, expected_sha: str, what: str) -> dict[str, torch.Tensor]:
    try:
        data = path.read_bytes()
    except OSError as err:
        raise ModelError(
            f"Cannot read the {what} file {path}: {err.strerror}; the checkpoint is incomplete."
        ) from err
    actual = hashlib.sha256(data).hexdigest()
    if actual != expected_sha:
        raise ModelError(
            f"Checkpoint {what} file {path} is corrupted or from another save: sha256 "
            f"{actual[:16]}…, its JSON says {expected_sha[:16]}…. Use another checkpoint "
            "(best/last) or retrain."
        )
    try:
        return dict(st_load(data))
    except (SafetensorError, ValueError, RuntimeError) as err:
        raise ModelError(f"Checkpoint {what} file {path} is not valid safetensors: {err}.") from err


def load_checkpoint(
    path: str | os.PathLike[str],
    *,
    expected: CnnConfig | None = None,
    with_optimizer: bool = False,
) -> Checkpoint:
    """Load and check a checkpoint (JSON + safetensors; nothing is unpickled).

    Args:
        path: The checkpoint's stem or any of its files (``.json``, ``.safetensors``).
        expected: If given, the architecture the caller needs; a different one raises.
        with_optimizer: Also load the optimizer tensors.

    Returns:
        The checkpoint, its weights checked against the config's architecture.

    Raises:
        ModelError: If a file is missing, corrupted (bad JSON, bad safetensors, sha256
            mismatch), not an avlogs checkpoint, or for another architecture than
            ``expected`` or than the weights themselves.
    """
    weights, optim, js = checkpoint_paths(path)
    try:
        record = json.loads(js.read_text(encoding="utf-8"))
    except OSError as err:
        raise ModelError(
            f"No checkpoint at {js} ({err.strerror}); train first (`avlogs train`) or pass "
            "--checkpoint best|last."
        ) from err
    except (ValueError, UnicodeDecodeError) as err:
        raise ModelError(f"Checkpoint file {js} is corrupted: not valid JSON ({err}).") from err
    if not isinstance(record, dict) or record.get("format") != CHECKPOINT_FORMAT:
        got = record.get("format") if isinstance(record, dict) else type(record).__name__
        raise ModelError(
            f"{js} is not an avlogs checkpoint: format {got!r}, expected {CHECKPOINT_FORMAT!r}."
        )
    try:
        config = CnnConfig.from_dict(dict(record["model_config"]))
        weights_sha = str(record["weights_sha256"])
    except (KeyError, TypeError) as err:
        raise ModelError(f"Checkpoint {js} lacks {err}; the file is corrupted.") from err
    if expected is not None and config != expected:
        diff = {
            k: (v, expected.to_dict()[k])
            for k, v in config.to_dict().items()
            if v != expected.to_dict()[k]
        }
        raise ModelError(
            f"Checkpoint {js} is for another architecture: (checkpoint, expected) differ in "
            f"{diff}. Use a checkpoint of this run or rebuild the model from the checkpoint."
        )
    state = _read_tensors(weights, weights_sha, "weights")
    _check_state(state, config, weights)
    otensors: dict[str, torch.Tensor] = {}
    if with_optimizer:
        osha = record.get("optimizer_sha256")
        if osha is None:
            raise ModelError(f"Checkpoint {js} holds no optimizer state; it cannot be resumed.")
        otensors = _read_tensors(optim, str(osha), "optimizer")
    meta = dict(record.get("meta") or {})
    if record.get("optimizer") is not None:
        meta["_optimizer"] = record["optimizer"]
    return Checkpoint(js, config, state, otensors, meta)


def _check_state(state: dict[str, torch.Tensor], config: CnnConfig, path: Path) -> None:
    reference: nn.Module = build_model(config, seed=0)
    want = {k: tuple(v.shape) for k, v in reference.state_dict().items()}
    have = {k: tuple(v.shape) for k, v in state.items()}
    if want != have:
        diff = sorted(
            f"{k}: {have.get(k)} vs {want.get(k)}"
            for k in set(want) | set(have)
            if want.get(k) != have.get(k)
        )
        raise ModelError(
            f"Weights in {path} do not match the architecture in its JSON "
            f"(saved vs expected shapes: {diff[:3]}); the files are from different models."
        )


def load_model(path: str | os.PathLike[str], *, expected: CnnConfig | None = None) -> PaperCnn:
    """Load a checkpoint's network, in eval mode (see :func:`load_checkpoint`).

    Raises:
        ModelError: As :func:`load_checkpoint`.
    """
    return load_checkpoint(path, expected=expected).build_model()
