#!/usr/bin/env bash
# Command 1 of the README: set up, then run the main job: the Jumper evolved with the EMOT
# paper's parameters into runs/jumper-seed8 (extra arguments go to emot evolve, and win:
# --seed 1 evolves seed 1). Seed 8 is one of the 5 of seeds 1-10 whose motion is
# animator-grade at these parameters (experiments/quality/RESULTS.md); for another seed
# --attempts 5 runs new seeds (S+1000, ...) until one is (10 of seeds 1-10 within 5).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
.venv/bin/emot evolve jumper --seed 8 --attempts 5 "$@"
