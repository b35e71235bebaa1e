#!/usr/bin/env bash
# Rebuilds the shipped `imbalanced` policy into models/imbalanced/seed{0,1,2} (run from the
# repository root): bash models/imbalanced/build.sh
# Needs the expert collection the default model's last stages read (data/nav2_mixed, made by
# models/default/build.sh; it records route_s, the route position of every sample).
# 1. Log-like data: each approach's dominant manoeuvre keeps share RHO of the decision events
#    (python -m lcs_sumo.gap imbalance; the minority events' samples are dropped, the rest of
#    the routes kept), from the same towns and routes.
# 2. Each shipped default seed is trained on it with the NAV2 fine-tuning stage of
#    models/default/build.sh (4 epochs, a fresh AdamW at lr 3e-4, command dropout 0.3, its own
#    seed, best validation epoch kept): the driving the default learnt from its DAgger rounds
#    stays, the command-to-manoeuvre mapping is retrained on data where the visual prior
#    explains most of the manoeuvres.
# 3. The centroid table from the same data (its training split).
# Every step resumes (train --resume; a finished data set or table is kept).
set -euo pipefail
DATA=${DATA:-data}
RHO=${RHO:-0.95}
OUT=${OUT:-models/imbalanced}
SET="$DATA/rho$RHO"
[ -f "$SET/manifest.json" ] || python -m lcs_sumo.gap imbalance --data "$DATA/nav2_mixed" \
  --rho "$RHO" --out "$SET" --seed 0
for s in 0 1 2; do
  python -m lcs_sumo.train --data "$SET" --init "models/default/seed$s/model.pt" \
    --out "$DATA/gapft/rho$RHO/seed$s/model.pt" --seed "$s" --epochs 4 --lr 3e-4 \
    --p-drop 0.3 --threads 2 --resume --quiet
  mkdir -p "$OUT/seed$s"
  cp "$DATA/gapft/rho$RHO/seed$s/model.pt" "$DATA/gapft/rho$RHO/seed$s/model.pt.summary.json" \
    "$OUT/seed$s/"
  [ -f "$OUT/seed$s/centroids.pt" ] || python -m lcs_sumo.centroids \
    --ckpt "$OUT/seed$s/model.pt" --data "$SET" --out "$OUT/seed$s/centroids.pt"
done
