#!/usr/bin/env bash
# Quick start 2: install what is missing, build, and run the whole test suite.
set -euo pipefail
cd "$(dirname "$0")/.."
./scripts/setup.sh --tests
echo "==> ctest"
ctest --test-dir build --output-on-failure -j "$(nproc)"
