# Sourced by serve.sh and test.sh: installs, once, what building and testing
# the page needs, saying what it does. Tools already at the right version
# are left alone.

TRUNK_VERSION=0.21.14
# binaryen's wasm-opt, built natively by the wasm-opt crate (Trunk.toml names
# its version): three times faster than the JavaScript build on npm, and
# Debian's binaryen (108) writes modules this rustc's output cannot load.
WASM_OPT_CRATE=0.116.1
WASM_OPT_VERSION=116
# The wasm-bindgen CLI must match the wasm-bindgen crate in Cargo.lock.
WASM_BINDGEN_VERSION=$(awk '/^name = "wasm-bindgen"$/ {getline; gsub(/[^0-9.]/, ""); print; exit}' Cargo.lock)

say() { printf '==> %s\n' "$*"; }

ensure_wasm_target() {
  if ! rustup target list --installed 2>/dev/null | grep -qx wasm32-unknown-unknown; then
    say "adding the Rust target wasm32-unknown-unknown"
    rustup target add wasm32-unknown-unknown
  fi
}

ensure_trunk() {
  if ! trunk --version 2>/dev/null | grep -q " $TRUNK_VERSION\$"; then
    say "installing Trunk $TRUNK_VERSION (cargo install; about 8 minutes on 2 cores, once)"
    cargo install trunk --version "$TRUNK_VERSION" --locked
  fi
}

ensure_wasm_bindgen() {
  if ! wasm-bindgen --version 2>/dev/null | grep -q " $WASM_BINDGEN_VERSION\$"; then
    say "installing wasm-bindgen-cli $WASM_BINDGEN_VERSION (cargo install; about 3 minutes, once)"
    # Not --locked: its lock file names a crate version the registry lacks.
    cargo install wasm-bindgen-cli --version "$WASM_BINDGEN_VERSION"
  fi
}

ensure_wasm_opt() {
  if ! wasm-opt --version 2>/dev/null | grep -q "version $WASM_OPT_VERSION "; then
    say "installing binaryen's wasm-opt $WASM_OPT_VERSION (cargo install wasm-opt: it compiles binaryen's C++, about 14 minutes on 2 cores, once)"
    cargo install wasm-opt --version "$WASM_OPT_CRATE" --locked
  fi
}

ensure_npm_packages() {
  if [ ! -d web/node_modules/playwright-core ] || [ web/package-lock.json -nt web/node_modules/.package-lock.json ]; then
    say "installing the page's test packages from npm (playwright-core, pngjs, axe-core)"
    (cd web && npm ci --no-audit --no-fund)
  fi
}

ensure_chromium() {
  if ! command -v chromium >/dev/null 2>&1; then
    say "installing Debian's Chromium for the browser tests (apt-get; about a minute)"
    if [ "$(id -u)" = 0 ]; then apt-get update -qq && apt-get install -y -qq chromium chromium-driver >/dev/null
    else sudo apt-get update -qq && sudo apt-get install -y -qq chromium chromium-driver >/dev/null; fi
  fi
}

ensure_web_tools() {
  export PATH="$HOME/.cargo/bin:$PATH"
  ensure_wasm_target
  ensure_trunk
  ensure_wasm_bindgen
  ensure_wasm_opt
  ensure_npm_packages
}
