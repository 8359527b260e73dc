#!/usr/bin/env bash
# Installs what is missing, builds, and runs the main demo.
set -euo pipefail
cd "$(dirname "$0")/.."
./scripts/install-deps.sh
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build build -j"$(nproc)" --target ompl-deform
mkdir -p build/demo
./build/src/ompl_deform/cli/ompl-deform simulate demos/fem/curtain_push.yaml --out build/demo/curtain_push.vtu
echo "demo: open build/demo/curtain_push.vtu in ParaView (colour by 'energy', warp by 'displacement')"
