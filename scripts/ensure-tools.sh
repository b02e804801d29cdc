#!/usr/bin/env bash
# Make sure every tool the build and the tests need is installed; install what
# is missing. Idempotent and silent when everything is already there.
#
#   scripts/ensure-tools.sh [build|test|all]     (default: all)
#
#   build: Rust target wasm32-unknown-unknown, wasm-bindgen CLI at exactly the
#          version of the wasm-bindgen crate in Cargo.lock, npm dependencies
#          (binaryen's wasm-opt, uPlot, Playwright) via `npm ci`.
#   test:  build + Rust target wasm32v1-none, clippy, wasm-bindgen-test-runner,
#          Debian's chromium + chromium-driver (apt-get, needs root).
#
# Nothing is downloaded from outside the package registries: browsers come from
# apt, never from `playwright install`.
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/env.sh"

want="${1:-all}"
case "$want" in
  build|test|all) ;;
  *) fourws_die "ensure-tools: unknown group '$want' (expected build, test or all)" ;;
esac

# Two scripts started at once (npm start in one terminal, npm test in another)
# must not both run `npm ci` or `cargo install` into the same place.
exec 9>"$FOURWS_CACHE/ensure-tools.lock"
if command -v flock >/dev/null 2>&1; then
  flock 9
fi

# ---------------------------------------------------------------- Rust
command -v cargo >/dev/null 2>&1 \
  || fourws_die "cargo not found. Install Rust with rustup (https://rustup.rs) and re-run; PATH is $PATH"
command -v rustup >/dev/null 2>&1 \
  || fourws_die "rustup not found: it is needed to add the wasm32 targets (rustup target add wasm32-unknown-unknown wasm32v1-none)"

targets=(wasm32-unknown-unknown)
[[ "$want" != build ]] && targets+=(wasm32v1-none)
installed_targets="$(rustup target list --installed)"
for t in "${targets[@]}"; do
  if ! grep -qx "$t" <<<"$installed_targets"; then
    fourws_say "adding Rust target $t"
    rustup target add "$t" >&2 || fourws_die "rustup target add $t failed"
  fi
done

if [[ "$want" != build ]] && ! cargo clippy --version >/dev/null 2>&1; then
  fourws_say "adding rustup component clippy"
  rustup component add clippy >&2 || fourws_die "rustup component add clippy failed"
fi

# ---------------------------------------------------------------- wasm-bindgen CLI
lock="$FOURWS_ROOT/Cargo.lock"
if [[ ! -f "$lock" ]]; then
  fourws_say "Cargo.lock missing: generating it"
  (cd "$FOURWS_ROOT" && cargo generate-lockfile >&2) || fourws_die "cargo generate-lockfile failed"
fi
wb_version="$(awk '
  $0 == "[[package]]" { name = "" }
  $1 == "name" && $3 == "\"wasm-bindgen\"" { name = "wasm-bindgen" }
  name == "wasm-bindgen" && $1 == "version" { gsub(/"/, "", $3); print $3; exit }
' "$lock")"
[[ -n "$wb_version" ]] || fourws_die "could not read the wasm-bindgen crate version from $lock"

have_version() { # tool -> prints its version number, or nothing
  command -v "$1" >/dev/null 2>&1 || return 0
  "$1" --version 2>/dev/null | awk '{ print $2; exit }'
}
need_cli=0
[[ "$(have_version wasm-bindgen)" == "$wb_version" ]] || need_cli=1
if [[ "$want" != build ]]; then
  [[ "$(have_version wasm-bindgen-test-runner)" == "$wb_version" ]] || need_cli=1
fi
if (( need_cli )); then
  fourws_say "installing wasm-bindgen-cli $wb_version (matches Cargo.lock; takes a few minutes)"
  cargo install wasm-bindgen-cli --version "$wb_version" --force >&2 \
    || fourws_die "cargo install wasm-bindgen-cli --version $wb_version failed"
  hash -r
  [[ "$(have_version wasm-bindgen)" == "$wb_version" ]] \
    || fourws_die "after cargo install, 'wasm-bindgen --version' is '$(have_version wasm-bindgen)', expected $wb_version (is ${CARGO_HOME:-$HOME/.cargo}/bin first in PATH?)"
fi

# ---------------------------------------------------------------- Chromium (tests only)
if [[ "$want" != build ]]; then
  if [[ ! -x "$FOURWS_CHROMIUM" || ! -x "$FOURWS_CHROMEDRIVER" ]]; then
    fourws_say "installing Debian's chromium and chromium-driver with apt-get"
    command -v apt-get >/dev/null 2>&1 \
      || fourws_die "$FOURWS_CHROMIUM or $FOURWS_CHROMEDRIVER is missing and apt-get is not available: install Chromium and ChromeDriver (same version) by hand"
    sudo=()
    if [[ "$(id -u)" != 0 ]]; then
      command -v sudo >/dev/null 2>&1 && sudo -n true 2>/dev/null \
        || fourws_die "chromium/chromium-driver missing and not root (no password-less sudo): run 'apt-get install -y chromium chromium-driver' as root"
      sudo=(sudo -n)
    fi
    export DEBIAN_FRONTEND=noninteractive
    apt_ok=0
    for attempt in 1 2 3; do
      if "${sudo[@]}" apt-get update -qq >&2 \
        && "${sudo[@]}" apt-get install -y -qq chromium chromium-driver >&2; then
        apt_ok=1; break
      fi
      fourws_say "apt-get failed (attempt $attempt), retrying"
      sleep $((attempt * 5))
    done
    (( apt_ok )) || fourws_die "apt-get install chromium chromium-driver failed"
    [[ -x "$FOURWS_CHROMIUM" && -x "$FOURWS_CHROMEDRIVER" ]] \
      || fourws_die "apt-get installed chromium, but $FOURWS_CHROMIUM / $FOURWS_CHROMEDRIVER are still missing"
  fi
fi

# ---------------------------------------------------------------- npm packages
command -v node >/dev/null 2>&1 || fourws_die "node not found: install Node.js 20 or newer (with npm)"
command -v npm >/dev/null 2>&1 || fourws_die "npm not found: install npm (it comes with Node.js)"
node_major="$(node -p 'process.versions.node.split(".")[0]')"
(( node_major >= 20 )) || fourws_die "Node.js $(node --version) is too old: 20 or newer is needed"

stamp="$FOURWS_ROOT/node_modules/.fourws-install-stamp"
lock_sum() { cat "$FOURWS_ROOT/package.json" "$FOURWS_ROOT/package-lock.json" 2>/dev/null | cksum; }
npm_ok() {
  [[ -f "$FOURWS_ROOT/package-lock.json" && -f "$stamp" ]] || return 1
  [[ "$(cat "$stamp")" == "$(lock_sum)" ]] || return 1
  [[ -x "$FOURWS_NODE_BIN/wasm-opt" && -x "$FOURWS_NODE_BIN/playwright" ]] || return 1
  [[ -f "$FOURWS_ROOT/node_modules/uplot/dist/uPlot.esm.js" ]] || return 1
}
if ! npm_ok; then
  cd "$FOURWS_ROOT"
  if [[ -f package-lock.json ]]; then
    fourws_say "installing npm dependencies (npm ci)"
    npm ci --no-audit --no-fund --loglevel=error >&2 || fourws_die "npm ci failed"
  else
    fourws_say "package-lock.json missing: npm install (commit the package-lock.json it writes)"
    npm install --no-audit --no-fund --loglevel=error >&2 || fourws_die "npm install failed"
  fi
  lock_sum >"$stamp"
  npm_ok || fourws_die "npm dependencies installed, but node_modules/.bin/wasm-opt, node_modules/.bin/playwright or uplot are missing"
fi

exit 0
