#!/usr/bin/env bash
# Refresh the vendored three.js UMD build from npm: bash scripts/vendor_three.sh 0.149.0
set -euo pipefail
cd "$(dirname "$0")/.."
version=${1:-0.149.0}
tmp=$(mktemp -d)
(cd "$tmp" && npm pack "three@$version" >/dev/null && tar xzf "three-$version.tgz")
cp "$tmp/package/build/three.min.js" src/emot/export/vendor/three.min.js
cp "$tmp/package/LICENSE" src/emot/export/vendor/three.LICENSE
rm -rf "$tmp"
echo "vendored three@$version"
