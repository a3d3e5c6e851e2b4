#!/usr/bin/env bash
# Runs a scene to its end or, when its output folder holds a checkpoint of a run of this same
# scene file cut short, continues from it (bit-for-bit): what a workflow calls so that a killed
# campaign resumes. A scene file that changed since its run started starts over.
#   scripts/run_or_resume.sh BEDSHEAR SCENE OUTPUT_FOLDER [RUN_OPTIONS...]
# RUN_OPTIONS go to `bedshear run` (e.g. --end-time T: a run cut short on purpose, as tests do).
set -euo pipefail
bedshear=$1 scene=$2 folder=$3
shift 3
stamp="$folder/scene.sha256"
hash=$(sha256sum "$scene" | cut -d' ' -f1)
if [ -f "$folder/checkpoint.h5" ] && [ -f "$stamp" ] && [ "$(cat "$stamp")" = "$hash" ]; then
  exec "$bedshear" run "$scene" --output "$folder" --restart "$folder/checkpoint.h5" "$@"
fi
mkdir -p "$folder"
echo "$hash" > "$stamp"
exec "$bedshear" run "$scene" --output "$folder" --overwrite "$@"
