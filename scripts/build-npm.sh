#!/usr/bin/env bash
# Builds the npm package into pkg/:
#   www/pkg/  the web/bundler ESM build of the wasm API (the package's browser entry)
#   www/      the playground's modules: widget.js (<smcts-dogfight>), the page, workers
#   node/     the Node build
# one package.json choosing between them. wasm-opt runs when the npm package binaryen
# is installed in target/ts-tools (scripts/tools.sh installs it); Debian's binaryen is
# never used (its version breaks the output).
set -euo pipefail
cd "$(dirname "$0")/.."
rm -rf pkg
wasm-pack build --release --target web --out-dir pkg/www/pkg --out-name smcts_dogfight >/dev/null 2>&1 \
  || wasm-pack build --release --target web --out-dir pkg/www/pkg --out-name smcts_dogfight
wasm-pack build --release --target nodejs --out-dir pkg/node --out-name smcts_dogfight >/dev/null 2>&1 \
  || wasm-pack build --release --target nodejs --out-dir pkg/node --out-name smcts_dogfight
WASM_OPT=target/ts-tools/node_modules/.bin/wasm-opt
for d in www/pkg node; do
  rm -f pkg/$d/package.json pkg/$d/README.md pkg/$d/.gitignore
  if [ -x "$WASM_OPT" ]; then
    "$WASM_OPT" -O3 --enable-bulk-memory --enable-nontrapping-float-to-int --enable-sign-ext \
      --enable-mutable-globals pkg/$d/smcts_dogfight_bg.wasm -o pkg/$d/smcts_dogfight_bg.wasm
  fi
done
# The playground and the widget: every module and stylesheet of www/ except demos.
for f in www/*.js www/*.d.ts www/*.css www/index.html www/course-example.html; do
  cp "$f" pkg/www/
done
# The Node build is CommonJS inside a "type": "module" package.
echo '{ "type": "commonjs" }' > pkg/node/package.json
VERSION=$(awk -F'"' '/^version = / {print $2; exit}' Cargo.toml)
sed "s/\"version\": \"0.0.0\"/\"version\": \"$VERSION\"/" npm/package.json > pkg/package.json
cp npm/README.md pkg/README.md
raw=$(stat -c %s pkg/www/pkg/smcts_dogfight_bg.wasm)
gz=$(gzip -9 -c pkg/www/pkg/smcts_dogfight_bg.wasm | wc -c)
echo "pkg/ ready: smcts-dogfight $VERSION, web .wasm $raw bytes ($gz gzipped)"
