#!/usr/bin/env bash
# The engine's speed under wasm in Node next to the native figures (dogfight bench).
set -euo pipefail
cd "$(dirname "$0")/.."
source scripts/tools.sh
wasm_pack_build nodejs target/pkg-node
echo "wasm (Node $(node --version)):"
node scripts/bench-wasm.cjs target/pkg-node/smcts_dogfight.js
echo "native:"
cargo run --release -q --bin dogfight -- bench --seconds 1
