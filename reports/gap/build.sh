#!/usr/bin/env bash
# Rebuilds reports/gap/ (the gap study) from the repository root: bash reports/gap/build.sh
# Every run resumes (--resume); the defaults rebuild the committed study. SEEDS: the training
# seeds of the policies' town_conflict rows (0,1,2); MORE_SEEDS: those of the
# manoeuvre-or-speed rows (0,1,2); TUNED_SEEDS: those of the tuned strengths on town_conflict
# (0,1,2); ALL_SEEDS: those of the imbalanced policy's town_all rows (0,1,2); CONTROL_SEEDS:
# those of the two policies' town_control rows (0,1,2); WORKERS: parallel episodes (CPUs).
# The expert runs seed 0 only: its episodes do not depend on a training seed (every seed
# drives the same route seed). The dropout figure is seed 0's, as the paper's. The default
# model's town_all rows are the main job's (reports/reference/results.csv). The tables and claims alone, from the committed
# rows: python -m lcs_sumo.gap study --out reports/gap \
#   --suite town_conflict=reports/gap/town_conflict/results.csv \
#   --suite town_all=reports/gap/town_all/results.csv \
#   --suite town_control=reports/gap/town_control/results.csv \
#   --flip reports/gap/flip_default.json,reports/gap/flip_imbalanced.json \
#   $(for f in reports/gap/dropout/p*.csv; do p=${f##*/p}; echo --dropout ${p%.csv}=$f; done) \
#   --tune reports/gap/tune/results.csv --tuned town_conflict=reports/gap/tune/town_conflict.csv
# The dropout figure's policies: DROPOUT="0.1 0.5 0.7" bash models/imbalanced/build.sh
# (seed 0's adapter at those p_drop; 0.3 is the shipped one); those found are run here.
set -euo pipefail
SEEDS=${SEEDS:-0,1,2}
MORE_SEEDS=${MORE_SEEDS:-0,1,2}
TUNED_SEEDS=${TUNED_SEEDS:-0,1,2}
ALL_SEEDS=${ALL_SEEDS:-0,1,2}
CONTROL_SEEDS=${CONTROL_SEEDS:-0,1,2}
RUNS=${RUNS:-reports/runs}
RUN="python -m lcs_sumo.run --no-media --no-progress --resume${WORKERS:+ --workers $WORKERS}"
R="$RUN --seeds $SEEDS"
$RUN --seeds 0 --routes town_conflict --policy expert --steering none \
  --out "$RUNS/gap_conflict_expert"
$R --routes town_conflict --policy imbalanced --steering none,cfg_action:w=3,lcs:gamma=0.1 \
  --out "$RUNS/gap_conflict_imbalanced"
$RUN --seeds "$ALL_SEEDS" --routes town_all --policy imbalanced \
  --steering none,cfg_action:w=3,lcs:gamma=0.1 --out "$RUNS/gap_all_imbalanced"
# latent-space CFG, Table I's fourth row, for both policies (town_all: the default's is the
# main job's)
$R --routes town_conflict --policy imbalanced,default --steering cfg_latent:w=3 \
  --out "$RUNS/gap_conflict_latent"
$RUN --seeds "$ALL_SEEDS" --routes town_all --policy imbalanced --steering cfg_latent:w=3 \
  --out "$RUNS/gap_all_imbalanced_latent"
$R --routes town_conflict --policy default --steering none,cfg_action:w=3,lcs:gamma=0.1 \
  --out "$RUNS/gap_conflict_default"
$RUN --seeds "$MORE_SEEDS" --routes town_conflict --policy imbalanced \
  --steering lcs:gamma=0.1,centroids=speed,lcs_path:gamma=0.1 \
  --out "$RUNS/gap_conflict_imbalanced_more"
for p in default imbalanced; do
  [ -f "reports/gap/flip_$p.json" ] || python -m lcs_sumo.gap flip --policy "$p" \
    --data data/nav2_mixed --json > "reports/gap/flip_$p.json"
done
D=data/adapter/rho0.95/seed0
# p_drop 0.3 is the shipped imbalanced seed 0, run in its own folder so the figure has seed 0's
# rows only (the same tasks as its rows in gap_conflict_imbalanced: copy those records in to
# skip them)
$RUN --seeds 0 --routes town_conflict --policy imbalanced \
  --steering none,cfg_action:w=3,lcs:gamma=0.1 --out "$RUNS/gap_dropout_p0.3"
DROP=(--dropout "0.3=$RUNS/gap_dropout_p0.3/results.csv")
for p in 0.1 0.5 0.7; do
  [ -f "$D/attnx_p$p/model.pt" ] || continue
  $RUN --seeds 0 --routes town_conflict --policy "default:$D/attnx_p$p/model.pt" \
    --steering none,cfg_action:w=3,lcs:gamma=0.1 --out "$RUNS/gap_dropout_p$p"
  DROP+=(--dropout "$p=$RUNS/gap_dropout_p$p/results.csv")
done
# the control routes: the same approaches, commanded with their dominant manoeuvre
$RUN --seeds 0 --routes town_control --policy expert --steering none \
  --out "$RUNS/gap_control_expert"
$RUN --seeds "$CONTROL_SEEDS" --routes town_control --policy imbalanced,default \
  --steering none,cfg_action:w=3,lcs:gamma=0.1 --out "$RUNS/gap_control"
# strengths tuned on the held-apart routes (seed 0), never on town_conflict
TUNE_W=cfg_action:w=1,cfg_action:w=1.5,cfg_action:w=2,cfg_action:w=3,cfg_action:w=5
TUNE_G=lcs:gamma=0.025,lcs:gamma=0.05,lcs:gamma=0.1,lcs:gamma=0.2,lcs:gamma=0.3
$RUN --seeds 0 --routes town_conflict_tune --policy imbalanced,expert \
  --steering "none,$TUNE_W,$TUNE_G" --out "$RUNS/tune_imbalanced"
# the strengths picked there (GAP.md, "tuned on held-apart routes"), on town_conflict
$RUN --seeds "$TUNED_SEEDS" --routes town_conflict --policy imbalanced \
  --steering cfg_action:w=2,lcs:gamma=0.05 \
  --out "$RUNS/gap_conflict_imbalanced_tuned"
C="$RUNS/gap_conflict_expert/results.csv,$RUNS/gap_conflict_default/results.csv"
C="$C,$RUNS/gap_conflict_imbalanced/results.csv,$RUNS/gap_conflict_latent/results.csv"
python -m lcs_sumo.gap study --out reports/gap \
  --suite "town_conflict=$C,$RUNS/gap_conflict_imbalanced_more/results.csv" \
  --suite "town_all=reports/reference/results.csv,$RUNS/gap_all_imbalanced/results.csv,$RUNS/gap_all_imbalanced_latent/results.csv" \
  --suite "town_control=$RUNS/gap_control_expert/results.csv,$RUNS/gap_control/results.csv" \
  --flip reports/gap/flip_default.json,reports/gap/flip_imbalanced.json "${DROP[@]}" \
  --tune "$RUNS/tune_imbalanced/results.csv" \
  --tuned "town_conflict=$RUNS/gap_conflict_imbalanced_tuned/results.csv"
# the paper's study (Table I, the sweeps, Table III, latency, the offline parts) on the
# imbalanced policy and town_conflict, three seeds: reports/gap/study (taking the runs above where
# they are study tasks; its ledger rebuilds it alone: add --no-run)
python -m lcs_sumo.study --policy imbalanced --routes town_conflict --resume \
  --out reports/gap/study --data data/rho0.95 --no-progress${WORKERS:+ --workers $WORKERS} \
  --reuse-runs "$RUNS/gap_conflict_expert,$RUNS/gap_conflict_imbalanced,$RUNS/gap_conflict_imbalanced_tuned,$RUNS/gap_conflict_latent"
