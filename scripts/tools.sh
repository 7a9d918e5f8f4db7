#!/usr/bin/env bash
# Installs what building the wasm needs, each only when missing: the wasm32 target,
# wasm-bindgen-cli at exactly the Cargo.lock version (without --locked: one locked
# dependency of it is missing from the registry) and wasm-pack. Sourced by
# scripts/playground.sh and scripts/test.sh.
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."

if ! rustup target list --installed | grep -qx wasm32-unknown-unknown; then
  echo "==> adding the wasm32-unknown-unknown target"
  rustup target add wasm32-unknown-unknown
fi
WBG_VERSION=$(awk '/^name = "wasm-bindgen"$/ {getline; gsub(/version = |"/, ""); print; exit}' Cargo.lock)
if [ "$(wasm-bindgen --version 2>/dev/null | awk '{print $2}')" != "$WBG_VERSION" ]; then
  echo "==> installing wasm-bindgen-cli $WBG_VERSION (about 4 minutes, once)"
  cargo install wasm-bindgen-cli --version "$WBG_VERSION" --force
fi
if ! command -v wasm-pack >/dev/null 2>&1; then
  echo "==> installing wasm-pack (about 3 minutes, once)"
  cargo install wasm-pack --locked
fi
# wasm-opt from npm's binaryen (Debian's v108 breaks the output): shrinks the .wasm.
BINARYEN_VERSION=132.0.0
if [ "$(target/ts-tools/node_modules/.bin/wasm-opt --version 2>/dev/null | awk '{print $3}')" != "${BINARYEN_VERSION%%.*}" ]; then
  echo "==> installing binaryen $BINARYEN_VERSION from npm (wasm-opt)"
  npm install --silent --no-audit --no-fund --prefix target/ts-tools "binaryen@$BINARYEN_VERSION" || echo "(binaryen not installed: the .wasm stays unoptimised)"
fi

# wasm-pack quietly, its output shown only when it fails: wasm_pack_build TARGET DIR.
wasm_pack_build() {
  wasm-pack build --release --target "$1" --out-dir "$2" --out-name smcts_dogfight >/dev/null 2>&1 \
    || wasm-pack build --release --target "$1" --out-dir "$2" --out-name smcts_dogfight
  if [ "$1" = nodejs ]; then snippets_to_commonjs "$2"; fi
}

# The nodejs build require()s the bindings' JS snippets (the DogfightError class), which
# wasm-bindgen writes as ES modules: turn each `export class X` into CommonJS there.
snippets_to_commonjs() {
  local f
  for f in $(find "$1/snippets" -name '*.js' 2>/dev/null); do
    local names
    names=$(sed -n 's/^export class \([A-Za-z_][A-Za-z0-9_]*\).*/\1/p' "$f" | paste -sd, -)
    [ -n "$names" ] || continue
    sed -i 's/^export class /class /' "$f"
    printf '\nmodule.exports = { %s };\n' "$names" >> "$f"
  done
}

# wasm-opt -O3 on a .wasm in place, when binaryen from npm is installed.
optimize_wasm() {
  local opt=target/ts-tools/node_modules/.bin/wasm-opt
  if [ -x "$opt" ]; then
    "$opt" -O3 --enable-bulk-memory --enable-nontrapping-float-to-int --enable-sign-ext \
      --enable-mutable-globals "$1" -o "$1"
  fi
}

# True when a source of the crate is newer than $1 (or $1 is absent).
stale() {
  [ ! -f "$1" ] || [ -n "$(find src Cargo.toml Cargo.lock -newer "$1" -print -quit)" ]
}

# Builds the Node package into target/pkg-node when a source is newer than it.
build_node_pkg() {
  local out=target/pkg-node/smcts_dogfight_bg.wasm
  if stale "$out"; then
    echo "==> building the wasm package for Node into target/pkg-node"
    wasm_pack_build nodejs target/pkg-node
    optimize_wasm "$out"
    rm -f target/pkg-node/.gitignore target/pkg-node/package.json target/pkg-node/README.md
  fi
}

# Builds the web package into www/pkg when a source is newer than it (or it is absent).
build_www_pkg() {
  local out=www/pkg/smcts_dogfight_bg.wasm
  if stale "$out"; then
    echo "==> building the wasm package into www/pkg"
    wasm_pack_build web www/pkg
    optimize_wasm "$out"
    rm -f www/pkg/.gitignore www/pkg/package.json www/pkg/README.md
  fi
}
