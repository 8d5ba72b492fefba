#!/usr/bin/env bash
# Side-by-side benchmark: MoorDyn 2.7.2 (its Python wrapper, in a venv made
# here) and Moorlab on the report's test line under forced heave, 300 s,
# each at its best honest setting, interleaved, median of 5 (see
# bench/compare.py); then Moorlab's cost against the number of masses and
# of lines. Prints tables; takes a few minutes. Run it on an idle machine.
set -euo pipefail
cd "$(dirname "$0")/.."
VENV=bench/.venv
. scripts/moordyn-venv.sh
ensure_moordyn
echo "==> building Moorlab's side (cargo build --release --example heave_line)"
cargo build --release --quiet --example heave_line
ML=target/release/examples/heave_line
echo "==> MoorDyn and Moorlab, each at its best honest setting (bench/compare.py)"
(cd bench && "../$VENV/bin/python" compare.py)
echo
echo "==> Moorlab's cost against the size of the mooring, 20 s simulated"
scaling=()
for n in 10 20 50 100 200 400; do scaling+=("$("$ML" 1 "$n" 1 20)"); done
for nl in 1 2 4 8; do scaling+=("$("$ML" 1 100 "$nl" 20)"); done
for n in 10 20 50 100 200 400; do scaling+=("$("$ML" 1 "$n" 1 20 rosenbrock 0.0001)"); done
for nl in 1 2 4 8; do scaling+=("$("$ML" 1 100 "$nl" 20 rosenbrock 0.0001)"); done
python3 - "${scaling[@]}" <<'PY'
import json, sys
print(f"{'integrator':>16}{'lines':>6}{'masses/line':>12}{'total':>7}{'steps':>9}{'wall (s)':>10}{'ms per sim s':>14}{'µs per sim s per mass':>23}")
for row in map(json.loads, sys.argv[1:]):
    total = row['lines'] * row['masses_per_line']
    per_s = 1e3 * row['wall_seconds'] / row['simulated_seconds']
    print(f"{row['integrator'] + ' ' + format(row['tolerance'], '.0e'):>16}{row['lines']:6}{row['masses_per_line']:12}{total:7}{row['steps']:9}{row['wall_seconds']:10.3f}{per_s:14.2f}{1e3*per_s/total:23.1f}")
PY
