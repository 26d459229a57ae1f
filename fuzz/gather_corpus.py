#!/usr/bin/env python3
"""Gathers the seed corpus of every harness of fuzz/ into OUT/<harness>/ (OUT defaults to
build-fuzz/corpus): the project's own files from data/ and tests/data/ (good and bad ones), the
strategy files combined with the sub-strategies they include (main.yaml, a line "---8<---",
sub.yaml: the layout strategy_fuzzer expects), demonstrations as CSV, "---8<---", YAML, and the
few seeds kept in fuzz/seeds/. Existing files of OUT are kept (the corpus grows across runs)."""

import hashlib
import pathlib
import re
import sys

ROOT = pathlib.Path(__file__).resolve().parent.parent
SEP = "\n---8<---\n"


def put(out, harness, text):
    folder = out / harness
    folder.mkdir(parents=True, exist_ok=True)
    data = text.encode() if isinstance(text, str) else text
    (folder / ("seed-" + hashlib.sha1(data).hexdigest()[:16])).write_bytes(data)


def files(*patterns):
    for pattern in patterns:
        yield from sorted(ROOT.glob(pattern))


def gather(out):
    include = re.compile(r"strategy:\s*(\S+\.yaml)")
    for f in files("data/strategies/*.yaml", "tests/data/strategies/**/*.yaml",
                   "tests/data/planning/**/*.yaml"):
        text = f.read_text()
        put(out, "strategy", text)
        names = include.findall(text)
        if names:
            sub = f.parent / names[0]
            main = text.replace("strategy: " + names[0], "strategy: sub.yaml")
            sub_text = sub.read_text() if sub.is_file() else ""
            sub_text = include.sub("strategy: sub2.yaml", sub_text)
            put(out, "strategy", main + SEP + sub_text)
    for f in files("data/scenes/*.yaml", "tests/data/scenes/**/*.yaml",
                   "tests/data/collision/*scene*.yaml"):
        put(out, "scene", f.read_text())
    for f in files("data/robots/*.yaml", "tests/data/collision/two_arms*.yaml"):
        put(out, "robot_setup", f.read_text())
    for f in files("data/robots/*.urdf", "tests/data/collision/*.urdf"):
        put(out, "urdf", f.read_text())
    for f in files("fuzz/seeds/trajectory/*.json"):
        put(out, "trajectory", f.read_text())
    for f in files("fuzz/seeds/execution/*.json"):
        put(out, "execution", f.read_text())
    for f in files("data/models/*.json"):
        put(out, "segmenter", f.read_text())
    csv = (ROOT / "fuzz/data/short_demo.csv").read_text().splitlines(keepends=True)
    yaml = (ROOT / "fuzz/data/short_demo.yaml").read_text()
    for rows in (3, 12, len(csv)):
        put(out, "demonstration", "".join(csv[:rows]) + SEP + yaml)
    put(out, "demonstration", "".join(csv[:12]) + SEP + yaml + "keyframes: [0, 0.05, 0.1]\n")
    put(out, "demonstration", "t,Cup.x,Cup.y,Cup.z,Cup.qw,Cup.qx,Cup.qy,Cup.qz,G1.j0,F1.fx,F1.fy,F1.fz\n"
        "0,0.6,0,0.8,1,0,0,0,0.1,0,0,1\n0.01,0.6,0,0.8,1,0,0,0,0.1,0,0,1\n"
        "0.02,0.61,,0.8,,,,,0.2,0,0,2\n0.03,0.62,0,0.8,1,0,0,0,0.2,0,0,2\n" + SEP +
        "scene: scene.yaml\nsensors: {F1: {frame: Cup}}\nkeyframes: [0, 0.03]\n")


if __name__ == "__main__":
    gather(pathlib.Path(sys.argv[1]) if len(sys.argv) > 1 else ROOT / "build-fuzz/corpus")
