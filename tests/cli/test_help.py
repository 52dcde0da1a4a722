"""Help that helps: every option explained, defaults shown once and only where they mean
something, no markup or doubled ``%``, choices shown, ``--json`` on every verb that
reports, and the kind of every ``--out`` (file or folder) named."""

from __future__ import annotations

import argparse
import re

import pytest

from avlogs.cli.main import VERBS, build_parser, main

#: Verbs (and actions) that print a result: each has ``--json``.
REPORTING = [
    "info",
    "simulate",
    "data verify",
    "data add",
    "data sheet",
    "train",
    "eval",
    "recover",
    "import",
    "grid",
    "replay",
    "report",
    "pipeline",
    "view",
]


def _parsers() -> dict[str, argparse.ArgumentParser]:
    """Every verb's parser, and ``data``'s actions as ``"data verify"`` etc."""
    out: dict[str, argparse.ArgumentParser] = {}

    def walk(parser: argparse.ArgumentParser, prefix: str) -> None:
        for action in parser._actions:
            if isinstance(action, argparse._SubParsersAction):
                for name, sub in action.choices.items():
                    key = f"{prefix} {name}".strip()
                    out[key] = sub
                    walk(sub, key)

    walk(build_parser(), "")
    return out


PARSERS = _parsers()


def _help(argv: list[str], capsys: pytest.CaptureFixture[str]) -> str:
    assert main([*argv, "--help"]) == 0
    return capsys.readouterr().out


@pytest.mark.parametrize("verb", sorted(PARSERS))
def test_help_text_is_clean(verb: str, capsys: pytest.CaptureFixture[str]):
    text = _help(verb.split(), capsys)
    assert "(default: None)" not in text
    assert "%%" not in text
    assert "``" not in text and not re.search(r":(func|class|mod|data|attr|meth):`", text)
    # One default per option: no "(default X) (default: X)".
    for line in re.split(r"\n  (?=-)", text):
        assert line.count("default") <= 1, line


@pytest.mark.parametrize("verb", sorted(PARSERS))
def test_every_option_has_help(verb: str):
    for action in PARSERS[verb]._actions:
        if isinstance(action, argparse._SubParsersAction | argparse._HelpAction):
            continue
        assert action.help, f"avlogs {verb} {'/'.join(action.option_strings) or action.dest}"


@pytest.mark.parametrize("verb", sorted(PARSERS))
def test_required_options_show_no_default(verb: str, capsys: pytest.CaptureFixture[str]):
    parser = PARSERS[verb]
    text = parser.format_help()
    for action in parser._actions:
        if action.required and action.option_strings:
            entry = text.split(action.option_strings[-1], 1)[1].split("\n  -", 1)[0]
            assert "(default" not in entry, (verb, action.option_strings)


@pytest.mark.parametrize("verb", REPORTING)
def test_reporting_verbs_have_json(verb: str):
    flags = {s for a in PARSERS[verb]._actions for s in a.option_strings}
    assert "--json" in flags, verb


@pytest.mark.parametrize("verb", sorted(PARSERS))
def test_out_says_file_or_folder(verb: str):
    for action in PARSERS[verb]._actions:
        if "--out" in action.option_strings:
            said = f"{action.metavar or ''} {action.help}".lower()
            assert re.search(r"\b(file|folder|dir)\b|\.png|\.rrd|\.mcap", said), (verb, said)


def test_data_sheet_never_defaults_into_the_source_tree():
    sheet = PARSERS["data sheet"]
    (out,) = [a for a in sheet._actions if "--out" in a.option_strings]
    assert out.default is None  # derived from FLIGHT's name, in the current folder


def test_choices_are_shown(capsys: pytest.CaptureFixture[str]):
    text = _help(["replay"], capsys)
    assert "{clamp,stay,nearest,terminate}" in text
    assert "{test,val,train}" in text
    assert "passive, active, random, oracle" in text


def test_bare_avlogs_prints_help_and_exits_2(capsys: pytest.CaptureFixture[str]):
    assert main([]) == 2
    err = capsys.readouterr().err
    assert "usage: avlogs" in err and all(verb in err for verb in VERBS)
