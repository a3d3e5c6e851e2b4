#!/usr/bin/env bash
# Runs a scene to its end, or, when its output folder holds a checkpoint of a run cut short,
# continues from it (bit-for-bit): what a workflow calls so that a killed campaign resumes.
#   scripts/run_or_resume.sh BEDSHEAR SCENE OUTPUT_FOLDER
set -euo pipefail
bedshear=$1 scene=$2 folder=$3
if [ -f "$folder/checkpoint.h5" ]; then
  exec "$bedshear" run "$scene" --output "$folder" --restart "$folder/checkpoint.h5"
fi
exec "$bedshear" run "$scene" --output "$folder" --overwrite
