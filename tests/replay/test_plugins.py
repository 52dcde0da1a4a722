"""User controllers: specs loaded by module or file, checked, named, carried to workers,
refused with one clear message; and the worked example of docs/controllers.md, run as
written through ``avlogs replay --controller``."""

from __future__ import annotations

import json
import pickle
import re
import textwrap
from dataclasses import replace
from pathlib import Path

import pandas as pd
import pytest

from avlogs.cli.main import main
from avlogs.errors import ConfigError, ReplayError
from avlogs.models import CnnConfig, build_model
from avlogs.models.checkpoint import save_checkpoint
from avlogs.models.run_folder import write_run_config
from avlogs.replay.engine import EpisodeConfig
from avlogs.replay.experiment import Experiment
from avlogs.replay.plugins import ControllerSpec, load_controller, resolve_controller
from avlogs.replay.run import ReplayConfig, make_controller, replay

DOC = Path(__file__).resolve().parents[2] / "docs" / "controllers.md"

GOOD = """
import numpy as np

from avlogs.replay.controllers import Move, Observation


class Right:
    name = "right"

    def reset(self, rng: np.random.Generator) -> None:
        self.rng = rng

    def act(self, obs: Observation) -> Move | None:
        return Move(3, 0) if obs.step < 2 else None
"""


def write(path: Path, text: str) -> Path:
    path.write_text(textwrap.dedent(text), encoding="utf-8")
    return path


def test_file_spec_is_made_absolute_and_named(tmp_path, monkeypatch):
    write(tmp_path / "mine.py", GOOD)
    monkeypatch.chdir(tmp_path)
    spec = resolve_controller("mine.py:Right")
    assert spec == ControllerSpec(f"{tmp_path / 'mine.py'}:Right", "right")
    c = load_controller(spec.spec)
    assert c.name == "right" and callable(c.act)


def test_module_spec(tmp_path, monkeypatch):
    pkg = tmp_path / "mypkg"
    pkg.mkdir()
    write(pkg / "__init__.py", "")
    write(pkg / "ctl.py", GOOD)
    monkeypatch.syspath_prepend(str(tmp_path))
    assert resolve_controller("mypkg.ctl:Right") == ControllerSpec("mypkg.ctl:Right", "right")


RESET = "    def reset(self, rng): pass\n"
ACT = "    def act(self, obs): pass\n"
BAD_CLASSES = {
    "no_act": ("class C:\n    name = 'c'\n" + RESET, r"protocol's act\(\) \(it needs"),
    "no_methods": ("class C:\n    name = 'c'\n", r"protocol's reset\(\) and act\(\)"),
    "no_name": ("class C:\n" + RESET + ACT, r"C\.name is None"),
    "comma": ("class C:\n    name = 'a,b'\n" + RESET + ACT, r"C\.name is 'a,b'"),
    "builtin": ("class C:\n    name = 'active'\n" + RESET + ACT, r"name 'active' is a built-in"),
    "args": (
        "class C:\n    def __init__(self, x): pass\n",
        r"C\(\) failed \(TypeError: .*\); a controller class is built with no arguments",
    ),
    "stops": (
        "class C:\n    name = 'c'\n    stops_at_threshold = 'no'\n" + RESET + ACT,
        r"stops_at_threshold is 'no', not True or False",
    ),
    "not_callable": ("C = 3\n", r"'C' is a int, not a class"),
    "syntax": ("class C(:\n", r"running .*bad\.py failed \(SyntaxError"),
    "raises": ("raise RuntimeError('boom')\n", r"failed \(RuntimeError: boom\)"),
}


@pytest.mark.parametrize("case", sorted(BAD_CLASSES))
def test_bad_class_is_refused(case, tmp_path):
    text, match = BAD_CLASSES[case]
    path = write(tmp_path / "bad.py", text)
    with pytest.raises(ReplayError, match=match) as err:
        resolve_controller(f"{path}:C")
    assert "expected package.module:ClassName or path/to/file.py:ClassName" in str(err.value)
    assert "\n" not in str(err.value)


@pytest.mark.parametrize(
    ("spec", "match"),
    [
        ("mine", r"no ':ClassName' after the module or file"),
        ("mine.py", r"no ':ClassName'"),
        (":C", r"no ':ClassName'"),
        ("m:1x", r"'1x' is not a class name"),
        ("a b:C", r"'a b' is neither a module name nor a \.py file"),
        ("no_such_module_xyz:C", r"cannot import 'no_such_module_xyz' .*PYTHONPATH"),
        ("json:NoSuch", r"json has no 'NoSuch'"),
        ("/no/such/file.py:C", r"cannot read /no/such/file\.py"),
    ],
)
def test_bad_spec_is_refused(spec, match):
    with pytest.raises(ReplayError, match=match):
        resolve_controller(spec)


def test_config_carries_the_spec_to_workers(tmp_path):
    path = write(tmp_path / "mine.py", GOOD)
    spec = resolve_controller(f"{path}:Right")
    cfg = ReplayConfig(mode="right", controller=spec.spec)
    again = pickle.loads(pickle.dumps(cfg))
    assert again == cfg and make_controller(again).name == "right"
    with pytest.raises(ReplayError, match=r"a controller's name given with --controller, got"):
        ReplayConfig(mode="right")
    with pytest.raises(ReplayError, match=r"runs as mode 'active', a built-in mode's name"):
        ReplayConfig(mode="active", controller=spec.spec)
    with pytest.raises(ReplayError, match=r"no ':ClassName'"):
        ReplayConfig(mode="right", controller="nocolon")
    with pytest.raises(ReplayError, match=r"is named 'right' now, not 'left'"):
        make_controller(ReplayConfig(mode="left", controller=spec.spec))


def test_experiment_checks_names(tmp_path):
    path = write(tmp_path / "mine.py", GOOD)
    spec = resolve_controller(f"{path}:Right")
    e = Experiment(modes=("passive", "right"), controllers=(spec,))
    assert [(c.mode, c.controller) for c in e.runs()] == [
        ("passive", None),
        ("right", spec.spec),
    ]
    with pytest.raises(ConfigError, match=r"named 'right', another --controller's name"):
        Experiment(modes=("passive", "right"), controllers=(spec, spec))
    with pytest.raises(ConfigError, match=r"named 'active', a built-in mode name"):
        Experiment(modes=("active",), controllers=(ControllerSpec(spec.spec, "active"),))
    with pytest.raises(ConfigError, match=r"Controller 'right' .* is not in modes"):
        Experiment(modes=("passive",), controllers=(spec,))
    with pytest.raises(ConfigError, match=r"--mode: unknown \['left'\]"):
        Experiment(modes=("passive", "left"))


def test_user_controller_in_a_process_pool(sim_flights, perceiver, tmp_path):
    """Spawned workers rebuild the controller from its spec: the same table."""
    path = write(tmp_path / "mine.py", GOOD)
    spec = resolve_controller(f"{path}:Right")
    grid = sim_flights["mug-grid"]
    cfg = ReplayConfig(
        mode=spec.name,
        controller=spec.spec,
        episode=EpisodeConfig(threshold=0.99, budget=4),
        episodes_per_grid=3,
    )
    here, _ = replay([grid], perceiver, cfg, cache_dir=tmp_path / "cache")
    pool, _ = replay([grid], perceiver, cfg, cache_dir=tmp_path / "cache", workers=2)
    assert (here["mode"] == "right").all() and (here["moves"] <= 2).all()
    assert pool.equals(here)


def _tiny_run(root: Path) -> Path:
    """A run folder as ``avlogs train`` leaves it, with a random CNN (seed 0)."""
    run = root / "run"
    save_checkpoint(run / "checkpoints" / "best", build_model(CnnConfig(), seed=0))
    write_run_config(run, {"data": {"flights": {}, "segmentation": "none"}})
    return run


def _doc_example() -> tuple[str, str]:
    """The worked example's code block and its ``--controller`` spec, from the doc."""
    text = DOC.read_text(encoding="utf-8")
    section = text.split("## A worked example", 1)[1].split("\n## ", 1)[0]
    code = re.findall(r"```python\n(.*?)```", section, re.S)[0]
    spec = re.search(r"--controller (\S+)", section)
    assert spec is not None
    return code, spec.group(1)


def test_the_worked_example_runs_as_documented(sim_flights, tmp_path, monkeypatch, capsys):
    code, spec = _doc_example()
    file, cls = spec.split(":")
    (tmp_path / file).write_text(code, encoding="utf-8")
    monkeypatch.chdir(tmp_path)
    run, out = _tiny_run(tmp_path), tmp_path / "results"
    argv = ["replay", "--run", str(run), "--flights", str(sim_flights["mug-grid"])]
    argv += ["--out", str(out), "--mode", "passive,active", "--controller", f"{file}:{cls}"]
    argv += ["--episodes-per-grid", "4", "--budget", "4", "--threshold", "0.99"]
    assert main([*argv, "--quiet", "--json"]) == 0
    summary = json.loads(capsys.readouterr().out)["summary"]
    assert [r["mode"] for r in summary] == ["passive", "active", "farthest"]
    table = pd.read_parquet(out / "results.parquet")
    mine = table[table["mode"] == "farthest"]
    assert len(mine) == 4
    # Same start cells as the built-in modes.
    active = table[table["mode"] == "active"]
    assert mine[["start_ix", "start_iy"]].values.tolist() == (
        active[["start_ix", "start_iy"]].values.tolist()
    )
    config = json.loads((out / "config.json").read_text())
    assert config["modes"] == ["passive", "active", "farthest"]
    assert config["replay"][-1]["controller"] == f"{tmp_path / file}:{cls}"
    # Cached: a second replay with the same cache builds nothing new.
    cache = sorted((out / "cache").rglob("*"))
    again = tmp_path / "again"
    argv2 = [*argv[: argv.index("--out")], "--out", str(again), "--cache-dir", str(out / "cache")]
    argv2 += ["--mode", "passive", "--controller", f"{file}:{cls}", "--episodes-per-grid", "4"]
    assert main([*argv2, "--budget", "4", "--threshold", "0.99", "--quiet"]) == 0
    assert sorted((out / "cache").rglob("*")) == cache
    again_table = pd.read_parquet(again / "results.parquet")
    mine2 = again_table[again_table["mode"] == "farthest"].reset_index(drop=True)
    assert mine2["correct"].tolist() == mine["correct"].tolist()
    assert mine2["moves"].tolist() == mine["moves"].tolist()


def _error_line(capsys: pytest.CaptureFixture[str]) -> str:
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and err[0].startswith("error: "), err
    return err[0]


@pytest.mark.parametrize(
    ("value", "match"),
    [
        ("nocolon", r"argument --controller: Controller 'nocolon': no ':ClassName'"),
        ("no_such_module_xyz:C", r"cannot import 'no_such_module_xyz'"),
        ("avlogs.replay.controllers:ActiveController", r"its name 'active' is a built-in"),
    ],
)
def test_cli_refuses_a_bad_controller(value, match, tmp_path, capsys):
    argv = ["replay", "--run", str(tmp_path), "--out", str(tmp_path / "r"), "--controller", value]
    assert main(argv) == 2
    assert re.search(match, _error_line(capsys))
    assert not (tmp_path / "r").exists()


def test_cli_refuses_two_controllers_of_one_name(tmp_path, capsys):
    path = write(tmp_path / "mine.py", GOOD)
    run = _tiny_run(tmp_path)
    argv = ["replay", "--run", str(run), "--out", str(tmp_path / "r")]
    argv += ["--controller", f"{path}:Right", "--controller", f"{path}:Right"]
    assert main(argv) == 2
    assert "another --controller's name" in _error_line(capsys)
    assert not (tmp_path / "r").exists()


def test_replace_keeps_the_spec(tmp_path):
    path = write(tmp_path / "mine.py", GOOD)
    spec = resolve_controller(f"{path}:Right")
    cfg = ReplayConfig(mode="right", controller=spec.spec)
    assert replace(cfg, seed=3).controller == spec.spec
