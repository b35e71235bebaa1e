#!/usr/bin/env bash
# Rebuilds reports/gap/ (the gap study) from the repository root: bash reports/gap/build.sh
# Every run resumes (--resume); SEEDS picks the training seeds (the committed study: 0, the
# one seed the imbalanced policy ships). The default model's town_all rows are the main
# job's (reports/reference/results.csv). The tables and claims alone, from the committed
# rows: python -m lcs_sumo.gap study --out reports/gap \
#   --suite town_conflict=reports/gap/town_conflict/results.csv \
#   --suite town_all=reports/gap/town_all/results.csv \
#   --flip reports/gap/flip_default.json,reports/gap/flip_imbalanced.json
set -euo pipefail
SEEDS=${SEEDS:-0}
RUNS=${RUNS:-reports/runs}
R="python -m lcs_sumo.run --no-media --no-progress --resume --seeds $SEEDS"
$R --routes town_conflict --policy imbalanced,expert --steering none,cfg_action:w=3,lcs:gamma=0.1 \
  --out "$RUNS/gap_conflict_imbalanced"
$R --routes town_all --policy imbalanced --steering none --out "$RUNS/gap_all_imbalanced"
$R --routes town_conflict --policy default --steering none,cfg_action:w=3,lcs:gamma=0.1 \
  --out "$RUNS/gap_conflict_default"
$R --routes town_conflict --policy imbalanced \
  --steering "lcs:gamma=0.1,centroids=speed,lcs_path:gamma=0.1,cfg_latent:w=3" \
  --out "$RUNS/gap_conflict_imbalanced_more"
for p in default imbalanced; do
  [ -f "reports/gap/flip_$p.json" ] || python -m lcs_sumo.gap flip --policy "$p" \
    --data data/nav2_mixed --json > "reports/gap/flip_$p.json"
done
C="$RUNS/gap_conflict_default/results.csv,$RUNS/gap_conflict_imbalanced/results.csv"
python -m lcs_sumo.gap study --out reports/gap \
  --suite "town_conflict=$C,$RUNS/gap_conflict_imbalanced_more/results.csv" \
  --suite "town_all=reports/reference/results.csv,$RUNS/gap_all_imbalanced/results.csv" \
  --flip reports/gap/flip_default.json,reports/gap/flip_imbalanced.json
