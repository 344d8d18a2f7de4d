#!/usr/bin/env bash
# The main job: sets everything up (scripts/setup.sh), flies the paper's validation cycle with
# and without the Table 5 current, and draws the paper's Figures 4 and 5 with a summary table,
# all into out/ (no tracked file changes; scripts/refresh-docs.sh copies them into docs/).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$root"
bash scripts/setup.sh
mkdir -p out
model=models/slocum_paper/slocum_paper.xml
build/bin/glider-run "$model" --schedule missions/paper_cycle.csv --heading 0 \
  --out out/paper_cycle.csv --quiet
build/bin/glider-run "$model" --schedule missions/paper_cycle_current.csv --heading 0 \
  --out out/paper_cycle_current.csv --quiet
.venv/bin/python scripts/paper_figures.py out/paper_cycle.csv out/paper_cycle_current.csv \
  --out out
