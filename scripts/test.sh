#!/usr/bin/env bash
# Command 2 of the README: set up everything the tests need, lint, and run the whole suite.
# Installs (when missing) Debian's chromium for the report's browser test and the Khronos
# glTF validator (npm, tests/js) for the glb test.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
if ! command -v chromium >/dev/null 2>&1; then
  SUDO=""; [ "$(id -u)" -eq 0 ] || SUDO="sudo"
  $SUDO apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq chromium >/dev/null
fi
if [ ! -d tests/js/node_modules/gltf-validator ]; then
  (cd tests/js && npm ci --no-audit --no-fund --loglevel=error)
fi
.venv/bin/ruff check src tests benchmarks examples experiments
.venv/bin/python -m pytest "$@"
