#!/usr/bin/env bash
# Installs what is missing, builds, and runs the main demo: the curtain corridor of thesis
# Figures 6.16-6.17 planned four ways (ignoring the curtains, treating them as rigid, and
# deformation-aware with alpha = 0.2 and 0.8) on one roadmap; writes a picture and a table.
set -euo pipefail
cd "$(dirname "$0")/.."
./scripts/install-deps.sh
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build build -j"$(nproc)" --target ompl-deform
mkdir -p build/demo
./build/src/ompl_deform/cli/ompl-deform plan demos/scenes/curtain_corridor_2d.yaml \
  --views ignore,rigid,aware@0.2,aware@0.8 --milestones 3000 --time 3 --seed 1 \
  --svg build/demo/curtain_corridor.svg --csv build/demo/curtain_corridor.csv
echo "demo: open build/demo/curtain_corridor.svg in a browser (roadmap grey, curtains blue)"
# The FEM behind the costs: one curtain pushed by a rigid rod, for ParaView.
./build/src/ompl_deform/cli/ompl-deform simulate demos/fem/curtain_push.yaml \
  --out build/demo/curtain_push.vtu >/dev/null
echo "demo: build/demo/curtain_push.vtu shows the FEM of one push (colour by 'energy')"
