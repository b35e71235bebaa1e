#!/usr/bin/env bash
# Rebuilds the shipped default model from scratch (run from the repository root):
#   bash models/default/build.sh
# Stage I data: the expert on the `train` suite only (never town_all / smoke routes).
# Stage I: three training seeds with command dropout p=0.3. Stage II: centroid tables.
# Then the open-loop table and the latent-geometry plot for the model card.
set -euo pipefail
DATA=${DATA:-data/train}
EPOCHS=${EPOCHS:-6}
python -m lcs_sumo.collect --routes train --out "$DATA" --workers 2 --no-progress
for s in 0 1 2; do
  python -m lcs_sumo.train --data "$DATA" --out "models/default/seed$s/model.pt" \
    --p-drop 0.3 --seed "$s" --epochs "$EPOCHS" --threads 1 --quiet &
done
wait
for s in 0 1 2; do
  python -m lcs_sumo.centroids --ckpt "models/default/seed$s/model.pt" --data "$DATA" \
    --out "models/default/seed$s/centroids.pt"
done
python -m lcs_sumo.openloop --data "$DATA" --out reports/openloop
python -m lcs_sumo.latents --ckpt models/default/seed0/model.pt --data "$DATA" \
  --out reports/latents/latents_seed0.png
