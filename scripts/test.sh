#!/usr/bin/env bash
# Runs every test: the native validation suite, then the browser tests of
# the page in headless Chromium (both the WebGL2 and the WebGPU path).
# Installs what a fresh machine lacks first.
set -euo pipefail
cd "$(dirname "$0")/.."
for tool in rustfmt clippy; do
  if ! cargo "${tool/rustfmt/fmt}" --version >/dev/null 2>&1; then
    echo "==> adding the Rust component $tool"
    rustup component add "$tool"
  fi
done
echo "==> cargo fmt --check; cargo clippy -D warnings (native, all targets)"
cargo fmt --check
cargo clippy --release --all-targets -- -D warnings
. scripts/moordyn-venv.sh
ensure_capytaine
ensure_moorpy
echo "==> cargo test (native validation tests; MoorDyn and Capytaine from bench/.venv for the peer comparisons)"
MOORLAB_MOORDYN_PYTHON="$PWD/bench/.venv/bin/python" cargo test --release

. scripts/web-tools.sh
ensure_web_tools
ensure_chromium
say "cargo clippy -D warnings (wasm32, the page's library)"
cargo clippy --release --target wasm32-unknown-unknown -p moorlab-web -- -D warnings
# The page is built once, by the README's own serve command: its server is
# what serve.test.mjs checks, and the dist/ it writes is what the other
# browser tests serve themselves (compressed, throttled).
say "building the page once: scripts/serve.sh (trunk serve --release) into dist/"
rm -rf dist
port=$(python3 -c 'import socket; s = socket.socket(); s.bind(("127.0.0.1", 0)); print(s.getsockname()[1])')
serve_log=$(mktemp)
setsid ./scripts/serve.sh --port "$port" --dist dist >"$serve_log" 2>&1 &
server=$!
trap 'kill -TERM -- "-$server" 2>/dev/null || true; rm -f "$serve_log"' EXIT
served="http://127.0.0.1:$port/"
# A fresh machine compiles the page first: minutes; 30 min means it hung.
if ! python3 scripts/wait-served.py "$served" "$server" 1800; then
  tail -c 4000 "$serve_log"
  exit 1
fi
say "browser tests (node --test, playwright-core, headless Chromium)"
(cd web && MOORLAB_SERVED_URL="$served" MOORLAB_SOAK_SECONDS="${MOORLAB_SOAK_SECONDS:-600}" node --test --test-concurrency=1 tests/)
