#!/usr/bin/env bash
# Benchmarks, measured side by side in one run, written to bench/results/bench.{md,json}:
#
#   scripts/bench.sh [--no-commonroad] [--no-build] [--rounds N] [--runs N] [--frames-s S]
#                    [--criterion [CRITERION ARGS...]]
#   (npm run bench;  npm run bench -- --no-commonroad;  npm run bench -- --criterion rk4)
#
# 1. the machine (CPU, cores, OS, tool versions, date, load);
# 2. scripts/build.sh: the release wasm and dist/ (skip with --no-build: dist/ must be built);
# 3. N interleaved rounds (default 3) of
#      native: cargo run --release --example bench_native -- --json (crates/fourws-core/examples)
#      wasm:   node bench/wasm-bench.mjs --no-frames: the same workloads on the release wasm in
#              Chromium (the adapter's bench* exports), and the page's runExperiment call;
#    then the same rows as pairs of calls moments apart, native then wasm or wasm then native
#    (wasm-bench.mjs --paired, bench_native --serve): the ratio the target is judged on;
# 4. the main page's per-frame main-thread time in compare mode with four cars (wasm-bench.mjs,
#    S seconds per prediction mode, default 10);
# 5. the wasm's size, raw and gzip -9;
# 6. bench/run-commonroad.sh (the CommonRoad comparison, bench/results/commonroad.md), unless
#    --no-commonroad;
# 7. bench/report.mjs: the table, each target met or not.
# --criterion also runs the Criterion benches of fourws-core (crates/fourws-core/benches/), the
# arguments after it going to Criterion (filters and options).
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/env.sh"
cd "$FOURWS_ROOT"
command -v cargo >/dev/null 2>&1 || fourws_die "cargo not found: install Rust with rustup"

commonroad=1 build=1 rounds=3 runs=9 frames_s=10 criterion=0
criterion_args=()
while (( $# )); do
  case "$1" in
    --no-commonroad) commonroad=0 ;;
    --no-build) build=0 ;;
    --rounds) rounds="${2:?--rounds needs a number}"; shift ;;
    --runs) runs="${2:?--runs needs a number}"; shift ;;
    --frames-s) frames_s="${2:?--frames-s needs seconds}"; shift ;;
    --criterion) criterion=1; shift; criterion_args=("$@"); break ;;
    *) fourws_die "bench: unknown option '$1' (see scripts/bench.sh)" ;;
  esac
  shift
done

out="$FOURWS_CACHE/bench"
rm -rf "$out"
mkdir -p "$out"

# ---------------------------------------------------------------- 1. machine
load() { cut -d' ' -f1-3 /proc/loadavg | sed 's/ /, /g; s/^/[/; s/$/]/'; }
machine_cpu="$(grep -m1 'model name' /proc/cpuinfo 2>/dev/null | cut -d: -f2- | sed 's/^ *//' || true)"
machine_os="$( (. /etc/os-release 2>/dev/null && printf '%s' "$PRETTY_NAME") || uname -s) (Linux $(uname -r))"
load_before="$(load)"

# ---------------------------------------------------------------- 2. build
if (( build )); then
  bash "$FOURWS_SCRIPTS/build.sh"
fi
[[ -f dist/pkg/fourws_wasm_bg.wasm ]] || fourws_die "dist/ is not built: run npm run build (or drop --no-build)"

# ---------------------------------------------------------------- 3. rounds
fourws_say "cargo build --release --example bench_native"
cargo build -q --release --example bench_native -p fourws-core
native_bin="$(cargo metadata --format-version 1 --no-deps \
  | node -e 'let s="";process.stdin.on("data",d=>s+=d).on("end",()=>console.log(JSON.parse(s).target_directory))')/release/examples/bench_native"
[[ -x "$native_bin" ]] || fourws_die "no $native_bin"
for ((i = 1; i <= rounds; i++)); do
  fourws_say "round $i/$rounds: native"
  "$native_bin" --json --runs "$runs" >"$out/native-$i.json"
  fourws_say "round $i/$rounds: wasm in Chromium"
  node bench/wasm-bench.mjs --root dist --runs "$runs" --no-frames --out "$out/browser-$i.json" >/dev/null
done

fourws_say "paired: native and wasm calls alternated"
node bench/wasm-bench.mjs --root dist --no-frames --no-wasm --paired "$native_bin" --out "$out/paired.json" >/dev/null

# ---------------------------------------------------------------- 4. frames
fourws_say "frames: compare mode, four cars, ${frames_s} s per prediction mode"
node bench/wasm-bench.mjs --root dist --no-wasm --frames-s "$frames_s" --out "$out/frames.json" >/dev/null

# ---------------------------------------------------------------- 5. size
wasm=dist/pkg/fourws_wasm_bg.wasm
js=dist/pkg/fourws_wasm.js
printf '{"raw":%d,"gzip":%d,"js_raw":%d,"js_gzip":%d}\n' \
  "$(wc -c <"$wasm")" "$(gzip -9 -c "$wasm" | wc -c)" "$(wc -c <"$js")" "$(gzip -9 -c "$js" | wc -c)" >"$out/size.json"

# ---------------------------------------------------------------- 6. CommonRoad
if (( commonroad )); then
  fourws_say "bench/run-commonroad.sh"
  if bash bench/run-commonroad.sh; then
    echo "Ran in the same \`npm run bench\`: bench/run-commonroad.sh wrote [commonroad.md](commonroad.md) (fourws against CommonRoad's multi-body model on the same ramp, both timed in that script's own interleaved rounds)." >"$out/commonroad.txt"
  else
    fourws_say "WARNING: bench/run-commonroad.sh failed; the rest of the report stands"
    echo "bench/run-commonroad.sh failed in this run; see its output. [commonroad.md](commonroad.md) is from an earlier run." >"$out/commonroad.txt"
  fi
fi

# ---------------------------------------------------------------- 7. report
node -e '
  const fs = require("fs");
  const [out, cpu, cores, os, before, after, rustc, node, wb, wo, pw] = process.argv.slice(1);
  fs.writeFileSync(out + "/machine.json", JSON.stringify({
    cpu, cores: Number(cores), os, load_before: before, load_after: after, rustc, node, wasm_bindgen: wb,
    wasm_opt: wo, playwright: pw, date: new Date().toISOString().slice(0, 16).replace("T", " "),
  }, null, 2));
' "$out" "$machine_cpu" "$(nproc)" "$machine_os" "$load_before" "$(load)" "$(rustc --version)" "$(node --version)" \
  "$(wasm-bindgen --version 2>/dev/null | awk '{print $2}')" "$("$FOURWS_NODE_BIN/wasm-opt" --version 2>/dev/null | awk '{print $3}')" \
  "$(node -e 'console.log(require("@playwright/test/package.json").version)' 2>/dev/null)"
node bench/report.mjs "$out" >/dev/null
fourws_say "wrote bench/results/bench.md and bench/results/bench.json"

# ---------------------------------------------------------------- criterion (opt-in)
if (( criterion )); then
  mapfile -t benches < <(cargo metadata --format-version 1 --no-deps | node -e '
    let s = ""; process.stdin.on("data", (d) => (s += d)).on("end", () => {
      const pkg = JSON.parse(s).packages.find((p) => p.name === "fourws-core");
      for (const t of pkg?.targets ?? []) if (t.kind.includes("bench")) console.log(t.name);
    });')
  (( ${#benches[@]} )) || fourws_die "fourws-core has no bench targets (crates/fourws-core/benches/)"
  bench_args=()
  for b in "${benches[@]}"; do bench_args+=(--bench "$b"); done
  cargo bench -p fourws-core "${bench_args[@]}" -- "${criterion_args[@]}"
fi
