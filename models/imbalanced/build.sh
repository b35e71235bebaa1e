#!/usr/bin/env bash
# Rebuilds the shipped `imbalanced` policy into models/imbalanced/seed$S (run from the
# repository root): bash models/imbalanced/build.sh   (SEEDS="0 1 2" for all three)
# Needs data/nav2_mixed, the expert collection of models/default/build.sh (it records
# route_s, the route position of each sample). Every step resumes (train --resume; a
# finished data set or table is kept). Recipe (models/imbalanced/MODEL_CARD.md):
# 1. Log-like data: each approach's dominant manoeuvre keeps share RHO of its decision
#    events (the minority events' samples are dropped; same towns and routes).
# 2. A frozen unconditional backbone: the shipped default seed trained 4 epochs on that data
#    with the command always dropped (--p-drop 1, lr 3e-4): F(I, null), the visual prior.
# 3. A small conditional adapter on it, as LoRA on a VLM: only the navigation token's
#    embeddings and the attention input projections of the two transformer blocks train
#    (--trainable), 4 epochs at p_drop 0.3, lr 1e-3; the BEV encoder, the MLPs and the
#    heads stay the backbone's.
# 4. The centroid table from the same data (its training split).
# DROPOUT="0.1 0.5 0.7" also trains seed 0's adapter at those p_drop (the dropout figure of
# reports/gap; not shipped) into $DATA/adapter/rho$RHO/seed0/attnx_p$P with its centroids.
set -euo pipefail
DATA=${DATA:-data}
RHO=${RHO:-0.95}
SEEDS=${SEEDS:-0}
DROPOUT=${DROPOUT:-}
OUT=${OUT:-models/imbalanced}
ADAPTER='^(cmd_emb|dist_proj)\.|^blocks\.[01]\.(qkv|q|kv)\.'
SET="$DATA/rho$RHO"
[ -f "$SET/manifest.json" ] || python -m lcs_sumo.gap imbalance --data "$DATA/nav2_mixed" \
  --rho "$RHO" --out "$SET" --seed 0
TRAIN="python -m lcs_sumo.train --data $SET --epochs 4 --threads ${THREADS:-2} --resume --quiet"
for s in $SEEDS; do
  W="$DATA/adapter/rho$RHO/seed$s"
  $TRAIN --init "models/default/seed$s/model.pt" --out "$W/backbone/model.pt" --seed "$s" \
    --p-drop 1 --lr 3e-4
  $TRAIN --init "$W/backbone/model.pt" --out "$W/attnx/model.pt" --seed "$s" --p-drop 0.3 \
    --lr 1e-3 --trainable "$ADAPTER"
  mkdir -p "$OUT/seed$s"
  cp "$W/attnx/model.pt" "$W/attnx/model.pt.summary.json" "$OUT/seed$s/"
  [ -f "$OUT/seed$s/centroids.pt" ] || python -m lcs_sumo.centroids \
    --ckpt "$OUT/seed$s/model.pt" --data "$SET" --out "$OUT/seed$s/centroids.pt"
done
for p in $DROPOUT; do
  W="$DATA/adapter/rho$RHO/seed0"
  $TRAIN --init "$W/backbone/model.pt" --out "$W/attnx_p$p/model.pt" --seed 0 --p-drop "$p" \
    --lr 1e-3 --trainable "$ADAPTER"
  [ -f "$W/attnx_p$p/centroids.pt" ] || python -m lcs_sumo.centroids \
    --ckpt "$W/attnx_p$p/model.pt" --data "$SET" --out "$W/attnx_p$p/centroids.pt"
done
