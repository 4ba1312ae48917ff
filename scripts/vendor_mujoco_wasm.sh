#!/usr/bin/env bash
# Refresh the vendored MuJoCo WebAssembly build from npm: bash scripts/vendor_mujoco_wasm.sh 3.14.0
# `emot play` inlines mujoco.js (the ES module loader) and mujoco.wasm (gzip, base64) into
# play.html, which decompresses it in the page: it runs offline from file://.
set -euo pipefail
cd "$(dirname "$0")/.."
version=${1:-3.14.0}
tmp=$(mktemp -d)
(cd "$tmp" && npm pack "@mujoco/mujoco@$version" >/dev/null 2>&1 && tar xzf mujoco-mujoco-"$version".tgz)
out=src/emot/export/vendor
sed 's/^export default loadMujoco;$//' "$tmp/package/mujoco.js" > "$out/mujoco-wasm.js"
gzip -9 -n -c "$tmp/package/mujoco.wasm" > "$out/mujoco-wasm.wasm.gz"
echo "$version" > "$out/mujoco-wasm.version"
# the npm package ships no LICENSE file; MuJoCo's (Apache-2.0) comes with its Python wheel
cp .venv/lib/python3.*/site-packages/mujoco-*.dist-info/licenses/LICENSE "$out/mujoco-wasm.LICENSE"
rm -rf "$tmp"
echo "vendored @mujoco/mujoco@$version"
