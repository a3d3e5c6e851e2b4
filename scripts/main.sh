#!/usr/bin/env bash
# The main job: install what is missing, build, run the verification suite (tables on the
# terminal, report and images in out/).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build build -j"$(nproc)"
./build/app/bedshear verify --report out/verification "$@"
