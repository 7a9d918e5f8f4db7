#!/usr/bin/env bash
# The main job: builds the wasm package (installing the tools once) and serves the
# playground in www/ on http://127.0.0.1:PORT/ (PORT defaults to 8000; PORT=0 picks a
# free one). The single-module demos of examples/ are at /examples/ (they import the
# modules from ../www/, which is www/ again). Stop it with Ctrl-C.
set -euo pipefail
cd "$(dirname "$0")/.."
source scripts/tools.sh
build_www_pkg
exec node scripts/serve.mjs --root www --mount /examples/=examples --mount /www/=www --host 127.0.0.1 --port "${PORT:-8000}"
