#!/usr/bin/env bash
# Command 1 of the README: set up, then run the main job on its defaults.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
.venv/bin/emot regress tests/data/ferreira2001-sr.csv --target y --runs 10 "$@"
