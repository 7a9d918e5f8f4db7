#!/usr/bin/env bash
# The engine's speed under wasm in Node next to the native figures (dogfight bench).
set -euo pipefail
cd "$(dirname "$0")/.."
wasm-pack build --release --target nodejs --out-dir target/pkg-node >/dev/null 2>&1
echo "wasm (Node $(node --version)):"
node scripts/bench-wasm.cjs target/pkg-node/smcts_dogfight.js
echo "native:"
cargo run --release -q --bin dogfight -- bench --seconds 1
