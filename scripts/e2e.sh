#!/usr/bin/env bash
# The browser playground's end-to-end tests against www/ served on 127.0.0.1: headless
# Debian chromium driven by playwright-core, then the same files in Debian's Firefox ESR
# driven by puppeteer-core over WebDriver BiDi (tests/e2e/firefox.mjs). Installs what it
# needs only when it is missing (chromium and firefox-esr from Debian, playwright-core,
# puppeteer-core and axe-core at pinned versions), rebuilds the wasm web package when
# its sources are newer, builds the native CLI (the studies are compared with it), then
# runs tests/e2e/ in both browsers at the same time, each under one time bound.
#
#   bash scripts/e2e.sh                      # every e2e test, in Chromium and in Firefox ESR
#   bash scripts/e2e.sh tests/e2e/serve.test.mjs   # some files only
#   E2E_BROWSERS=firefox bash scripts/e2e.sh ...   # one browser only
#   E2E_PARALLEL=0 bash scripts/e2e.sh             # the browsers one after the other
#   E2E_JOBS=2 bash scripts/e2e.sh                 # two files at a time in each browser
#
# Exit code: non-zero when anything fails (124 when the time bound ran out).
set -euo pipefail
cd "$(dirname "$0")/.."

# playwright-core 1.66.0 drives Debian 12's chromium (tried with 148 and 156) over CDP and
# needs Node >= 20. Only the driver is installed: it downloads no browser by itself, and
# the harness always launches /usr/bin/chromium.
PLAYWRIGHT_VERSION=1.66.0
# axe-core checks the pages' accessibility (tests/e2e/look.test.mjs injects axe.min.js).
AXE_VERSION=4.14.1
# puppeteer-core drives Debian's firefox-esr over WebDriver BiDi (tests/e2e/firefox.mjs);
# 24.x is the last line that runs on Node 20, and later 24.x releases set the screen
# orientation with a BiDi command Firefox 140 ESR lacks. It downloads no browser by itself.
PUPPETEER_VERSION=24.20.0
TOOLS=target/e2e-tools
TIME_BOUND=${E2E_TIME_BOUND:-1800}

step() { printf '\n==> %s\n' "$*"; }

node_major=$(node -p 'process.versions.node.split(".")[0]' 2>/dev/null || echo 0)
if [ "$node_major" -lt 20 ]; then
  echo "e2e: Node >= 20 is needed (found $(node --version 2>/dev/null || echo none))" >&2
  exit 1
fi

if [ ! -x /usr/bin/chromium ]; then
  step "installing Debian's chromium"
  apt-get update -qq
  DEBIAN_FRONTEND=noninteractive apt-get install -y -qq chromium
fi
if [ ! -x /usr/bin/firefox-esr ]; then
  step "installing Debian's firefox-esr"
  apt-get update -qq
  DEBIAN_FRONTEND=noninteractive apt-get install -y -qq firefox-esr
fi
echo "firefox: $(/usr/bin/firefox-esr --version 2>/dev/null | head -1)"
# The Debian wrapper script prints a harmless shell warning on some machines; keep the version line.
echo "chromium: $(/usr/bin/chromium --version 2>/dev/null | grep -i chromium | head -1)"

installed() { node -p "require('./$TOOLS/node_modules/$1/package.json').version" 2>/dev/null || true; }
# All in one npm command: installing one alone would prune the others from $TOOLS.
if [ "$(installed playwright-core)" != "$PLAYWRIGHT_VERSION" ] || [ "$(installed axe-core)" != "$AXE_VERSION" ] \
  || [ "$(installed puppeteer-core)" != "$PUPPETEER_VERSION" ]; then
  step "installing playwright-core $PLAYWRIGHT_VERSION, puppeteer-core $PUPPETEER_VERSION and axe-core $AXE_VERSION into $TOOLS"
  PLAYWRIGHT_SKIP_BROWSER_DOWNLOAD=1 PUPPETEER_SKIP_DOWNLOAD=1 npm install --silent --no-audit --no-fund --prefix "$TOOLS" \
    "playwright-core@$PLAYWRIGHT_VERSION" "puppeteer-core@$PUPPETEER_VERSION" "axe-core@$AXE_VERSION"
fi
echo "playwright-core: $PLAYWRIGHT_VERSION, puppeteer-core: $PUPPETEER_VERSION, axe-core: $AXE_VERSION"

# The wasm web package in www/pkg (tools.sh installs wasm-pack and wasm-bindgen when
# missing and rebuilds only when a source is newer).
source scripts/tools.sh
build_www_pkg

step "building the native CLI (for the native comparison)"
cargo build --release --bin dogfight

mkdir -p tests/artifacts
if [ "$#" -eq 0 ]; then set -- tests/e2e/; fi
# The same files in each browser (E2E_BROWSERS="chromium" for one), the two browsers at
# the same time (E2E_PARALLEL=0: one after the other), each under the bound; each
# browser's suite runs to its end even when the other's failed, and the script fails
# when either did. Measured on this 2-core machine under the same outside load: the two
# together took 1,180-1,190 s, against 760 s for Chromium alone and more than 900 s for
# Firefox alone. Each line of a browser's output is prefixed with its name when they
# run together. Within a browser the files run one at a time (E2E_JOBS files at a
# time, default 1), each with its own server on a free port and its own browser.
BROWSERS=${E2E_BROWSERS:-chromium firefox}
JOBS=${E2E_JOBS:-1}
run_browser() {
  local browser=$1
  shift
  step "end-to-end tests in $browser (bound: ${TIME_BOUND} s, $JOBS file(s) at a time): $*"
  # --kill-after: a test process that ignores SIGTERM (or a stuck browser) still ends.
  E2E_BROWSER=$browser timeout --kill-after=20 "$TIME_BOUND" node --test --test-concurrency="$JOBS" "$@"
}
status=0
if [ "${E2E_PARALLEL:-1}" = 1 ] && [ "$(echo "$BROWSERS" | wc -w)" -gt 1 ]; then
  pids=()
  for browser in $BROWSERS; do
    # Line-buffered and prefixed; the exit code of the node run is kept in a file
    # (a pipeline's status would be sed's).
    ( set +e; run_browser "$browser" "$@" 2>&1; echo $? > "tests/artifacts/e2e-$browser.rc" ) \
      | sed -u "s/^/[$browser] /" &
    pids+=($!)
  done
  for pid in "${pids[@]}"; do wait "$pid"; done
else
  for browser in $BROWSERS; do
    set +e
    run_browser "$browser" "$@"
    echo $? > "tests/artifacts/e2e-$browser.rc"
    set -e
  done
fi
for browser in $BROWSERS; do
  rc=$(cat "tests/artifacts/e2e-$browser.rc" 2>/dev/null || echo 1)
  rm -f "tests/artifacts/e2e-$browser.rc"
  echo "==> end-to-end tests in $browser: $([ "$rc" = 0 ] && echo passed || echo "FAILED (exit $rc)")"
  [ "$rc" = 0 ] || status=$rc
done
exit "$status"
