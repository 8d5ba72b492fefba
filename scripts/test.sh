#!/usr/bin/env bash
# Runs every test: the native validation suite (cargo test, release-optimised
# so the physics runs at full speed).
set -euo pipefail
cd "$(dirname "$0")/.."
echo "==> cargo test (native validation tests)"
cargo test --release
