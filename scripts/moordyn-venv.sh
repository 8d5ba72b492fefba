# Sourced by scripts/test.sh and bench/compare.sh: makes bench/.venv with
# the peers from PyPI if they are not there: MoorDyn 2.7.2 (the side-by-side
# benchmark and the interoperability test) and Capytaine 3.0.0 (the hull's
# radiation coefficients, tests/radiation.rs) and MoorPy 1.3.0 (line types by
# material and size, tests/line_types.rs). The tests find them there.
ensure_moordyn() {
  local venv=bench/.venv
  if ! "$venv/bin/python" -c "import moordyn" 2>/dev/null; then
    echo "==> creating $venv with moordyn==2.7.2 (pip)"
    python3 -m venv "$venv"
    "$venv/bin/pip" install -q moordyn==2.7.2
  fi
}

# ensure_peer MODULE SPEC: adds SPEC (pip) to the venv when MODULE is missing.
ensure_peer() {
  local venv=bench/.venv
  ensure_moordyn
  if ! "$venv/bin/python" -c "import $1" 2>/dev/null; then
    echo "==> adding $2 to $venv (pip)"
    "$venv/bin/pip" install -q "$2"
  fi
}

ensure_capytaine() { ensure_peer capytaine capytaine==3.0.0; }
ensure_moorpy() { ensure_peer moorpy moorpy==1.3.0; }
