# shellcheck shell=bash
# Sourced (not run) by every fourws script: repo paths, tool paths and a
# scratch area inside the ignored .cache/ folder so that builds, browsers and
# test runs leave nothing behind in $HOME or /tmp.
#
#   source "$(dirname "${BASH_SOURCE[0]}")/env.sh"

if [[ -z "${FOURWS_ENV_LOADED:-}" ]]; then
  FOURWS_ENV_LOADED=1

  FOURWS_ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
  FOURWS_SCRIPTS="$FOURWS_ROOT/scripts"
  FOURWS_CACHE="$FOURWS_ROOT/.cache"
  export FOURWS_ROOT FOURWS_SCRIPTS FOURWS_CACHE

  # Chromium's profiles (user-data-dir) are made by Playwright and chromedriver
  # in TMPDIR; its crash reports go below XDG_CONFIG_HOME.
  mkdir -p "$FOURWS_CACHE/tmp" "$FOURWS_CACHE/config" "$FOURWS_CACHE/xdg-cache" "$FOURWS_CACHE/npm"
  # The repo's package.json says "type": "module"; tools that write CommonJS
  # .js files into TMPDIR (wasm-bindgen-test-runner's Node harness) need the
  # nearest package.json above them to say otherwise.
  [[ -f "$FOURWS_CACHE/package.json" ]] \
    || printf '{ "type": "commonjs", "private": true }\n' >"$FOURWS_CACHE/package.json"
  export TMPDIR="$FOURWS_CACHE/tmp"
  export XDG_CONFIG_HOME="$FOURWS_CACHE/config"
  export XDG_CACHE_HOME="$FOURWS_CACHE/xdg-cache"
  # npm's own download cache and logs stay in the project too.
  export npm_config_cache="$FOURWS_CACHE/npm"
  export npm_config_update_notifier=false npm_config_fund=false npm_config_audit=false
  # Playwright drives Debian's Chromium; it must never fetch a browser of its own.
  export PLAYWRIGHT_SKIP_BROWSER_DOWNLOAD=1
  export PLAYWRIGHT_BROWSERS_PATH="$FOURWS_CACHE/ms-playwright"

  # Tools installed by rustup / cargo install live in $CARGO_HOME/bin.
  _fourws_cargo_bin="${CARGO_HOME:-$HOME/.cargo}/bin"
  if [[ -d "$_fourws_cargo_bin" && ":$PATH:" != *":$_fourws_cargo_bin:"* ]]; then
    export PATH="$_fourws_cargo_bin:$PATH"
  fi
  unset _fourws_cargo_bin
  # npm-installed tools (wasm-opt from binaryen, playwright).
  FOURWS_NODE_BIN="$FOURWS_ROOT/node_modules/.bin"
  export FOURWS_NODE_BIN

  FOURWS_CHROMIUM="${FOURWS_CHROMIUM:-/usr/bin/chromium}"
  FOURWS_CHROMEDRIVER="${FOURWS_CHROMEDRIVER:-/usr/bin/chromedriver}"
  export FOURWS_CHROMIUM FOURWS_CHROMEDRIVER

  # Messages: "fourws: ..." on stderr; die prints and exits 1.
  fourws_say() { printf 'fourws: %s\n' "$*" >&2; }
  fourws_die() { printf 'fourws: ERROR: %s\n' "$*" >&2; exit 1; }
fi
