#!/usr/bin/env bash
# Builds the navigation model (lcs_sumo/policy/nav_model.py) from scratch, into
# models/default/seed{0,1,2} (run from the repository root):
#   bash models/nav/build.sh
# Every step resumes where it stopped (collections skip finished routes, training continues
# from CKPT.state.pt), so the script can be rerun after an interruption, across sessions.
# Data: the expert on the `train` suite only (720 routes, never town_all / smoke), 2 Hz,
# perturbations up to a full lane, inside junctions too; then DAgger rounds in which the
# latest policy drives (mixed with the expert, beta) and the expert labels every state.
# Training: the navigation model (policy/nav_model.py), command dropout 0.3, best
# validation epoch kept; three seeds on all the data. Then the centroid tables, the
# open-loop table and the latent-geometry plot for the model card.
set -euo pipefail
DATA=${DATA:-data}
EPOCHS=${EPOCHS:-30}
ROUND_EPOCHS=${ROUND_EPOCHS:-8}
COLLECT="python -m lcs_sumo.collect --routes train --every 10 --workers 2 --no-progress"
TRAIN="python -m lcs_sumo.train --p-drop 0.3 --patience 4 --quiet --resume"

$COLLECT --out "$DATA/expert"
$TRAIN --data "$DATA/expert" --out "$DATA/round0/model.pt" --seed 0 --epochs "$ROUND_EPOCHS" --threads 2
$COLLECT --out "$DATA/dagger1" --dagger "$DATA/round0/model.pt" --beta 0.5 --route-stride 2
$TRAIN --data "$DATA/expert" "$DATA/dagger1" --out "$DATA/round1/model.pt" --seed 0 \
  --epochs "$ROUND_EPOCHS" --threads 2
$COLLECT --out "$DATA/dagger2" --dagger "$DATA/round1/model.pt" --beta 0.25 --route-stride 2
ALL=("$DATA/expert" "$DATA/dagger1" "$DATA/dagger2")
for s in 0 1 2; do
  $TRAIN --data "${ALL[@]}" --out "models/default/seed$s/model.pt" --seed "$s" \
    --epochs "$EPOCHS" --threads 1 &
done
wait
for s in 0 1 2; do
  python -m lcs_sumo.centroids --ckpt "models/default/seed$s/model.pt" --data "$DATA/expert" \
    --out "models/default/seed$s/centroids.pt"
done
python -m lcs_sumo.openloop --data "$DATA/expert" --out reports/openloop
python -m lcs_sumo.latents --ckpt models/default/seed0/model.pt --data "$DATA/expert" \
  --out reports/latents/latents_seed0.png
