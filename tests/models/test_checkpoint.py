"""Checkpoints: round trip, optimizer state, and every way a checkpoint can be bad."""

from __future__ import annotations

import json
from pathlib import Path

import pytest
import torch

from avlogs.errors import ModelError
from avlogs.models import (
    CnnConfig,
    TrainConfig,
    build_model,
    load_checkpoint,
    load_model,
    save_checkpoint,
)
from avlogs.models.checkpoint import checkpoint_paths, optimizer_state_from_tensors
from avlogs.models.train import make_optimizer

CFG = CnnConfig(height_px=30, width_px=40)


def _trained(opt: str = "adam") -> tuple[torch.nn.Module, torch.optim.Optimizer]:
    model = build_model(CFG, seed=3)
    optim = make_optimizer(model, TrainConfig(optimizer=opt))  # type: ignore[arg-type]
    x = torch.rand(4, 3, 30, 40, generator=torch.Generator().manual_seed(0))
    for _ in range(2):
        optim.zero_grad()
        torch.nn.functional.cross_entropy(model(x), torch.tensor([0, 1, 2, 3])).backward()
        optim.step()
    return model, optim


@pytest.mark.parametrize("opt", ["adam", "sgd"])
def test_round_trip(tmp_path: Path, opt: str):
    model, optim = _trained(opt)
    js = save_checkpoint(tmp_path / "ck" / "last", model, optimizer=optim, meta={"epoch": 2})
    assert js == tmp_path / "ck" / "last.json"
    assert not list((tmp_path / "ck").glob("*.tmp"))
    ck = load_checkpoint(tmp_path / "ck" / "last.safetensors", expected=CFG, with_optimizer=True)
    assert ck.meta["epoch"] == 2 and ck.model_config == CFG
    for k, v in model.state_dict().items():
        assert torch.equal(ck.state_dict[k], v)
    fresh = make_optimizer(build_model(CFG, seed=0), TrainConfig(optimizer=opt))  # type: ignore[arg-type]
    fresh.load_state_dict(optimizer_state_from_tensors(ck.optimizer_tensors, ck.meta["_optimizer"]))
    a, b = optim.state_dict(), fresh.state_dict()
    assert a["param_groups"] == b["param_groups"]
    for pid, state in a["state"].items():
        for name, value in state.items():
            assert torch.equal(value, b["state"][pid][name]) if torch.is_tensor(value) else True
    loaded = load_model(tmp_path / "ck" / "last")
    assert not loaded.training
    x = torch.rand(2, 3, 30, 40)
    model.eval()
    assert torch.equal(loaded(x), model(x))


def test_weights_only_has_no_optimizer(tmp_path: Path):
    save_checkpoint(tmp_path / "best", build_model(CFG, seed=0))
    assert not checkpoint_paths(tmp_path / "best")[1].exists()
    with pytest.raises(ModelError, match="holds no optimizer state; it cannot be resumed"):
        load_checkpoint(tmp_path / "best", with_optimizer=True)


def test_missing(tmp_path: Path):
    with pytest.raises(ModelError, match=r"No checkpoint at .*nope\.json.*avlogs train"):
        load_checkpoint(tmp_path / "nope")


def test_corrupted_weights(tmp_path: Path):
    save_checkpoint(tmp_path / "last", build_model(CFG, seed=0))
    weights = tmp_path / "last.safetensors"
    data = bytearray(weights.read_bytes())
    data[-5] ^= 0xFF
    weights.write_bytes(bytes(data))
    with pytest.raises(ModelError, match="is corrupted or from another save: sha256"):
        load_checkpoint(tmp_path / "last")


def test_invalid_safetensors_with_matching_hash(tmp_path: Path):
    import hashlib

    save_checkpoint(tmp_path / "last", build_model(CFG, seed=0))
    junk = b"\x00" * 40
    (tmp_path / "last.safetensors").write_bytes(junk)
    record = json.loads((tmp_path / "last.json").read_text())
    record["weights_sha256"] = hashlib.sha256(junk).hexdigest()
    (tmp_path / "last.json").write_text(json.dumps(record))
    with pytest.raises(ModelError, match="is not valid safetensors"):
        load_checkpoint(tmp_path / "last")


def test_corrupted_json(tmp_path: Path):
    save_checkpoint(tmp_path / "last", build_model(CFG, seed=0))
    (tmp_path / "last.json").write_text('{"format": "avlogs-checkpoint/1", ')
    with pytest.raises(ModelError, match=r"last\.json is corrupted: not valid JSON"):
        load_checkpoint(tmp_path / "last")
    (tmp_path / "last.json").write_text('{"format": "avlogs-checkpoint/1"}')
    with pytest.raises(ModelError, match="lacks 'model_config'; the file is corrupted"):
        load_checkpoint(tmp_path / "last")


def test_not_a_checkpoint(tmp_path: Path):
    (tmp_path / "x.json").write_text('{"format": "something/else"}')
    with pytest.raises(ModelError, match="is not an avlogs checkpoint: format 'something/else'"):
        load_checkpoint(tmp_path / "x")


def test_other_architecture(tmp_path: Path):
    save_checkpoint(tmp_path / "last", build_model(CFG, seed=0))
    other = CnnConfig(height_px=60, width_px=40)
    with pytest.raises(ModelError, match=r"another architecture.*'height_px': \(30, 60\)"):
        load_checkpoint(tmp_path / "last", expected=other)


def test_weights_of_another_model(tmp_path: Path):
    save_checkpoint(tmp_path / "a", build_model(CFG, seed=0))
    save_checkpoint(tmp_path / "b", build_model(CnnConfig(height_px=60, width_px=40), seed=0))
    record = json.loads((tmp_path / "a.json").read_text())
    record["weights_sha256"] = json.loads((tmp_path / "b.json").read_text())["weights_sha256"]
    (tmp_path / "a.json").write_text(json.dumps(record))
    (tmp_path / "a.safetensors").write_bytes((tmp_path / "b.safetensors").read_bytes())
    with pytest.raises(ModelError, match="do not match the architecture in its JSON"):
        load_checkpoint(tmp_path / "a")


def test_save_errors(tmp_path: Path):
    with pytest.raises(ModelError, match="Checkpoints hold a PaperCnn, got Linear"):
        save_checkpoint(tmp_path / "x", torch.nn.Linear(2, 2))  # type: ignore[arg-type]
    with pytest.raises(ModelError, match="meta is not JSON-serialisable"):
        save_checkpoint(tmp_path / "x", build_model(CFG, seed=0), meta={"a": object()})


def test_bad_optimizer_key():
    with pytest.raises(ModelError, match="Bad optimizer state key 'junk'"):
        optimizer_state_from_tensors({"junk": torch.zeros(1)}, {"param_groups": []})
