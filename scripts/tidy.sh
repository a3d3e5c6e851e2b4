#!/usr/bin/env bash
# clang-tidy (.clang-tidy) over core/, render/ and app/ with the build's compile database, and
# clang-format (.clang-format) over every C++ file; fails on any finding. Configures BUILD_DIR
# (default build) with the database if it has none.
set -euo pipefail
cd "$(dirname "$0")/.."
build=${BUILD_DIR:-build}
[ -f "$build/compile_commands.json" ] ||
  cmake -S . -B "$build" -DCMAKE_BUILD_TYPE=Release -DCMAKE_EXPORT_COMPILE_COMMANDS=ON \
    ${CMAKE_ARGS:-} >/dev/null
# The compile flags name GCC-only warnings, unknown to clang. clang-tidy counts the warnings of
# system headers it hides ("N warnings generated."): those lines are left out.
files=$(ls core/*/*.cpp render/*.cpp app/*.cpp)
echo "$files" |
  xargs -P"$(nproc)" -n1 clang-tidy -p "$build" --quiet \
    --extra-arg=-Wno-unknown-warning-option 2>&1 | { grep -v "warnings\? generated\.$" || true; }
echo "clang-tidy: $(echo "$files" | wc -l) files of core/, render/ and app/, no findings"
# And the committed .clang-format over every C++ file of the project.
sources=$(git ls-files '*.cpp' '*.hpp')
echo "$sources" | xargs clang-format --dry-run -Werror
echo "clang-format: $(echo "$sources" | wc -l) files as .clang-format writes them"
