#!/usr/bin/env bash
# The whole fourws test suite, in order, stopping at the first failure.
#
#   scripts/test.sh [STEP...]        (npm test; npm test -- e2e  runs only that step)
#
# Steps (tools always runs first):
#   tools         scripts/ensure-tools.sh all (installs whatever is missing)
#   clippy        cargo clippy --workspace --all-targets -- -D warnings, and the wasm adapter
#                 for wasm32-unknown-unknown, and fourws-core's docs with warnings denied
#                 (FOURWS_CLIPPY=0 npm test skips it)
#   native        cargo test --workspace --release --no-fail-fast
#   nostd         cargo build -p fourws-core --no-default-features --target wasm32v1-none
#                 (and again with --features serde)
#   wasm-node     cargo test -p fourws-wasm --release --target wasm32-unknown-unknown, in Node
#   wasm-browser  the same tests in headless Chromium (chromedriver + webdriver.json)
#   site          scripts/build.sh (release wasm, wasm-opt, dist/); fails if the wasm is 60 000
#                 bytes gzipped or more
#   e2e           npx playwright test (tests/*.spec.mjs against dist/)
#
# Ends with one line "steps: N passed, N failed".
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/env.sh"
cd "$FOURWS_ROOT"

# A TMPDIR of this run's own (browser profiles, the wasm test harness), removed at the end.
run_tmp="$(mktemp -d "$FOURWS_CACHE/tmp/test.XXXXXX")"
export TMPDIR="$run_tmp"
trap 'rm -rf "$run_tmp"' EXIT

known_steps=(tools clippy native nostd wasm-node wasm-browser site e2e)
default_steps=(clippy native nostd wasm-node wasm-browser site e2e)
[[ "${FOURWS_CLIPPY:-}" == 0 ]] && default_steps=("${default_steps[@]:1}")
if (( $# )); then
  for s in "$@"; do
    [[ " ${known_steps[*]} " == *" $s "* ]] \
      || fourws_die "unknown step '$s' (steps: ${known_steps[*]})"
  done
  selected=("$@")
else
  selected=("${default_steps[@]}")
fi
steps=(tools)
for s in "${selected[@]}"; do
  [[ -n "$s" && "$s" != tools ]] && steps+=("$s")
done

wasm_test_env() {
  export CARGO_TARGET_WASM32_UNKNOWN_UNKNOWN_RUNNER=wasm-bindgen-test-runner
  export WASM_BINDGEN_TEST_TIMEOUT="${WASM_BINDGEN_TEST_TIMEOUT:-300}"
}

step_tools() { bash "$FOURWS_SCRIPTS/ensure-tools.sh" all; }

step_clippy() {
  cargo clippy --workspace --all-targets -- -D warnings
  cargo clippy -p fourws-wasm --all-targets --target wasm32-unknown-unknown -- -D warnings
  # The library's documentation: every intra-doc link resolves (its examples run in `native`).
  RUSTDOCFLAGS="-D warnings" cargo doc -p fourws-core --no-deps --all-features
}

step_native() { cargo test --workspace --release --no-fail-fast; }

step_nostd() {
  cargo build -p fourws-core --no-default-features --target wasm32v1-none
  cargo build -p fourws-core --no-default-features --features serde --target wasm32v1-none
}

step_wasm-node() {
  wasm_test_env
  # No run_in_browser configuration in the tests: with no WASM_BINDGEN_USE_* set,
  # wasm-bindgen-test-runner runs them in Node.
  if grep -rqs 'wasm_bindgen_test_configure' crates/fourws-wasm/src crates/fourws-wasm/tests; then
    fourws_say "WARNING: crates/fourws-wasm uses wasm_bindgen_test_configure!, which pins the tests to one environment; the Node and browser runs would not run the same tests"
  fi
  cargo test -p fourws-wasm --release --target wasm32-unknown-unknown
}

step_wasm-browser() {
  wasm_test_env
  export WASM_BINDGEN_USE_BROWSER=1
  export CHROMEDRIVER="$FOURWS_CHROMEDRIVER"
  export WASM_BINDGEN_TEST_WEBDRIVER_JSON="$FOURWS_ROOT/crates/fourws-wasm/webdriver.json"
  cargo test -p fourws-wasm --release --target wasm32-unknown-unknown
}

step_site() {
  bash "$FOURWS_SCRIPTS/build.sh"
  # The size target of the performance issue: the release wasm under 60 KB gzipped.
  local gz
  gz="$(gzip -9 -c dist/pkg/fourws_wasm_bg.wasm | wc -c)"
  (( gz < 60000 )) || fourws_die "the release wasm is $gz bytes gzipped, over the 60 000 it must stay under"
}

step_e2e() {
  [[ -f dist/index.html ]] || fourws_die "dist/ is not built: run the 'site' step first (npm run build)"
  # A fixed port for Playwright's webServer, chosen free now (the config and its
  # workers read it from the environment).
  if [[ -z "${FOURWS_TEST_PORT:-}" ]]; then
    FOURWS_TEST_PORT="$(node -e '
      const net = require("net");
      const tryPort = (p) => { const s = net.createServer(); s.once("error", () => tryPort(p + 1));
        s.listen(p, "127.0.0.1", () => s.close(() => console.log(p))); };
      tryPort(18080);')"
  fi
  export FOURWS_TEST_PORT
  "$FOURWS_NODE_BIN/playwright" test
}

passed=0
failed=0
summary=()
total=${#steps[@]}
suite_start=$SECONDS
i=0
for s in "${steps[@]}"; do
  i=$((i + 1))
  printf '\n==> fourws test [%d/%d] %s\n' "$i" "$total" "$s" >&2
  start=$SECONDS
  set +e
  ( set -euo pipefail; "step_$s" )
  rc=$?
  set -e
  took=$((SECONDS - start))
  if (( rc == 0 )); then
    passed=$((passed + 1))
    summary+=("  ok    $s (${took}s)")
  else
    failed=$((failed + 1))
    summary+=("  FAIL  $s (${took}s, exit $rc)")
    break
  fi
done

skipped=$((total - passed - failed))
printf '\n==> fourws test summary (%ds)\n' "$((SECONDS - suite_start))"
printf '%s\n' "${summary[@]}"
if (( skipped )); then
  printf '  stopped at the first failure; not run: %s\n' "${steps[*]:$((passed + failed))}"
fi
printf 'steps: %d passed, %d failed\n' "$passed" "$failed"
(( failed == 0 ))
