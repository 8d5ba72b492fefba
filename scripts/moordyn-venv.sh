# Sourced by scripts/test.sh and bench/compare.sh: makes bench/.venv with
# MoorDyn 2.7.2 from PyPI if it is not there (for the side-by-side benchmark
# and the MoorDyn interoperability test, which finds it there).
ensure_moordyn() {
  local venv=bench/.venv
  if ! "$venv/bin/python" -c "import moordyn" 2>/dev/null; then
    echo "==> creating $venv with moordyn==2.7.2 (pip)"
    python3 -m venv "$venv"
    "$venv/bin/pip" install -q moordyn==2.7.2
  fi
}
