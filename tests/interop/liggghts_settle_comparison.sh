#!/usr/bin/env bash
# The dry reduced settle (cases/reduced/settle.toml, 1083 grains) run in bedshear and in
# LIGGGHTS from the same placement; the settled beds' bulk solid fraction and coordination
# number are compared (compare_settled.py, tolerances in docs/liggghts.md). Skipped (exit 77)
# without liggghts.
# usage: liggghts_settle_comparison.sh BEDSHEAR SETTLE_SCENE PYTHON COMPARE_PY WORK_DIR
set -euo pipefail
bin=$1 scene=$2 python=$3 compare=$4 work=$5
if ! command -v liggghts > /dev/null; then
  echo "SKIP: liggghts is not installed (Debian: apt-get install liggghts)"
  exit 77
fi
rm -rf "$work"
mkdir -p "$work"
"$bin" export-liggghts "$scene" --out "$work/deck"
start=$(date +%s)
(cd "$work/deck" && liggghts -in in.bedshear -log log.liggghts -screen none)
echo "LIGGGHTS: $(($(date +%s) - start)) s"
"$bin" import "$work"/deck/atoms_*.dump --contacts "$work"/deck/contacts_*.dump --scene "$scene" \
  --out "$work/liggghts"
start=$(date +%s)
"$bin" run "$scene" --output "$work/bedshear" --quiet
echo "bedshear: $(($(date +%s) - start)) s"
"$python" "$compare" "$work/bedshear" "$work/liggghts"
