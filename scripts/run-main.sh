#!/usr/bin/env bash
# Quick start 1: install what is missing, build, and run the main job on its embedded default.
# Until the fleet exists, the main job is a scripted push on the built-in paper scene S1: it prints
# what moved and draws the scene before and after the push.
set -euo pipefail
cd "$(dirname "$0")/.."
./scripts/setup.sh
mkdir -p build/demo
echo "==> build/guidefleet sim push builtin:paper-s1"
build/guidefleet sim push builtin:paper-s1 --out build/demo/paper-s1-push.svg
