#!/usr/bin/env bash
# Runs every test of the project, installing what the tests need first (and skipping
# each install when the right version is already there). Used by README and .ci/run.
set -euo pipefail
cd "$(dirname "$0")/.."

# Each step's seconds, printed at the end of the run (also when a step fails).
STEP_NAME=""
STEP_START=0
RUN_START=$(date +%s.%N)
STEP_TIMES=()
end_step() {
  if [ -n "$STEP_NAME" ]; then
    STEP_TIMES+=("$(awk -v a="$STEP_START" -v b="$(date +%s.%N)" 'BEGIN { printf "%7.1f", b - a }') s  $STEP_NAME")
  fi
  STEP_NAME=""
}
step() {
  end_step
  STEP_NAME="$*"
  STEP_START=$(date +%s.%N)
  printf '\n==> %s\n' "$*"
}
print_times() {
  local rc=$?
  end_step
  printf '\n==> seconds per step%s\n' "$([ "$rc" -eq 0 ] || echo " (the run failed: exit $rc)")"
  printf '  %s\n' "${STEP_TIMES[@]}"
  awk -v a="$RUN_START" -v b="$(date +%s.%N)" 'BEGIN { printf "  %7.1f s  in all\n", b - a }'
}
trap print_times EXIT

step "toolchain: wasm32 target, rustfmt, clippy, wasm-bindgen, wasm-pack, wasm-opt"
for c in rustfmt clippy; do
  if ! rustup component list --installed | grep -q "^$c"; then rustup component add "$c"; fi
done
source scripts/tools.sh

# PNG plots (and their tests) render text with DejaVu Sans.
if [ ! -f /usr/share/fonts/truetype/dejavu/DejaVuSans.ttf ] && [ -z "${DOGFIGHT_FONT:-}" ]; then
  step "installing fonts-dejavu-core (for PNG plots)"
  apt-get update -qq && apt-get install -y -qq fonts-dejavu-core
fi

step "format"
cargo fmt --all --check

step "clippy (native, all targets)"
cargo clippy --all-targets -- -D warnings

step "clippy (wasm32 library and wasm tests)"
cargo clippy --lib --tests --target wasm32-unknown-unknown -- -D warnings

step "native tests"
cargo test --all-targets

step "doc tests"
cargo test --doc

step "the benchmark games against OpenSpiel (scripts/openspiel-check.sh; SKIP only if it cannot be installed)"
bash scripts/openspiel-check.sh

# A release build: the same tests and the same fixture bits as a debug build, its tests
# running in 18-22 s instead of 138 s (their searches in unoptimised wasm), and it
# shares the release dependencies with the wasm packages built below.
step "wasm tests under Node (wasm-pack test --node --release)"
wasm-pack test --node --release

# Each wasm build once per run, used by every step after it: the web build in www/pkg
# (the page, tests/www, tsc, the npm package, e2e) and the Node build in
# target/pkg-node (the npm package, tests/wasm). Both also prove that the core builds
# for wasm32-unknown-unknown.
step "the wasm packages: web (www/pkg) and Node (target/pkg-node), release, wasm-opt"
build_www_pkg
build_node_pkg

step "the TypeScript declarations type-check (tsc --strict on tests/ts/check.ts)"
TSC=target/ts-tools/node_modules/.bin/tsc
if [ ! -x "$TSC" ] || [ "$("$TSC" --version)" != "Version 5.9.3" ]; then
  npm install --silent --no-audit --no-fund --prefix target/ts-tools typescript@5.9.3
fi
"$TSC" -p tests/ts/tsconfig.json

step "the page's modules type-check (tsc --checkJs on www/ against the wasm declarations)"
"$TSC" -p www/jsconfig.json
"$TSC" -p www/jsconfig.worker.json

step "the npm package: pack the builds above, install into a fresh project, run from Node ESM, tsc"
bash scripts/test-npm.sh

step "every wasm entry point against hostile JS values (node --test tests/wasm/, on pkg/node)"
node --test tests/wasm/

step "the page's own modules under Node (node --test tests/www/, with the web build in www/pkg)"
node --test tests/www/

step "the playground and the widget end to end in headless Chromium and Firefox ESR (scripts/e2e.sh)"
bash scripts/e2e.sh

step "all tests passed"
