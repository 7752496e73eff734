#!/usr/bin/env bash
# The README's demo command: installs what is missing, builds and runs the default demo, the
# peers' settle scene (a scaled paper scene takes its place when the paper examples land).
# Writes out/settle/settle.csv, out/settle/settle.pvd (VTK for ParaView) and out/settle/settle.png.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
cmake -S . -B build/release -DCMAKE_BUILD_TYPE=Release > /dev/null
cmake --build build/release -j "$(nproc)" --target settle
build/release/examples/settle/settle --out out/settle "$@"
