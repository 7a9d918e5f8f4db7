#!/usr/bin/env bash
# Builds the npm package into pkg/: the web/bundler ESM build (web/) and the Node build
# (node/), one package.json choosing between them. wasm-opt runs when the npm package
# binaryen is installed (npm install --prefix target/ts-tools binaryen); Debian's
# binaryen is never used (its version breaks the output).
set -euo pipefail
cd "$(dirname "$0")/.."
rm -rf pkg
wasm-pack build --release --target web --out-dir pkg/web --out-name smcts_dogfight >/dev/null 2>&1 \
  || wasm-pack build --release --target web --out-dir pkg/web --out-name smcts_dogfight
wasm-pack build --release --target nodejs --out-dir pkg/node --out-name smcts_dogfight >/dev/null 2>&1 \
  || wasm-pack build --release --target nodejs --out-dir pkg/node --out-name smcts_dogfight
WASM_OPT=target/ts-tools/node_modules/.bin/wasm-opt
for d in web node; do
  rm -f pkg/$d/package.json pkg/$d/README.md pkg/$d/.gitignore
  if [ -x "$WASM_OPT" ]; then
    "$WASM_OPT" -O3 --enable-bulk-memory --enable-nontrapping-float-to-int --enable-sign-ext \
      pkg/$d/smcts_dogfight_bg.wasm -o pkg/$d/smcts_dogfight_bg.wasm
  fi
done
# The Node build is CommonJS inside a "type": "module" package.
echo '{ "type": "commonjs" }' > pkg/node/package.json
VERSION=$(awk -F'"' '/^version = / {print $2; exit}' Cargo.toml)
sed "s/\"version\": \"0.0.0\"/\"version\": \"$VERSION\"/" npm/package.json > pkg/package.json
cp npm/README.md pkg/README.md
raw=$(stat -c %s pkg/web/smcts_dogfight_bg.wasm)
gz=$(gzip -9 -c pkg/web/smcts_dogfight_bg.wasm | wc -c)
echo "pkg/ ready: smcts-dogfight $VERSION, web .wasm $raw bytes ($gz gzipped)"
