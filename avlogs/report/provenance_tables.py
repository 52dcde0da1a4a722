"""Format the provenance for the page: the line at the top, and the tables at the end of
what made the report, of each results folder and of the environments they ran in; the
line on the regenerated embedded data."""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from pathlib import Path
from typing import Any, Final

from avlogs.report.cells import Table, command_text, unique

__all__ = ["data_check_lines", "environment_note", "environment_table", "provenance_tables"]

#: What the environment's fields are called on the page (a package by its name).
_FIELD_NAMES: Final = {
    "cpu_model": "CPU model",
    "cpu_flags": "CPU flags",
    "simd": "SIMD flags",
    "mesa": "Mesa",
    "python": "Python",
    "platform": "platform",
    "variables": "variables",
}

_NOT_RECORDED: Final = "not recorded"


def provenance_tables(summary: Mapping[str, Any]) -> tuple[str, Table | None, Table | None]:
    """The line at the top, the table of what made the report, and of each folder."""
    prov = summary.get("provenance")
    if not prov:
        return "", None, None
    seeds = ", ".join(str(s) for s in prov["train_seeds"]) or "not recorded"
    manifests = (
        "; ".join(
            f"{m['manifest']} (sha256 {m['manifest_sha256'] or 'not recorded'})"
            for m in prov["manifests"]
        )
        or "not recorded"
    )
    starts = ", ".join(prov["starts"])
    variants = ", ".join(v or "(unnamed)" for v in prov["variants"])
    environment = environment_note(prov)
    line = (
        f"avlogs {prov['avlogs_version']}, report made {prov['created']}; training"
        f" seeds {seeds}; training-data variants {variants}; start distributions {starts};"
        f" manifest {manifests}."
    )
    if prov.get("environment_differences"):
        line += f" Environment {environment}."
    about = Table(
        ("item", "value"),
        (
            ("avlogs version", str(prov["avlogs_version"])),
            ("report made", str(prov["created"])),
            ("report command", command_text(prov["command"])),
            ("training seeds", seeds),
            ("training-data variants", variants),
            ("start distributions", starts),
            ("manifest", manifests),
            (
                "environment",
                environment + ("" if environment == _NOT_RECORDED else " (table below)"),
            ),
        ),
    )
    folders = Table(
        ("results", "engine", "starts", "seeds", "variant", "made", "avlogs", "command"),
        tuple(
            (
                str(f["folder"]),
                str(f["engine"]),
                ", ".join(f["starts"]),
                ", ".join(str(s) for s in f["train_seeds"]) or "–",
                ", ".join(v or "(unnamed)" for v in f["variants"]),
                str(f["created"] or "–"),
                str(f["avlogs_version"] or "–"),
                command_text(f["command"]),
            )
            for f in prov["results"]
        ),
    )
    return line, about, folders


def _field_name(key: str) -> str:
    return _FIELD_NAMES.get(key, key.removeprefix("packages."))


def environment_note(prov: Mapping[str, Any]) -> str:
    """Say whether the training runs and the replays ran in the same environment, in
    which fields theirs differ, or that one side (or both) recorded none."""
    groups: Sequence[Mapping[str, Any]] = prov.get("environments") or ()
    recorded = [g for g in groups if g["environment"] is not None]
    if not recorded:
        return _NOT_RECORDED
    missing = sum(len(g["training_runs"]) + len(g["results"]) for g in groups) - sum(
        len(g["training_runs"]) + len(g["results"]) for g in recorded
    )
    differences = prov.get("environment_differences")
    if differences is None:
        side = "the training run" if any(g["training_runs"] for g in recorded) else "the replays"
        text = f"recorded for {side} only, so the two cannot be compared"
    elif differences:
        names = ", ".join(_field_name(k) for k in differences)
        text = f"differs between the training run and the replays: {names}"
    else:
        text = "the same for the training run and the replays"
    if missing and differences is not None:
        text += f" ({_NOT_RECORDED} for {missing} more)"
    return text


def _where(group: Mapping[str, Any]) -> str:
    return ", ".join(Path(p).name for p in [*group["training_runs"], *group["results"]])


def _label(group: Mapping[str, Any]) -> str:
    trained, replayed = bool(group["training_runs"]), bool(group["results"])
    if trained and replayed:
        return "training and replays"
    return "training" if trained else "replays"


def _cells(env: Mapping[str, Any] | None, keys: Sequence[str]) -> tuple[str, ...]:
    if env is None:
        return tuple(_NOT_RECORDED for _ in keys)
    cells = []
    for key in keys:
        if key == "cpu_flags":
            n, simd = env["cpu_flags"], ", ".join(env["simd"]) or "none of note"
            cells.append("–" if n is None else f"{n} flags; SIMD: {simd}")
        elif key == "variables":
            pairs = [f"{k}={v}" for k, v in env["variables"].items()]
            cells.append(", ".join(pairs) or "none set")
        elif key.startswith("packages."):
            name = key.removeprefix("packages.")
            version = env["packages"].get(name, "–")
            cells.append("not installed" if version is None else str(version))
        else:
            cells.append(str(env.get(key) or "–"))
    return tuple(cells)


def environment_table(prov: Mapping[str, Any]) -> Table | None:
    """The environments side by side: a column each (where it was used, then the CPU
    model, flags, Mesa, Python, platform, packages and variables), or None where no run
    recorded one."""
    groups: Sequence[Mapping[str, Any]] = prov.get("environments") or ()
    if not any(g["environment"] is not None for g in groups):
        return None
    packages = unique(k for g in groups if g["environment"] for k in g["environment"]["packages"])
    keys = [
        "cpu_model",
        "cpu_flags",
        "mesa",
        "python",
        "platform",
        *(f"packages.{k}" for k in packages),
        "variables",
    ]
    labels = [_label(g) for g in groups]
    header = [
        f"{label} ({labels[:i].count(label) + 1})" if labels.count(label) > 1 else label
        for i, label in enumerate(labels)
    ]
    columns = [(_where(g), *_cells(g["environment"], keys)) for g in groups]
    names = ["used by", *(_field_name(k) for k in keys)]
    return Table(
        ("environment", *header),
        tuple((name, *(c[i] for c in columns)) for i, name in enumerate(names)),
    )


def data_check_lines(prov: Mapping[str, Any]) -> tuple[str, ...]:
    """One line per regeneration check of the data: how many flights came out
    byte-identical, how many within tolerance, and the contract that held."""
    lines = []
    for c in prov.get("data_checks") or ():
        mad = c["max_abs_diff"]
        spread = "" if mad is None else f" (max |Δ| = {mad:g})"
        lines.append(
            f"Embedded data: {c['flights']} flights regenerated, {c['identical']}"
            f" byte-identical, {c['within_tolerance']} within tolerance{spread};"
            f" contract: {c['contract']}."
        )
    return tuple(lines)
