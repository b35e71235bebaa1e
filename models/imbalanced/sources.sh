#!/usr/bin/env bash
# The gap sources tried beside the shipped adapter (models/imbalanced/MODEL_CARD.md, "every
# source tried"), from the repository root: bash models/imbalanced/sources.sh
# Each is the default seed 0 fine-tuned on the rho 0.95 data (4 epochs, lr 3e-4, p_drop 0.3:
# the "fine-tuned on it" row) with the navigation commands a real navigation system gives:
# - noisy: a share RATE of the decision events carry another legal command (gap noise);
# - late: junction commands only ANNOUNCE m before the junction (gap late); the model then
#   reads the late input when it drives too.
# Then the unsteered policy on town_conflict, seed 0. Every step resumes. Needs data/rho0.95
# (models/imbalanced/build.sh). RATES and ANNOUNCES pick the settings; RUNS the run folders.
set -euo pipefail
DATA=${DATA:-data}
RATES=${RATES:-0.1 0.2}
ANNOUNCES=${ANNOUNCES:-10}
RUNS=${RUNS:-reports/runs}
SET="$DATA/rho0.95"
fit() {  # fit DATASET OUTDIR RUNNAME
  python -m lcs_sumo.train --data "$1" --epochs 4 --threads "${THREADS:-1}" --resume --quiet \
    --init models/default/seed0/model.pt --out "$2/model.pt" --seed 0 --p-drop 0.3 --lr 3e-4
  [ -f "$2/centroids.pt" ] || python -m lcs_sumo.centroids --ckpt "$2/model.pt" --data "$1" \
    --out "$2/centroids.pt"
  python -m lcs_sumo.run --no-media --no-progress --resume --seeds 0 --routes town_conflict \
    --policy "default:$2/model.pt" --steering none --out "$RUNS/gap_source_$3"
}
for q in $RATES; do
  [ -f "$DATA/noise$q/manifest.json" ] || python -m lcs_sumo.gap noise --data "$SET" \
    --rate "$q" --out "$DATA/noise$q" --seed 0
  fit "$DATA/noise$q" "$DATA/noiseft/q$q/seed0" "noise$q"
done
for a in $ANNOUNCES; do
  [ -f "$DATA/late$a/manifest.json" ] || python -m lcs_sumo.gap late --data "$SET" \
    --announce "$a" --out "$DATA/late$a"
  fit "$DATA/late$a" "$DATA/lateft/L$a/seed0" "late$a"
done
