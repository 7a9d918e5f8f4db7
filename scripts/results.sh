#!/usr/bin/env bash
# Regenerates docs/results.md and docs/figures/*.svg: the paper's Cases I-IV and the
# studies beyond it. Takes about eleven minutes on two cores; pass e.g. --scale 0.1 for a
# quick look (fewer games), or --threads N. (Measured: 665 s on 2 cores.)
set -euo pipefail
cd "$(dirname "$0")/.."
cargo run --release --bin dogfight -- results --out docs/results.md --figures figures "$@"
