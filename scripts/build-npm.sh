#!/usr/bin/env bash
# Builds the npm package into pkg/:
#   www/pkg/  the web/bundler ESM build of the wasm API (the package's browser entry)
#   www/      the playground and the widget as www/ lays them out: widget.js
#             (<smcts-dogfight>), the pages, and the folders their modules import
#             (dogfight/ matrix/ goofspiel/ engine/ canvas/ shared/ styles/)
#   node/     the Node build
# one package.json choosing between them. wasm-opt (binaryen from npm, never Debian's,
# whose version breaks the output) runs as scripts/tools.sh sets it up.
set -euo pipefail
cd "$(dirname "$0")/.."
source scripts/tools.sh
# The two builds of scripts/tools.sh (each made only when a source is newer), copied.
build_www_pkg
build_node_pkg
rm -rf pkg
mkdir -p pkg/www
cp -r www/pkg pkg/www/pkg
cp -r target/pkg-node pkg/node
# The playground and the widget: the entry points at the top of www/ and every folder
# of modules and styles under them, relative paths kept (the widget finds its worker,
# styles and wasm next to itself with new URL(..., import.meta.url)). The type-check
# configs stay behind; the single-module demos live in examples/, outside the package.
for f in www/*.js www/*.d.ts www/index.html www/course-example.html; do
  cp "$f" pkg/www/
done
for d in dogfight matrix goofspiel engine canvas shared styles; do
  cp -r "www/$d" pkg/www/
done
# The Node build is CommonJS inside a "type": "module" package.
echo '{ "type": "commonjs" }' > pkg/node/package.json
VERSION=$(awk -F'"' '/^version = / {print $2; exit}' Cargo.toml)
sed "s/\"version\": \"0.0.0\"/\"version\": \"$VERSION\"/" npm/package.json > pkg/package.json
cp npm/README.md pkg/README.md
raw=$(stat -c %s pkg/www/pkg/smcts_dogfight_bg.wasm)
gz=$(gzip -9 -c pkg/www/pkg/smcts_dogfight_bg.wasm | wc -c)
echo "pkg/ ready: smcts-dogfight $VERSION, web .wasm $raw bytes ($gz gzipped)"
