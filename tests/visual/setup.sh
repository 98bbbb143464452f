#!/usr/bin/env bash
# Installs the pinned npm packages of the visual checks (gltf-validator, three,
# playwright-core) into CACHE_DIR/node_modules, outside the source tree.
#
#   tests/visual/setup.sh CACHE_DIR
#
# The versions come from package-lock.json beside this script (npm ci), so every
# machine gets the same bytes. A stamp holding the lock file's hash makes a second
# run a no-op; a changed lock file reinstalls. No browser is ever downloaded: the
# checks use Debian's /usr/bin/chromium, and install scripts are not run.
set -euo pipefail

if [[ $# -ne 1 || -z "$1" ]]; then
  echo "usage: $0 CACHE_DIR" >&2
  exit 2
fi

here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
cache="$1"
mkdir -p "$cache"
cache="$(cd "$cache" && pwd)"

case "$cache/" in
  "$here"/*) echo "setup.sh: CACHE_DIR must not be inside $here" >&2; exit 2 ;;
esac

for tool in node npm sha256sum; do
  command -v "$tool" >/dev/null || { echo "setup.sh: '$tool' not found on PATH" >&2; exit 1; }
done

lock_hash="$(cat "$here/package.json" "$here/package-lock.json" | sha256sum | cut -d' ' -f1)"
stamp="$cache/node_modules/.odyn-visual-stamp"

installed() {
  [[ -f "$stamp" && "$(cat "$stamp")" == "$lock_hash" ]] || return 1
  local pkg
  for pkg in gltf-validator three playwright-core; do
    [[ -f "$cache/node_modules/$pkg/package.json" ]] || return 1
  done
}

if installed; then
  echo "setup.sh: visual-check packages already installed in $cache/node_modules (lock $lock_hash)"
  exit 0
fi

echo "setup.sh: installing the pinned packages of $here/package-lock.json into $cache/node_modules"
cp "$here/package.json" "$here/package-lock.json" "$cache/"
rm -f "$stamp"
# --ignore-scripts and PLAYWRIGHT_SKIP_BROWSER_DOWNLOAD: never fetch a browser build.
(cd "$cache" && PLAYWRIGHT_SKIP_BROWSER_DOWNLOAD=1 npm ci --ignore-scripts --no-audit --no-fund)

if ! installed_pkgs=$(cd "$cache" && node -e '
  for (const p of ["gltf-validator", "three", "playwright-core"])
    console.log(p + "@" + require("./node_modules/" + p + "/package.json").version);'); then
  echo "setup.sh: the installed packages cannot be read" >&2
  exit 1
fi
echo "$installed_pkgs" | sed 's/^/setup.sh: installed /'
echo "$lock_hash" > "$stamp"
installed || { echo "setup.sh: install check failed after npm ci" >&2; exit 1; }
echo "setup.sh: done"
