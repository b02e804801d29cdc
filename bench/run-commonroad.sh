#!/usr/bin/env bash
# fourws vs CommonRoad's multi-body model on the paper's 10 s ramp (issue "Performance", part 2).
#
#   bash bench/run-commonroad.sh [--reps N] [--rust-runs N] [--quick]
#
# Creates the virtualenv .cache/bench-venv if missing (python3 -m venv), installs the pinned
# bench/requirements.txt from PyPI (skipped while the requirements are unchanged), then runs
# bench/commonroad_compare.py, which builds and times the Rust example
# crates/fourws-core/examples/bench_ramp.rs (cargo, release) and the Python side in the same
# invocation, and writes bench/results/commonroad.{md,json}.
# Env: BENCH_VENV (virtualenv path, default .cache/bench-venv), PYTHON, CARGO.
# Needs: python3 (>= 3.11, for the pinned numpy/scipy) with venv, cargo; network: PyPI, crates.io.
# A benchmark, not a test: not part of the test suite.
set -euo pipefail

ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
VENV="${BENCH_VENV:-$ROOT/.cache/bench-venv}"
REQ="$ROOT/bench/requirements.txt"
PYTHON="${PYTHON:-python3}"

if ! command -v "$PYTHON" >/dev/null 2>&1; then
  echo "run-commonroad: $PYTHON not found (set PYTHON=/path/to/python3.11+)" >&2
  exit 1
fi
if ! command -v "${CARGO:-cargo}" >/dev/null 2>&1; then
  echo "run-commonroad: cargo not found" >&2
  exit 1
fi

if [ ! -x "$VENV/bin/python" ]; then
  echo "run-commonroad: creating $VENV" >&2
  mkdir -p "$ROOT/.cache"
  if ! "$PYTHON" -m venv "$VENV"; then
    rm -rf "$VENV"
    # Debian's python3 ships venv/ensurepip separately.
    if [ "$(id -u)" = 0 ] && command -v apt-get >/dev/null 2>&1; then
      echo "run-commonroad: installing python3-venv" >&2
      apt-get update -qq && apt-get install -y -qq python3-venv >/dev/null
      "$PYTHON" -m venv "$VENV"
    else
      echo "run-commonroad: '$PYTHON -m venv' failed; install python3-venv" >&2
      exit 1
    fi
  fi
fi

# Reinstall only when the pins change.
STAMP="$VENV/.bench-requirements"
if ! cmp -s "$REQ" "$STAMP" 2>/dev/null; then
  echo "run-commonroad: installing bench/requirements.txt" >&2
  "$VENV/bin/python" -m pip install --quiet --disable-pip-version-check -r "$REQ"
  cp "$REQ" "$STAMP"
fi

cd "$ROOT"
exec "$VENV/bin/python" "$ROOT/bench/commonroad_compare.py" "$@"
