#!/usr/bin/env bash
# Side-by-side benchmark: MoorDyn 2.7.2 (its Python wrapper, in a venv made
# here) and Moorlab on the report's test line under forced heave, 300 s,
# median of 5 runs each, in the same run; then Moorlab's cost against the
# number of masses and of lines. Prints a table; takes a few minutes.
set -euo pipefail
cd "$(dirname "$0")/.."
VENV=bench/.venv
. scripts/moordyn-venv.sh
ensure_moordyn
echo "==> building Moorlab's side (cargo build --release --example heave_line)"
cargo build --release --quiet --example heave_line
ML=target/release/examples/heave_line
echo "==> running both, 5 times each"
md=$("$VENV/bin/python" bench/moordyn_line.py 5)
ml=$("$ML" 5)
mr=$("$ML" 5 10 1 300 rosenbrock 0.0001)
mr3=$("$ML" 5 10 1 300 rosenbrock 0.001)
scaling=()
for n in 10 20 50 100 200 400; do scaling+=("$("$ML" 1 "$n" 1 20)"); done
for nl in 1 2 4 8; do scaling+=("$("$ML" 1 100 "$nl" 20)"); done
for n in 10 20 50 100 200 400; do scaling+=("$("$ML" 1 "$n" 1 20 rosenbrock 0.0001)"); done
for nl in 1 2 4 8; do scaling+=("$("$ML" 1 100 "$nl" 20 rosenbrock 0.0001)"); done
python3 - "$md" "$ml" "$mr" "$mr3" "${scaling[@]}" <<'PY'
import json, sys
md, ml, mr, mr3 = (json.loads(a) for a in sys.argv[1:5])
print()
print("Report test line, fairlead heave 1.5 m at 7 s, 300 s simulated (median of 5 runs)")
print(f"{'':28}{'wall (s)':>10}{'max T (kN)':>12}{'min T (kN)':>12}")
print(f"{'MoorDyn 2.7.2, RK2 5 ms':28}{md['wall_seconds']:10.3f}{md['max_tension']/1e3:12.2f}{md['min_tension']/1e3:12.2f}")
for name, r in [("Moorlab, Dormand-Prince 1e-6", ml), ("Moorlab, Rosenbrock-W 1e-4", mr), ("Moorlab, Rosenbrock-W 1e-3", mr3)]:
    print(f"{name:28}{r['wall_seconds']:10.3f}{r['max_tension']/1e3:12.2f}{r['min_tension']/1e3:12.2f}")
for name, r in [("Dormand-Prince", ml), ("Rosenbrock-W 1e-4", mr), ("Rosenbrock-W 1e-3", mr3)]:
    print(f"{name}: {md['wall_seconds']/r['wall_seconds']:.2f}x MoorDyn's speed; tension vs MoorDyn: max {100*(r['max_tension']/md['max_tension']-1):+.2f}%, min {100*(r['min_tension']/md['min_tension']-1):+.2f}% (steady, t > 150 s); {r['steps']} steps, {r['rhs_evaluations']} RHS evaluations")
print()
print("Moorlab scaling (20 s simulated)")
print(f"{'integrator':>16}{'lines':>6}{'masses/line':>12}{'total':>7}{'steps':>9}{'wall (s)':>10}{'ms per sim s':>14}{'µs per sim s per mass':>23}")
for row in map(json.loads, sys.argv[5:]):
    total = row['lines'] * row['masses_per_line']
    per_s = 1e3 * row['wall_seconds'] / row['simulated_seconds']
    print(f"{row['integrator'] + ' ' + format(row['tolerance'], '.0e'):>16}{row['lines']:6}{row['masses_per_line']:12}{total:7}{row['steps']:9}{row['wall_seconds']:10.3f}{per_s:14.2f}{1e3*per_s/total:23.1f}")
PY
