#!/usr/bin/env bash
# Quick start 1: install what is missing, build, and run the main job on its embedded default:
# `guidefleet run` with no file, i.e. 4 simulated robots on 4 of the paper's scenes, guided in
# parallel by the synthetic operator through the operator queue, recorded to ./guidefleet.db,
# with the per-condition summary at the end (about five minutes on 2 cores).
set -euo pipefail
cd "$(dirname "$0")/.."
./scripts/setup.sh
echo "==> build/guidefleet run --db guidefleet.db"
build/guidefleet run --db guidefleet.db
