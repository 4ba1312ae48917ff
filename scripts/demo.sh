#!/usr/bin/env bash
# Command 1 of the README: set up, then run the main job on its defaults: the Jumper evolved
# with the EMOT paper's parameters into runs/jumper-seed1 (extra arguments go to emot evolve).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
.venv/bin/emot evolve jumper "$@"
