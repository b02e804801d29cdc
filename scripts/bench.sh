#!/usr/bin/env bash
# Benchmarks: the Criterion benches of fourws-core (crates/fourws-core/benches/),
# i.e. `cargo bench -p fourws-core`, restricted to the bench targets so that
# Criterion options reach only Criterion.
#
#   scripts/bench.sh [ARGS...]     (npm run bench;  npm run bench -- rk4 --measurement-time 2)
#
# Extra arguments go to the bench binaries (Criterion filters and options).
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/env.sh"
cd "$FOURWS_ROOT"
command -v cargo >/dev/null 2>&1 || fourws_die "cargo not found: install Rust with rustup"

mapfile -t benches < <(cargo metadata --format-version 1 --no-deps | node -e '
  let s = ""; process.stdin.on("data", (d) => (s += d)).on("end", () => {
    const pkg = JSON.parse(s).packages.find((p) => p.name === "fourws-core");
    for (const t of pkg?.targets ?? []) if (t.kind.includes("bench")) console.log(t.name);
  });')
(( ${#benches[@]} )) || fourws_die "fourws-core has no bench targets (crates/fourws-core/benches/)"
bench_args=()
for b in "${benches[@]}"; do bench_args+=(--bench "$b"); done
cargo bench -p fourws-core "${bench_args[@]}" -- "$@"
