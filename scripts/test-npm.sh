#!/usr/bin/env bash
# The npm package end to end: build, npm pack, install the tarball into a fresh
# project, run an engagement from Node ESM, type-check a TypeScript file against the
# installed types.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/build-npm.sh
rm -rf target/npm && mkdir -p target/npm/consumer
(cd pkg && npm pack --silent --pack-destination ../target/npm >/dev/null)
TARBALL=$(ls "$PWD"/target/npm/smcts-dogfight-*.tgz)
cd target/npm/consumer
echo '{ "name": "consumer", "private": true, "type": "module" }' > package.json
npm install --silent --no-audit --no-fund "$TARBALL" typescript@5.9.3
cp ../../../tests/npm/consumer.mjs ../../../tests/npm/consumer.ts ../../../tests/npm/consumer-widget.ts .
node consumer.mjs
npx tsc --strict --noEmit --module nodenext --moduleResolution nodenext --target es2022 --lib esnext consumer.ts
npx tsc --strict --noEmit --module nodenext --moduleResolution nodenext --target es2022 --lib esnext,dom consumer-widget.ts
echo "npm package: $(basename "$TARBALL"), $(stat -c %s "$TARBALL") bytes packed"
