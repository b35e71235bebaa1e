#!/usr/bin/env bash
# Rebuilds the shipped default model (lcs_sumo/policy/models/nav_model.py) from scratch into
# models/default/seed{0,1,2} (run from the repository root):
#   bash models/default/build.sh
# Every step resumes where it stopped (collections skip finished routes, training continues
# from CKPT.state.pt), so the script can be rerun after an interruption, across sessions.
#
# Data: the expert on the `train` suite only (720 routes on the six training towns, never
# town_all / smoke routes or the held-out town), 2 Hz, perturbations up to a full lane,
# inside junctions too. Round 0: one model on the expert data. DAgger round 1: the round-0
# policy drives (the expert steers a decision with chance beta = 0.5) every 2nd training
# route and the expert labels every visited state. The shipped models were trained on the
# first DAGGER1_ROUTES = 121 of those 360 routes (the part collected in the time there was;
# raise it, then add a second round, to continue the recipe).
# Training: the navigation model, command dropout 0.3, best validation epoch kept, three
# seeds on expert + DAgger data, 12 epochs each (the seeds shipped on 2026-12-16 had 5, in
# DATA/ship; another schedule is a new run: --resume cannot extend a finished one, so give
# it its own SHIP folder).
# Navigation input v2 (2026-12-19): those seeds read the first navigation input, which held a
# roundabout's distance at 0 m all round the ring. A second expert collection (starts at the
# route base, at stop lines and on rings; lane-change windows at every step; perturbation seed
# 1) records the current input, and each seed is fine-tuned on it from its 12-epoch weights
# (NAV2_EPOCHS, a fresh optimiser at --lr 3e-4); a second DAgger round, driven by the
# fine-tuned seed 0, and DAGGER2_EPOCHS more on both sets (--lr 2e-4) give the round-2 seeds.
# DAgger round 3: each round-2 seed drives its own third of the training routes (the expert
# steers a decision with chance 0.2), and DAGGER3_EPOCHS more on all five sets (--lr 1.5e-4)
# give the round-3 seeds, which read "command+distance/v2"; two plateau stages then train on
# until the validation loss stops improving, and each seed ships its best-val checkpoint.
# Centroid tables, the open-loop table and the latent figure from that collection (the first
# sets' distances mean something else on the ring).
# The shipped data/expert was collected before lane-change windows were sampled at every step
# (its manifest has no lane_change_every: windows at the base 2 Hz, 182 + 139 lane-change
# samples); a rebuild from scratch samples them at every step, so its data set differs. A
# finished collection or training is left as it is on a rerun (collect says what differs).
set -euo pipefail
DATA=${DATA:-data}
ROUND_EPOCHS=${ROUND_EPOCHS:-8}
SEED_EPOCHS=${SEED_EPOCHS:-12}
# where the seeds train (another schedule needs its own folder, e.g. SEED_EPOCHS=5 SHIP=ship)
SHIP=${SHIP:-long12}
DAGGER1_ROUTES=${DAGGER1_ROUTES:-121}
NAV2_EPOCHS=${NAV2_EPOCHS:-4}
DAGGER2_EPOCHS=${DAGGER2_EPOCHS:-3}
DAGGER3_EPOCHS=${DAGGER3_EPOCHS:-3}
PLATEAU_EPOCHS=${PLATEAU_EPOCHS:-2}
OUT=${OUT:-models/default}
COLLECT="python -m lcs_sumo.collect --routes train --every 10 --workers 2 --no-progress"
TRAIN="python -m lcs_sumo.train --p-drop 0.3 --resume --quiet"

$COLLECT --out "$DATA/expert"
$TRAIN --data "$DATA/expert" --out "$DATA/round0/model.pt" --seed 0 --patience 3 --threads 2 \
  --epochs "$ROUND_EPOCHS"
$COLLECT --out "$DATA/dagger1" --dagger "$DATA/round0/model.pt" --beta 0.5 --route-stride 2 \
  --limit "$DAGGER1_ROUTES"
# one seed after another, two threads each (on the 2-core machine three one-thread trainings
# side by side were slower in all), SEED_EPOCHS each
for s in 0 1 2; do
  $TRAIN --data "$DATA/expert" "$DATA/dagger1" --out "$DATA/$SHIP/seed$s/model.pt" --seed "$s" \
    --patience 3 --threads 2 --epochs "$SEED_EPOCHS"
done
$COLLECT --out "$DATA/nav2_mixed" --starts mixed --seed 1
for s in 0 1 2; do
  $TRAIN --data "$DATA/nav2_mixed" --init "$DATA/$SHIP/seed$s/model.pt" \
    --out "$DATA/nav2_tune/seed$s/model.pt" --seed "$s" --epochs "$NAV2_EPOCHS" --lr 3e-4 \
    --threads 2
done
# DAgger round 2: the fine-tuned seed 0 drives every 2nd training route (the expert steers a
# decision with chance 0.3) and the expert labels every visited state; each seed then trains
# DAGGER2_EPOCHS more on both sets
$COLLECT --out "$DATA/nav2_dagger" --dagger "$DATA/nav2_tune/seed0/model.pt" --beta 0.3 \
  --route-stride 2 --seed 2
for s in 0 1 2; do
  $TRAIN --data "$DATA/nav2_mixed" "$DATA/nav2_dagger" --init "$DATA/nav2_tune/seed$s/model.pt" \
    --out "$DATA/nav2_tune2/seed$s/model.pt" --seed "$s" --epochs "$DAGGER2_EPOCHS" --lr 2e-4 \
    --threads 2
done
# DAgger round 3: round-2 seed S drives every 3rd training route from route S (disjoint
# thirds); each seed then trains DAGGER3_EPOCHS more on all five sets
for s in 0 1 2; do
  $COLLECT --out "$DATA/dagger3_s$s" --dagger "$DATA/nav2_tune2/seed$s/model.pt" --beta 0.2 \
    --route-stride 3 --route-offset "$s" --seed $((3 + s))
done
for s in 0 1 2; do
  $TRAIN --data "$DATA/nav2_mixed" "$DATA/nav2_dagger" "$DATA"/dagger3_s{0,1,2} \
    --init "$DATA/nav2_tune2/seed$s/model.pt" --out "$DATA/nav2_tune3/seed$s/model.pt" \
    --seed "$s" --epochs "$DAGGER3_EPOCHS" --lr 1.5e-4 --threads 2
done
# Train on until the validation loss stops improving (same five sets and per-seed split, so
# the stages' val losses compare): PLATEAU_EPOCHS more at --lr 1e-4 from round 3 (nav2_tune4),
# then, from the lower-val checkpoint of the two, a stage at --lr 5e-5 that stops as soon as
# an epoch does not lower the val loss (its start's included) by 0.5% (nav2_tune5). Each seed
# ships its lowest-val checkpoint of the three stages.
best_of() {  # SEED STAGE...: the lowest-val checkpoint of those stages for that seed
  python - "$DATA" "$@" <<'PY'
import json, sys
data, seed, stages = sys.argv[1], sys.argv[2], sys.argv[3:]
paths = [f"{data}/{st}/seed{seed}/model.pt" for st in stages]
val = [min(h["val_loss"] for h in json.load(open(p + ".summary.json"))["history"]) for p in paths]
print(paths[val.index(min(val))])
PY
}
for s in 0 1 2; do
  $TRAIN --data "$DATA/nav2_mixed" "$DATA/nav2_dagger" "$DATA"/dagger3_s{0,1,2} \
    --init "$DATA/nav2_tune3/seed$s/model.pt" --out "$DATA/nav2_tune4/seed$s/model.pt" \
    --seed "$s" --epochs "$PLATEAU_EPOCHS" --lr 1e-4 --threads 2
  $TRAIN --data "$DATA/nav2_mixed" "$DATA/nav2_dagger" "$DATA"/dagger3_s{0,1,2} \
    --init "$(best_of "$s" nav2_tune3 nav2_tune4)" --out "$DATA/nav2_tune5/seed$s/model.pt" \
    --seed "$s" --epochs 4 --lr 5e-5 --patience 1 --min-delta 0.005 --threads 2
done
for s in 0 1 2; do
  mkdir -p "$OUT/seed$s"
  BEST=$(best_of "$s" nav2_tune3 nav2_tune4 nav2_tune5)
  cp "$BEST" "$BEST.summary.json" "$OUT/seed$s/"
  python -m lcs_sumo.centroids --ckpt "$OUT/seed$s/model.pt" --data "$DATA/nav2_mixed" \
    --out "$OUT/seed$s/centroids.pt"
done
python -m lcs_sumo.openloop --data "$DATA/nav2_mixed" --ckpt "$OUT"/seed{0,1,2}/model.pt \
  --max-samples 3000 --threads 1 --out reports/openloop
python -m lcs_sumo.latents --ckpt "$OUT/seed0/model.pt" --data "$DATA/nav2_mixed" \
  --out reports/latents/latents_seed0.png
