#!/usr/bin/env bash
# Builds the page and serves it on http://127.0.0.1:8080, installing first
# whatever a fresh machine lacks (wasm target, Trunk, wasm-bindgen-cli, npm
# packages).
set -euo pipefail
cd "$(dirname "$0")/.."
. scripts/web-tools.sh
ensure_web_tools
say "building and serving the page at http://127.0.0.1:8080 (Ctrl-C stops)"
exec trunk serve --release "$@"
