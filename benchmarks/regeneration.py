"""Regeneration across machines: which stage differs on another CPU path, how far the
embedded flights move against the dataset contract's tolerance, and (``--headline``)
how far the demo's numbers move (docs/sim.md, "Regeneration across machines"; README,
"The embedded dataset on another machine").

Another CPU is stood in for by Mesa's llvmpipe taking another code path
(``GALLIUM_OVERRIDE_CPU_CAPS=sse4.1``: no AVX), in a child process.

- **stages**: one grid scan with masks is recorded stage by stage (render, mask render,
  distortion, noise, JPEG, mask PNG) on this machine's path and on the other; then the
  first run's renders are fed through the later stages again with OpenCV's and numpy's
  SIMD paths above SSE2 disabled, which must give the same bytes.
- **contract**: the embedded manifest's flights (all 480; ``--quick``: two) are
  regenerated on the other path and compared with their fingerprints; each figure is
  the largest over the flights, beside :data:`avlogs.io.fingerprint.TOLERANCE`.
- **headline** (``--headline``, about 30 min): ``avlogs pipeline --preset demo`` twice,
  on this path and on the other, and the seed-0 accuracies side by side.

Run: ``.venv/bin/python benchmarks/regeneration.py [--quick] [--headline]``.
"""

from __future__ import annotations

import argparse
import hashlib
import json
import os
import subprocess
import sys
import tempfile
from dataclasses import replace
from pathlib import Path
from typing import Any

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent))
from _harness import Row, print_table, write_result

from avlogs.io import load_manifest, save_manifest
from avlogs.io.contract import fingerprints_path, load_fingerprints
from avlogs.io.fingerprint import TOLERANCE, fingerprint_flight
from avlogs.io.manifest import embedded_manifest
from avlogs.types import FlightKind

#: The stand-in for another CPU: llvmpipe without AVX.
OTHER_PATH = {"GALLIUM_OVERRIDE_CPU_CAPS": "sse4.1"}
#: OpenCV's and numpy's SIMD dispatch above SSE2 off, for the later stages.
NO_SIMD = {
    "OPENCV_CPU_DISABLE": "AVX512F,AVX2,AVX,FP16,FMA3,POPCNT,SSSE3",
    "NPY_DISABLE_CPU_FEATURES": "AVX512F AVX512CD AVX512_SKX AVX512_CLX AVX512_CNL AVX512_ICL"
    " AVX512_SPR AVX2 FMA3 F16C AVX SSE42 SSE41 POPCNT SSSE3 SSE3",
}
STAGES = ("render", "mask_render", "distorted", "noisy", "jpeg", "mask_png")

#: The child: ``record FLIGHT OUT.npz`` renders a flight stage by stage; ``refeed IN.npz
#: OUT.npz`` runs the later stages on IN's renders. Instrumentation of the simulator's
#: own objects (renderer and sensor), for this diagnosis only.
CHILD = r"""
import sys, numpy as np, cv2
from avlogs.io import load_manifest
from avlogs.io.manifest import embedded_manifest
from avlogs.sim import flights as F
from avlogs.sim.presets import spec_from_entry

def spec(fid):
    e = next(e for e in load_manifest(embedded_manifest()).entries if e.flight_id == fid)
    return spec_from_entry(e)

rec = {k: [] for k in ("render", "mask_render", "noise", "distorted", "noisy", "jpeg", "mask_png")}

def later(sensor, rgb, noise):
    bgr = sensor._distort(np.asarray(cv2.cvtColor(rgb, cv2.COLOR_RGB2BGR), dtype=np.uint8))
    rec["distorted"].append(bgr.copy())
    if noise is not None:
        k, oy, ox = noise
        w = np.s_[k, oy:oy + sensor._h, ox:ox + sensor._w]
        bgr = np.asarray(cv2.add(bgr, sensor._noise_up[w]), dtype=np.uint8)
        cv2.subtract(bgr, sensor._noise_down[w], dst=bgr)
    rec["noisy"].append(bgr.copy())
    ok, buf = cv2.imencode(".jpg", bgr, [cv2.IMWRITE_JPEG_QUALITY, sensor.quality])
    rec["jpeg"].append(buf.tobytes())
    rec["noise"].append(noise if noise is not None else (-1, 0, 0))
    return buf.tobytes()

def save(path, fid):
    out = {k: np.stack(v) for k, v in rec.items() if v and k not in ("jpeg", "mask_png")}
    for k in ("jpeg", "mask_png"):
        if rec[k]:
            decoded = [cv2.imdecode(np.frombuffer(b, np.uint8), -1) for b in rec[k]]
            out[k + "_decoded"] = np.stack(decoded)
    np.savez_compressed(path, fid=fid, **out)

if sys.argv[1] == "record":
    fid, out = sys.argv[2], sys.argv[3]
    class Rec(F.SceneRenderer):
        def render(self, pose):
            x = super().render(pose); rec["render"].append(x.copy()); return x
        def render_with_mask(self, pose):
            x, m = super().render_with_mask(pose)
            rec["render"].append(x.copy()); rec["mask_render"].append(m.copy()); return x, m
    encode, mask = F.Sensor.encode, F.Sensor.mask
    def enc(self, rgb, noise):
        out = encode(self, rgb, noise); assert out == later(self, rgb, noise); return out
    def msk(self, m):
        out = mask(self, m); rec["mask_png"].append(out); return out
    F.SceneRenderer, F.Sensor.encode, F.Sensor.mask = Rec, enc, msk
    F.generate_flight(spec(fid), out + ".mcap")
    save(out, fid)
else:
    src = np.load(sys.argv[2]); fid = str(src["fid"]); sp = spec(fid)
    sensor = F.Sensor(F.BEBOP2_CAMERA, sp.capture, np.random.default_rng([sp.seed, F.SENSOR_SALT]))
    for rgb, nz in zip(src["render"], src["noise"]):
        later(sensor, rgb, None if nz[0] < 0 else tuple(int(v) for v in nz))
    rec["render"] = list(src["render"])
    for m in src["mask_render"] if "mask_render" in src else []:
        rec["mask_render"].append(m); rec["mask_png"].append(sensor.mask(m))
    save(sys.argv[3], fid)
"""


def _child(env: dict[str, str], *args: str) -> None:
    res = subprocess.run(
        [sys.executable, "-c", CHILD, *args],
        env={**os.environ, **env},
        capture_output=True,
        text=True,
        check=False,
    )
    if res.returncode != 0:
        raise SystemExit(f"error: stage recorder failed: {res.stderr[-1500:]}")


def _stage_diff(a: Any, b: Any, key: str) -> tuple[float, int]:
    name = {"jpeg": "jpeg_decoded", "mask_png": "mask_png_decoded"}.get(key, key)
    x, y = a[name].astype(np.int16), b[name].astype(np.int16)
    d = np.abs(x - y)
    return float((d > 0).mean()), int(d.max())


def stage_rows(work: Path, flight: str) -> list[Row]:
    here, other, refed = work / "here.npz", work / "other.npz", work / "refed.npz"
    _child({}, "record", flight, str(here))
    _child(OTHER_PATH, "record", flight, str(other))
    _child(NO_SIMD, "refeed", str(here), str(refed))
    a, b, c = np.load(here), np.load(other), np.load(refed)
    rows = []
    names = {"jpeg": "jpeg_decoded", "mask_png": "mask_png_decoded"}
    for key in STAGES:
        if names.get(key, key) not in a:  # a flight without masks
            continue
        share, top = _stage_diff(a, b, key)
        same, _ = _stage_diff(a, c, key)
        rows.append(
            Row(
                f"{key}: pixels differing on the other path ({flight})",
                f"{100 * share:.4f}% (max |Δ| {top})",
                "0 (same path)",
                None,
                "later stages: same bytes without SIMD",
                None if key == "render" else same == 0.0,
            )
        )
    return rows


def _regenerated(work: Path, quick: bool) -> tuple[Path, list[str]]:
    """The embedded flights rendered on the other path (no checking: a manifest copy
    without sha256s), into ``work/data``; return the root and the flight ids."""
    m = load_manifest(embedded_manifest())
    entries = list(m.entries)
    if quick:
        kinds = (FlightKind.FREE_FLIGHT, FlightKind.GRID_SCAN)
        entries = [min((e for e in entries if e.kind is k), key=lambda e: e.frames) for k in kinds]
    bare = replace(m, entries=tuple(replace(e, sha256=None) for e in entries))
    path = save_manifest(bare, work / "unchecked.yaml")
    root = work / "data"
    cmd = [sys.executable, "-m", "avlogs", "simulate", "--manifest", str(path), "--out", str(root)]
    res = subprocess.run(
        [*cmd, "--workers", "2", "--quiet"],
        env={**os.environ, **OTHER_PATH},
        capture_output=True,
        text=True,
        check=False,
    )
    if res.returncode != 0:
        raise SystemExit(f"error: simulate on the other path failed: {res.stderr[-1500:]}")
    return root, [e.flight_id for e in entries]


def contract_rows(work: Path, quick: bool) -> list[Row]:
    root, ids = _regenerated(work, quick)
    manifest = embedded_manifest()
    ref = load_fingerprints(fingerprints_path(manifest))
    paths = {e.flight_id: root / e.path for e in load_manifest(manifest).entries}
    top = mean = share = colour = mask = 0.0
    exact_same = 0
    for fid in ids:
        got, want = fingerprint_flight(paths[fid]), ref[fid]
        exact_same += got.exact == want.exact
        d = np.abs(want.frames.astype(np.int16) - got.frames.astype(np.int16))
        top, mean = max(top, float(d.max())), max(mean, float(d.mean()))
        share = max(share, float((d > TOLERANCE.moved).mean()))
        colour = max(colour, float(np.abs(want.colour.astype(int) - got.colour).max()))
        if want.masks.size:
            mask = max(mask, float(np.abs(want.masks.astype(int) - got.masks).max()))
    n = len(ids)
    t = TOLERANCE
    figures = [  # (figure, ours, measured, bound)
        (f"largest grey block |Δ| of {n} flights (grey levels)", f"{top:g}", top, t.block_max),
        ("largest mean block |Δ| of a flight", f"{mean:.4f}", mean, t.block_mean),
        (f"largest share of a flight's blocks moved by > {t.moved}", f"{share:.4f}", share,
         t.block_share),
        ("largest colour mean |Δ|", f"{colour:g}", colour, t.colour_max),
        ("largest mask block |Δ|", f"{mask:g}", mask, t.mask_max),
    ]  # fmt: skip
    rows = [
        Row("flights with all but pixels identical", f"{exact_same}/{n}", "-", None, f"{n}/{n}",
            exact_same == n),
    ]  # fmt: skip
    for figure, ours, value, bound in figures:
        rows.append(Row(figure, ours, "-", value / bound, f"<= {bound:g}", value <= bound))
    return rows


def headline_rows(work: Path) -> list[Row]:
    """The demo pipeline on this path and on the other; seed-0 accuracies side by side."""
    out: dict[str, dict[tuple[str, str], float]] = {}
    for name, env in (("here", {}), ("other", OTHER_PATH)):
        cmd = [sys.executable, "-m", "avlogs", "pipeline", "--preset", "demo"]
        res = subprocess.run(
            [*cmd, "--out", str(work / name), "--workers", "2", "--quiet"],
            env={**os.environ, **env},
            check=False,
        )
        if res.returncode != 0:
            raise SystemExit(f"error: the demo pipeline ({name}) exited {res.returncode}")
        summary = json.loads((work / name / "report" / "summary.json").read_text())
        out[name] = {(r["starts"], r["mode"]): r["accuracy"] for r in summary["headline"]}
    rows = []
    for key, acc in out["here"].items():
        if key in out["other"] and key[1] in ("offline", "passive", "active", "active-plus"):
            delta = 100 * (out["other"][key] - acc)
            rows.append(
                Row(
                    f"seed 0 {key[1]} ({key[0]}): here → other path",
                    f"{100 * acc:.1f}% → {100 * out['other'][key]:.1f}%",
                    f"{delta:+.1f} points",
                    None,
                    "moves by <= 5 points",
                    abs(delta) <= 5,
                )
            )
    return rows


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("--quick", action="store_true", help="a free flight's stages, two flights")
    ap.add_argument("--headline", action="store_true", help="also the two demo pipelines")
    args = ap.parse_args()
    m = load_manifest(embedded_manifest())
    kind = FlightKind.FREE_FLIGHT if args.quick else FlightKind.GRID_SCAN
    flight = min((e for e in m.entries if e.kind is kind), key=lambda e: e.frames).flight_id
    with tempfile.TemporaryDirectory(prefix="avlogs-regen-") as tmp:
        work = Path(tmp)
        rows = stage_rows(work, flight) + contract_rows(work, args.quick)
        if args.headline:
            rows += headline_rows(work)
    print_table(rows, "Regeneration on another renderer path (GALLIUM_OVERRIDE_CPU_CAPS=sse4.1)")
    digest = hashlib.sha256(fingerprints_path(embedded_manifest()).read_bytes()).hexdigest()
    write_result("regeneration", rows, {"quick": args.quick, "fingerprints_sha256": digest})
    return 0


if __name__ == "__main__":
    sys.exit(main())
