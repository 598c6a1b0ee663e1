#!/usr/bin/env bash
# Quick start 2: install what is missing, build, and run the whole test suite.
set -euo pipefail
cd "$(dirname "$0")/.."
./scripts/setup.sh --tests
echo "==> ctest"
ctest --test-dir build --output-on-failure -j "$(nproc)"
# The fast tests again under AddressSanitizer + UndefinedBehaviorSanitizer, the fuzz targets for
# a bounded time, and ThreadSanitizer on the fleet, queue and terminal tests (clang builds of
# their own: build-sanitize/, build-tsan/).
./scripts/run-sanitized-tests.sh address
./scripts/run-sanitized-tests.sh thread
