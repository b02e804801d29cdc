#!/usr/bin/env bash
# Release build of the static site.
#
#   scripts/build.sh            (npm run build)
#
# 1. ensure-tools (Rust wasm target, wasm-bindgen CLI = Cargo.lock's version, npm deps)
# 2. cargo build -p fourws-wasm --release --target wasm32-unknown-unknown
# 3. wasm-bindgen --target web  -> web/pkg/   (fourws_wasm.js, fourws_wasm_bg.wasm)
# 4. wasm-opt -O3 (binaryen from npm) on the .wasm, then a validation by Node's V8
# 5. the experiments catalog -> web/experiments-catalog.json (examples/experiment_catalog.rs);
#    uPlot from node_modules -> web/vendor/ (uPlot.esm.js, uPlot.min.css)
# 6. web/ (+ pkg/ + vendor/) -> dist/, checked to be self-contained: relative
#    paths only, nothing from another origin, nothing the strict CSP would block.
# Prints the raw and gzipped size of the wasm.
#
# web/pkg, web/vendor and web/experiments-catalog.json are generated (git-ignored); dist/ likewise.
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/env.sh"

bash "$FOURWS_SCRIPTS/ensure-tools.sh" build

cd "$FOURWS_ROOT"
[[ -f web/index.html ]] || fourws_die "web/index.html is missing: there is no page to build"

# One build at a time writes web/pkg, web/vendor and dist.
exec 8>"$FOURWS_CACHE/build.lock"
command -v flock >/dev/null 2>&1 && flock 8

target_dir="$(cargo metadata --format-version 1 --no-deps \
  | node -e 'let s="";process.stdin.on("data",d=>s+=d).on("end",()=>console.log(JSON.parse(s).target_directory))')"
[[ -n "$target_dir" ]] || fourws_die "cargo metadata did not report a target directory"

fourws_say "cargo build -p fourws-wasm --release --target wasm32-unknown-unknown"
cargo build -p fourws-wasm --release --target wasm32-unknown-unknown \
  || fourws_die "cargo build of fourws-wasm for wasm32-unknown-unknown failed"
raw_wasm="$target_dir/wasm32-unknown-unknown/release/fourws_wasm.wasm"
[[ -f "$raw_wasm" ]] || fourws_die "cargo did not produce $raw_wasm"

stage="$(mktemp -d "$TMPDIR/pkg.XXXXXX")"
trap 'rm -rf "$stage"' EXIT

fourws_say "wasm-bindgen --target web"
wasm-bindgen --target web --out-dir "$stage" "$raw_wasm" \
  || fourws_die "wasm-bindgen failed on $raw_wasm"
bg="$stage/fourws_wasm_bg.wasm"
[[ -f "$bg" && -f "$stage/fourws_wasm.js" ]] \
  || fourws_die "wasm-bindgen did not write fourws_wasm.js and fourws_wasm_bg.wasm"

# rustc's wasm32-unknown-unknown output uses these post-MVP features (it also
# records them in its target_features section, which wasm-opt reads).
wasm_features=(--enable-bulk-memory --enable-nontrapping-float-to-int --enable-sign-ext
  --enable-mutable-globals --enable-reference-types --enable-multivalue)
# -O3 rather than -Oz: measured within 0.5 % in size, and the page is compute-bound.
fourws_say "wasm-opt -O3"
"$FOURWS_NODE_BIN/wasm-opt" -O3 "${wasm_features[@]}" "$bg" -o "$bg.opt" || fourws_die "wasm-opt failed on $bg"
# Then the custom sections browsers ignore (the tools' names and versions, and the feature list
# that the pass above read).
"$FOURWS_NODE_BIN/wasm-opt" --strip-producers --strip-target-features "${wasm_features[@]}" "$bg.opt" -o "$bg" \
  || fourws_die "wasm-opt could not strip the custom sections of $bg"
rm -f "$bg.opt"
node -e '
  const fs = require("fs");
  const bytes = fs.readFileSync(process.argv[1]);
  if (!WebAssembly.validate(bytes)) { console.error("fourws: ERROR: the optimised wasm does not validate in Node " + process.version); process.exit(1); }
' "$bg"

rm -rf web/pkg
mkdir -p web
cp -R "$stage" web/pkg
chmod 755 web/pkg

# The experiments page's catalog (figures, labels, notes) from the core, as a static file: its text
# stays out of the wasm the main page loads (git-ignored, like web/pkg).
fourws_say "experiments-catalog.json (cargo run -p fourws-core --example experiment_catalog)"
cargo run -q -p fourws-core --example experiment_catalog -- web/experiments-catalog.json \
  || fourws_die "could not write web/experiments-catalog.json"

mkdir -p web/vendor
cp node_modules/uplot/dist/uPlot.esm.js node_modules/uplot/dist/uPlot.min.css web/vendor/
cp node_modules/uplot/LICENSE web/vendor/uPlot.LICENSE 2>/dev/null || true

node "$FOURWS_SCRIPTS/assemble-dist.mjs" web dist

raw_size="$(wc -c <dist/pkg/fourws_wasm_bg.wasm)"
gz_size="$(gzip -9 -c dist/pkg/fourws_wasm_bg.wasm | wc -c)"
fourws_say "wasm: $(( raw_size )) bytes raw, $(( gz_size )) bytes gzip -9 (dist/pkg/fourws_wasm_bg.wasm)"
fourws_say "built dist/ ($(find dist -type f | wc -l) files, $(du -sk dist | cut -f1) KiB)"
