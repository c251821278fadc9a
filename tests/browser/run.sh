#!/usr/bin/env bash
# ctest entry of the browser tests: runs map_page.test.mjs when node, Debian's chromium and
# tests/browser/node_modules (npm ci, done by tools/install-deps.sh) are present; otherwise
# reports the test as skipped (exit 77) and says what is missing.
#   run.sh DRFT_BINARY SOURCE_DIR OUT_DIR
set -uo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
chromium="${DRFT_CHROMIUM:-/usr/bin/chromium}"
missing=()
command -v node >/dev/null 2>&1 || missing+=("node")
[ -x "$chromium" ] || missing+=("$chromium (apt install chromium)")
[ -d "$here/node_modules/puppeteer-core" ] || missing+=("$here/node_modules (npm ci in tests/browser)")
if [ ${#missing[@]} -gt 0 ]; then
  echo "browser tests skipped: missing ${missing[*]}; tools/install-deps.sh installs them"
  exit 77
fi
exec node "$here/map_page.test.mjs" "$@"
