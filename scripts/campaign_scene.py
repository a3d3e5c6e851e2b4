#!/usr/bin/python3
"""Writes one run's scene of a campaign: the base scene with keys set (workflow/Snakefile).

    scripts/campaign_scene.py BASE OUT --folder F [--lid U] [--seed K] [--snapshot S]
                              [--set KEY=JSON ...]

--folder     the run's [output] folder
--lid U      the speed of the last point of [domain] lid_velocity, m/s (the shear phase's)
--seed K     every [[grains]] batch i that has a seed gets 1000 K + i: distinct streams per
             batch, a new bed per K
--snapshot S every [[grains]] from_snapshot reads S (the settle stage's last snapshot)
--set K=V    a dotted key (a number indexes an array of tables: grains.0.diameter) set to V,
             a JSON value: run.end_time=0.5, effects.drag.law="gidaspow", fluid cells=[8,4,12];
             null removes the key (effects.virtual_mass=null: the effect switched off)
The key must exist in the base scene or its parent table must (a new key of a section);
anything else is refused with exit status 2, naming the key.
"""
import argparse
import json
import os
import sys

import toml


def fail(message):
    print(f"campaign_scene: error: {message}", file=sys.stderr)
    sys.exit(2)


def set_key(scene, dotted, value):
    parts = dotted.split(".")
    node = scene
    for depth, part in enumerate(parts[:-1]):
        where = ".".join(parts[: depth + 1])
        if isinstance(node, list):
            if not part.isdigit() or int(part) >= len(node):
                fail(f"--set {dotted}: '{where}' needs an index below {len(node)}")
            node = node[int(part)]
        elif isinstance(node, dict) and part in node:
            node = node[part]
        else:
            fail(f"--set {dotted}: the base scene has no table '{where}'; "
                 "remedy: add it to the base scene or fix the key")
    last = parts[-1]
    if not isinstance(node, dict):
        fail(f"--set {dotted}: '{'.'.join(parts[:-1])}' is not a table")
    if value is None:  # null removes the key: an effect switched off
        if last not in node:
            fail(f"--set {dotted}=null: the base scene has no '{dotted}' to remove; "
                 "remedy: fix the key")
        del node[last]
        return
    node[last] = value


def main():
    ap = argparse.ArgumentParser(description="one run's scene of a campaign")
    ap.add_argument("base")
    ap.add_argument("out")
    ap.add_argument("--folder", required=True)
    ap.add_argument("--lid", type=float)
    ap.add_argument("--seed", type=int)
    ap.add_argument("--snapshot")
    ap.add_argument("--set", action="append", default=[], metavar="KEY=JSON")
    a = ap.parse_args()
    try:
        scene = toml.load(a.base)
    except (OSError, toml.TomlDecodeError) as e:
        fail(f"{a.base}: {e}")
    for kv in a.set:
        key, sep, text = kv.partition("=")
        if not sep:
            fail(f"--set {kv}: needs KEY=VALUE, e.g. run.end_time=0.5")
        try:
            value = json.loads(text)
        except json.JSONDecodeError:
            fail(f"--set {kv}: the value is not JSON; remedy: quote text, e.g. "
                 f"{key}='\"{text}\"'")
        set_key(scene, key, value)
    if a.lid is not None:
        lid = scene.get("domain", {}).get("lid_velocity")
        if not isinstance(lid, list) or not lid or not isinstance(lid[-1], list):
            fail(f"{a.base}: lid speeds need [domain] lid_velocity = [[t, u], ...]; "
                 "remedy: give the base scene a lid_velocity table")
        lid[-1][1] = a.lid
    grains = scene.get("grains", [])
    if a.seed is not None:
        seeded = [g for g in grains if "seed" in g]
        if not seeded:
            fail(f"{a.base}: seeds need [[grains]] batches with a seed; "
                 "remedy: drop 'seeds' from the campaign or seed the base scene's batches")
        for i, g in enumerate(seeded):
            g["seed"] = 1000 * a.seed + i
    if a.snapshot is not None:
        for g in grains:
            if "from_snapshot" in g:
                g["from_snapshot"] = a.snapshot
    scene.setdefault("output", {})["folder"] = a.folder
    text = f"# Written by scripts/campaign_scene.py from {a.base}.\n" + toml.dumps(scene)
    # Whole or not at all: another job may read it at the same time.
    part = f"{a.out}.{os.getpid()}.part"
    with open(part, "w") as f:
        f.write(text)
    os.replace(part, a.out)


if __name__ == "__main__":
    main()
