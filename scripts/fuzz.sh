#!/usr/bin/env bash
# Fuzzes every parser of untrusted input with cargo-fuzz (libFuzzer):
# scenario JSON (files, form drafts), share links and MoorDyn files. Runs each target for
# SECONDS (default 300) and prints its executions; a crash stops the script
# and leaves the input in fuzz/artifacts/<target>/ — turn it into a
# regression test. Not part of scripts/test.sh (it takes long).
#   scripts/fuzz.sh [SECONDS] [TARGET...]
set -euo pipefail
cd "$(dirname "$0")/.."
SECONDS_EACH=${1:-300}
shift || true
TARGETS=("$@")
[ ${#TARGETS[@]} -gt 0 ] || TARGETS=(scenario_json share_link moordyn_import)
command -v cargo-fuzz >/dev/null || cargo install cargo-fuzz --locked
# libFuzzer needs nightly flags: the nightly toolchain if rustup has one,
# otherwise the stable compiler with RUSTC_BOOTSTRAP.
if rustup toolchain list 2>/dev/null | grep -q '^nightly'; then FUZZ=(cargo +nightly fuzz); else FUZZ=(env RUSTC_BOOTSTRAP=1 cargo fuzz); fi
# Seed corpora: the presets, as scenario files and as share links.
cargo build --release --quiet --bin moorlab
for t in scenario_json share_link moordyn_import; do mkdir -p "fuzz/corpus/$t"; done
for p in $(target/release/moorlab presets | awk '{print $1}'); do
  target/release/moorlab preset "$p" > "fuzz/corpus/scenario_json/preset-$p.json"
  cp "fuzz/corpus/scenario_json/preset-$p.json" "fuzz/corpus/share_link/json-$p"
  target/release/moorlab export "fuzz/corpus/scenario_json/preset-$p.json" > "fuzz/corpus/moordyn_import/preset-$p.dat"
done
for t in "${TARGETS[@]}"; do
  echo "==> fuzzing $t for $SECONDS_EACH s"
  "${FUZZ[@]}" run "$t" "fuzz/corpus/$t" -- -max_total_time="$SECONDS_EACH" -max_len=65536 -timeout=10 -rss_limit_mb=4096 2>&1 | tee "/tmp/fuzz-$t.log" | grep -E "^(#[0-9]+: cov|Done|==[0-9]+==|SUMMARY)|panicked" | tail -n 3
  grep -E "^Done [0-9]+ runs" "/tmp/fuzz-$t.log" | sed "s/^/$t: /"
done
