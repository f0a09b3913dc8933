#!/bin/bash
# Regenerates the runs, evaluations and figures of docs/RESULTS.md. Usage:
#   bench/results/reproduce.sh BUILD_DIR OUT_DIR [stage...]
# BUILD_DIR holds app/asl and app/asl-figures (e.g. build/release); stages, in order (default
# all): train-simple ppo-simple d3qn-simple conv-simple finetune-complex scratch-complex
# budget-simple transfer-4m eval export explore figures.
# budget-simple: RPPO and PPO for 2M steps, ~26 minutes each on a quiet 2-core machine, with
# the checkpoints of updates 990 and 1480 kept. transfer-4m (after budget-simple): fine-tuned
# from its RPPO and from scratch, both with --action-bound 1, a 4M-step budget, ~85 minutes for
# the two side by side on 2 cores, checkpoints kept every ~250k steps, each evaluated on 20
# episodes (seed 1000) and on 100 other episodes (seed 3000), plus both curves; its fine-tuned
# run is the shipped policy (export), which explore drives. finetune-freeze, transfer-bound
# (after budget-simple: the same pair with a 1M-step budget, evaluated at updates 250, 500, 740
# and the end), transfer-lr (transfer-4m's fine-tuning with half the learning rate, 2M
# steps), algos-complex (PPO and D3QN from scratch on complex.json beside transfer-4m's
# RPPO, 4M steps), table2-seeds (Table 2's three on training seeds 1-6, ~2 hours),
# table2-loops (the same with a simple-rotation detector that also catches wide loops, RPPO
# and PPO on seeds 1-6 and D3QN on seed 1, ~70 minutes) and circling (other one-seed attempts
# to stop the PPO policies circling, ~35 minutes) and table2-reuse (Table 2's RPPO and PPO
# learning from each sample twice, seeds 1-6, ~95 minutes; after table2-seeds for its
# figures' D3QN curve) and transfer-stack (complex.json with three stacked frames: fine-tuned
# from a one-frame simple-world RPPO it trains first vs from scratch, and that source
# fine-tuned with one frame; 2M steps each, ~2 hours on 2 cores) and transfer-stack-4m (after
# transfer-stack: its three-frame pair with 4M-step budgets, ~2 hours), transfer-penalty
# (after transfer-stack: its one-frame pair with r_c -20 for both runs, ~50 minutes) and
# transfer-seed2 and transfer-seed3 (after transfer-stack: transfer-4m's pair on training
# seed 2 or 3, fine-tuned from transfer-stack's source, ~1 h 40 min each) and transfer-wide
# (that pair with an 87-degree camera and its own simple-world source, ~2 h 30 min) and
# transfer-warmup (after transfer-wide: its fine-tuning with a learning-rate warm-up, from its
# source and from a source trained with the action bound, ~3 h) and transfer-warmup-seed2
# (after transfer-wide: that warm-up fine-tuning against RPPO from scratch on training seed 2,
# ~3 h) and transfer-shrink (after transfer-warmup: the warm-up fine-tuning from a source
# blended with a fresh initialisation, --source-weight 0.8, ~2 h 30 min) and transfer-moving
# (after transfer-wide and transfer-warmup-seed2: that warm-up fine-tuning on training seeds 1
# and 2 from a source trained on simple_moving.json, simple.json's room with two moving
# columns, ~3 h) and transfer-moving-stack (transfer-moving's seed-1 fine-tuning with three
# stacked frames, its source and a run from scratch trained with them too, then the pair on
# training seed 2, ~5 h) and transfer-static-stack (after transfer-moving-stack: its seed-1
# fine-tuning from a three-frame source trained on the static simple.json instead, against its
# run from scratch, and beside it that fine-tuning on training seed 2 against its seed-2 run
# from scratch, ~3 h) and transfer-entropy and transfer-critic-warmup (after
# transfer-static-stack: its two fine-tunings with a four times larger entropy bonus, or with
# the critic trained alone for the first 50 updates, ~3 h each) and transfer-entropy-1m and
# transfer-entropy-2m (after transfer-entropy: its two fine-tunings with a 1M- or a 2M-step
# budget, ~1 h and ~1 h 40 min) and transfer-reuse (after
# transfer-static-stack: its two fine-tunings learning from each sample twice, ~3 h) and
# transfer-curriculum (after transfer-static-stack: its source fine-tuned on simple_moving.json
# for 1M steps first, then on complex.json as there, ~2 h) and transfer-penalty-stack and
# transfer-static-1m (after transfer-static-stack: its two fine-tunings with r_c -20, ~3 h, or
# with a 1M-step budget, ~1 h) and transfer-reset-log-std (after transfer-static-stack: its two
# fine-tunings with the policy's log-std reset to its initial value, ~3 h) and
# transfer-shrink-stack (after transfer-static-stack: its two fine-tunings from the source
# blended with a fresh initialisation, ~3 h) and transfer-static-stack-seed3 to -seed7 (after
# transfer-static-stack: its seed-1 fine-tuning and transfer-moving-stack's run from scratch,
# both on training seed 3, 4, 5, 6 or 7, side by side, ~4 h each) and transfer-gamma (after
# transfer-static-stack: its two fine-tunings with a discount of 0.995, ~3 h) and
# transfer-fresh-head (after transfer-static-stack: its two fine-tunings with the actor's output
# layer at a fresh initialisation, ~3 h) and transfer-lp-ft (after transfer-fresh-head: its two
# fine-tunings with that fresh layer trained alone with the critic for the first 100 updates,
# ~3 h) and transfer-ema (after transfer-static-stack: transfer-static-stack-seed5's pair, each
# run keeping a moving average of its weights, evaluated with it and without, ~5 h) and
# transfer-ema-seed6, transfer-ema-seed7 (the same on training seed 6 or 7) and
# transfer-ranges (transfer-static-stack's recipe with 16 lidar range sectors in the state: its
# source on simple.json, 1M steps, its fine-tuning and a run from scratch on complex.json,
# ~3 h) and transfer-ranges-history (the same with the sectors of the last three scans) and
# transfer-ranges-seed2, transfer-ranges-seed3 (after transfer-ranges: its fine-tuning and its
# run from scratch on training seed 2 or 3, ~3 h) and transfer-ranges-history-seed2,
# transfer-ranges-history-seed3, transfer-ranges-history-seed4 (the same after
# transfer-ranges-history) and transfer-ranges-history-nobound-seed4 (the same pair on seed 4
# without the action bound's penalty, as its source was trained) and
# transfer-ranges-history-moving (after transfer-ranges-history:
# its source trained on simple_moving.json instead, and fine-tuned like it, ~1.5 h) and
# transfer-ranges-history-bounded (after transfer-ranges-history and
# transfer-ranges-history-seed2, -seed3, -seed4: its source trained with the action bound that
# the fine-tuning adds, fine-tuned on training seeds 1 to 4, two side by side, ~5 h) and
# transfer-ranges-history-bounded-2m (after it: the same with a 2M-step source, ~5.5 h) and
# transfer-ranges-history-bounded-2m-rc20 (after it: that source's fine-tunings with a doubled
# collision penalty, seeds 1 to 4, and with a 2M-step budget, seed 2, ~5 h) are run only when
# named.
# The figures get the names docs/images/results/ uses.
# Every run is seeded (seed 1): the same commands give the same curves on the same build,
# thread counts and machine. libtorch and OpenBLAS choose their kernels for the CPU they find,
# and other kernels round differently, so on another machine a training run can drift onto
# another curve, as another seed would (docs/RESULTS.md, transfer-static-stack). On 2 cores
# the whole set takes a few hours; each stage can be run alone and a stopped training resumes
# with the same command (--resume).
set -euo pipefail
build=${1:?build folder with app/asl}
out=${2:?output folder}
shift 2
stages=("$@")
[[ ${#stages[@]} -eq 0 ]] && stages=(train-simple ppo-simple d3qn-simple conv-simple finetune-complex scratch-complex budget-simple transfer-4m eval export explore figures)
asl="$build/app/asl"
figures="$build/app/asl-figures"
root="$(cd "$(dirname "$0")/../.." && pwd)"
worlds="$root/assets/worlds"
mkdir -p "$out"
# the shipped policy's recipe: RGB-D camera at 80x60 plus the last (v, omega), 8 envs
obs=(--depth --state)
steps=1000000      # training budget on simple.json and from scratch on complex.json
table2_steps=512000  # the common budget of Table 2: 500 updates of 1,024 steps (RPPO: its checkpoint then)
finetune_steps=500000
budget_steps=2000000  # the 30-minute budget of issue 5 at the quiet-machine rate (~1,300 steps/s)
# the simple-rotation detector that also catches wide loops (training), and the default one
# that every Table 2 evaluation scores with, given explicitly since eval takes the run's own
loops_train="--spin-window 30 --spin-extent 4 --spin-reward -0.5"
loops_eval="--spin-window 10 --spin-extent 1 --spin-reward -0.5"
# what every complex.json run of transfer-stack, transfer-stack-4m, transfer-penalty,
# transfer-seed2, transfer-seed3 and transfer-wide shares, and (stack_pair) the seed of all but the last
pair_flags=(--world "$worlds/complex.json" --action-bound 1 --actor-threads 1 --learner-threads 1 --keep-checkpoints 245)
stack_pair=("${pair_flags[@]}" --seed 1)
# the observation of the transfer-ranges* stages: transfer-static-stack's with 16 lidar sectors
sectors_obs=(--camera-fov 87 --frame-stack 3 --range-sectors 16)

keep_checkpoints() {  # keep_checkpoints RUN UPDATE...: copies the checkpoint written at each UPDATE
  local run=$1; shift
  for update in "$@"; do
    while ! grep -q "^$((update + 1))," "$out/$run/updates.csv" 2>/dev/null; do
      cp "$out/$run/checkpoint.ckpt" "$out/$run/checkpoint_u$update.ckpt" 2>/dev/null || true
      sleep 1
    done
  done
}

asl_json() {  # asl_json FILE ARG...: "$asl" ARG... --json into FILE, through FILE.tmp, so that a stopped or failed command leaves no truncated result
  local file=$1
  shift
  "$asl" "$@" --json > "$file.tmp"
  mv "$file.tmp" "$file"
}

evaluate_twice() {  # evaluate_twice CKPT WORLD NAME [EVAL_FLAG...]: the 20 episodes of seed 1000 and the 100 of seed 3000
  local ckpt=$1 world=$2 name=$3
  shift 3
  asl_json "$out/eval_$name.json" eval --policy "$ckpt" --world "$world" "$@" --episodes 20
  asl_json "$out/eval100_$name.json" eval --policy "$ckpt" --world "$world" "$@" --episodes 100 --seed 3000
}

evaluate_source() {  # evaluate_source RUN WORLD: a source run on 20 episodes of the WORLD it trained in (eval_RUN.json), then zero-shot on complex.json (evaluate_twice, RUN-complex)
  asl_json "$out/eval_$1.json" eval --policy "$out/$1/checkpoint.ckpt" --world "$2" --episodes 20
  evaluate_twice "$out/$1/checkpoint.ckpt" "$worlds/complex.json" "$1-complex"  # zero-shot
}

evaluate_kept_twice() {  # evaluate_kept_twice WORLD RUN...: evaluate_twice on every kept checkpoint and the final one
  local world=$1 run ckpt
  shift
  for run in "$@"; do
    for ckpt in "$out/$run"/checkpoint_u*.ckpt "$out/$run/checkpoint.ckpt"; do
      evaluate_twice "$ckpt" "$world" "${run}_$(basename "$ckpt" .ckpt)"
    done
  done
}

transfer_pair() {  # transfer_pair FT_RUN SCRATCH_RUN FLAG...: stack-source fine-tuned (FT_RUN) beside RPPO from scratch (SCRATCH_RUN) on the same FLAGs, then evaluate_kept_twice on complex.json
  local ft_run=$1 scratch_run=$2 ft
  shift 2
  train "$ft_run" finetune --from "$out/stack-source/checkpoint.ckpt" "$@" &
  ft=$!
  train "$scratch_run" train --algo rppo "${obs[@]}" "$@"
  wait $ft
  evaluate_kept_twice "$worlds/complex.json" "$ft_run" "$scratch_run"
}

finetune_pair() {  # finetune_pair SOURCE NAME MILLION_STEPS FLAG...: the two warm-up fine-tunings of run SOURCE on complex.json with that budget, with FLAGs added (runs NAME-<M>m, seed 1, and NAME-seed2-<M>m beside it), then evaluate_kept_twice on complex.json
  local source=$1 name=$2 budget=$3 lane
  shift 3
  train "$name-seed2-${budget}m" finetune --from "$out/$source/checkpoint.ckpt" "$@" --lr-warmup 100 --steps "${budget}000000" "${pair_flags[@]}" --seed 2 &
  lane=$!
  train "$name-${budget}m" finetune --from "$out/$source/checkpoint.ckpt" "$@" --lr-warmup 100 --steps "${budget}000000" "${stack_pair[@]}"
  wait $lane
  evaluate_kept_twice "$worlds/complex.json" "$name-${budget}m" "$name-seed2-${budget}m"
}

history_run() {  # history_run KIND SEED: the name of the transfer-ranges-history stages' run of that KIND (ft, scratch) on training SEED; seed 1's, transfer-ranges-history's own, has no seed in its name
  if [[ $2 == 1 ]]; then echo "history-$1-4m"; else echo "history-$1-seed$2-4m"; fi
}

variant_figures() {  # variant_figures FIGURE WHAT RUN=LABEL...: FIGURE_{return,collision}.png of the seed-1 RUNs on complex.json, and FIGURE_seed2_* of their seed-2 twins (NAME-<M>m: NAME-seed2-<M>m)
  local figure=$1 what=$2 arg run y
  shift 2
  local seed1=() seed2=()
  for arg in "$@"; do
    run=${arg%%=*}
    seed1+=("$out/$arg")
    seed2+=("$out/${run%-*}-seed2-${run##*-}=${arg#*=}")
  done
  for y in return collision; do
    "$figures" curves --out "$out/${figure}_$y.png" --title "complex.json, three frames: $what" --y $y --window 200 "${seed1[@]}"
    "$figures" curves --out "$out/${figure}_seed2_$y.png" --title "complex.json, three frames, training seed 2: $what" --y $y --window 200 "${seed2[@]}"
  done
}

table2_lane() {  # table2_lane PREFIX "TRAIN_FLAGS" "EVAL_FLAGS" ALGO-SEED...: Table 2 runs, one after the other
  local prefix=$1 flags=$2 eval_flags=$3 job algo seed run
  shift 3
  for job in "$@"; do
    algo=${job%-*} seed=${job#*-}
    run=$prefix-$algo-s$seed
    # shellcheck disable=SC2086  # the flags are words
    train $run train --world "$worlds/simple.json" --algo $algo "${obs[@]}" $flags --steps $table2_steps --seed $seed --actor-threads 1 --learner-threads 1
    # shellcheck disable=SC2086
    evaluate_twice "$out/$run/checkpoint.ckpt" "$worlds/simple.json" $run $eval_flags
  done
}

train() {  # train NAME ARGS...: resumes NAME if it was stopped
  local name=$1; shift
  local args=() resume=()
  if [[ -f "$out/$name/run.json" ]]; then
    resume=(--resume)
    # a resumed run keeps the options it was started with: asl refuses a --config then
    while [[ $# -gt 0 ]]; do
      if [[ $1 == --config ]]; then shift 2; continue; fi
      args+=("$1"); shift
    done
  else
    args=("$@")
  fi
  asl_json "$out/$name.json" "${args[@]}" --out "$out/$name" "${resume[@]}"
}

for stage in "${stages[@]}"; do
  case $stage in
    train-simple)
      # keeps a copy of the checkpoint of update 500 (written every 10 updates) for Table 2
      ( while ! grep -q '^501,' "$out/simple-rppo/updates.csv" 2>/dev/null; do
          cp "$out/simple-rppo/checkpoint.ckpt" "$out/simple-rppo/checkpoint_512k.ckpt" 2>/dev/null || true
          sleep 1
        done ) &
      snapshot=$!
      train simple-rppo train --world "$worlds/simple.json" --algo rppo "${obs[@]}" --steps $steps --seed 1
      wait $snapshot ;;
    ppo-simple)
      train simple-ppo train --world "$worlds/simple.json" --algo ppo "${obs[@]}" --steps $table2_steps --seed 1 ;;
    d3qn-simple)
      train simple-d3qn train --world "$worlds/simple.json" --algo d3qn "${obs[@]}" --steps $table2_steps --seed 1 ;;
    conv-simple)
      train simple-conv train --world "$worlds/simple.json" --algo conv "${obs[@]}" --steps $table2_steps --seed 1 ;;
    finetune-complex)
      train complex-finetune finetune --from "$out/simple-rppo/checkpoint.ckpt" --world "$worlds/complex.json" "${obs[@]}" --steps $finetune_steps --seed 1 ;;
    budget-simple)
      for algo in rppo ppo; do
        keep_checkpoints simple-$algo-2m 990 1480 &
        snapshot=$!
        train simple-$algo-2m train --world "$worlds/simple.json" --algo $algo "${obs[@]}" --steps $budget_steps --seed 1 --actor-threads 1 --learner-threads 1
        wait $snapshot
        for ckpt in checkpoint_u990 checkpoint_u1480 checkpoint; do
          asl_json "$out/eval_simple-$algo-2m_$ckpt.json" eval --policy "$out/simple-$algo-2m/$ckpt.ckpt" --world "$worlds/simple.json" --episodes 20
        done
      done
      "$figures" curves --out "$out/budget_returns.png" --title "Episode return on simple.json, 2M steps" --window 100 \
        "$out/simple-rppo-2m=RPPO" "$out/simple-ppo-2m=PPO"
      "$figures" curves --out "$out/budget_collisions.png" --title "Collision share on simple.json, 2M steps" --y collision --window 100 \
        "$out/simple-rppo-2m=RPPO" "$out/simple-ppo-2m=PPO" ;;
    transfer-bound)
      keep_checkpoints complex-ft-bound 250 500 740 &
      snapshot_ft=$!
      keep_checkpoints complex-scratch-bound 250 500 740 &
      snapshot_scratch=$!
      train complex-ft-bound finetune --from "$out/simple-rppo-2m/checkpoint.ckpt" --world "$worlds/complex.json" --action-bound 1 --steps $steps --seed 1
      train complex-scratch-bound train --world "$worlds/complex.json" --algo rppo "${obs[@]}" --action-bound 1 --steps $steps --seed 1
      wait $snapshot_ft $snapshot_scratch
      for run in complex-ft-bound complex-scratch-bound; do
        for ckpt in checkpoint_u250 checkpoint_u500 checkpoint_u740 checkpoint; do
          asl_json "$out/eval_${run}_$ckpt.json" eval --policy "$out/$run/$ckpt.ckpt" --world "$worlds/complex.json" --episodes 20
        done
      done ;;
    transfer-4m)
      # the updates kept: the first multiple of 10 at or past every 250k steps (as measured)
      keep_checkpoints complex-ft-4m 250 500 740 980 1230 1480 1720 1960 2200 2450 2700 2940 3180 3430 3670 &
      snapshot_ft=$!
      keep_checkpoints complex-scratch-4m 250 500 740 980 1230 1470 1720 1960 2210 2450 2690 2940 3180 3430 3670 &
      snapshot_scratch=$!
      train complex-ft-4m finetune --from "$out/simple-rppo-2m/checkpoint.ckpt" --world "$worlds/complex.json" --action-bound 1 --steps 4000000 --seed 1 --actor-threads 1 --learner-threads 1 &
      ft=$!
      train complex-scratch-4m train --world "$worlds/complex.json" --algo rppo "${obs[@]}" --action-bound 1 --steps 4000000 --seed 1 --actor-threads 1 --learner-threads 1
      wait $ft $snapshot_ft $snapshot_scratch
      evaluate_kept_twice "$worlds/complex.json" complex-ft-4m complex-scratch-4m
      for y in return collision; do
        "$figures" curves --out "$out/transfer_4m_$y.png" --title "complex.json, 4M steps: fine-tuned from simple.json vs from scratch" --y $y --window 200 \
          "$out/complex-ft-4m=RPPO fine-tuned" "$out/complex-scratch-4m=RPPO from scratch"
      done ;;
    transfer-stack)
      # complex.json with the last three camera frames as the image: fine-tuned from a
      # one-frame RPPO trained here for 2M steps on simple.json (finetune --frame-stack 3
      # inflates its first convolution onto the newest frame) against RPPO from scratch with
      # the same three frames; 2M-step budgets, one actor and one learner thread per run, the
      # source and then the fine-tuning beside the run from scratch and then (the control)
      # the same source fine-tuned with one frame; every 245th update's checkpoint (~250k
      # steps) and the final one evaluated twice
      ( train stack-scratch3 train --algo rppo "${obs[@]}" --frame-stack 3 --steps 2000000 "${stack_pair[@]}"
        until [[ -s "$out/stack-source.json" ]]; do sleep 10; done  # the source's summary: it has finished
        train stack-ft1 finetune --from "$out/stack-source/checkpoint.ckpt" --steps 2000000 "${stack_pair[@]}" ) &
      lane_b=$!
      train stack-source train --world "$worlds/simple.json" --algo rppo "${obs[@]}" --steps 2000000 --seed 1 --actor-threads 1 --learner-threads 1
      train stack-ft3 finetune --from "$out/stack-source/checkpoint.ckpt" --frame-stack 3 --steps 2000000 "${stack_pair[@]}"
      wait $lane_b
      evaluate_source stack-source "$worlds/simple.json"
      evaluate_kept_twice "$worlds/complex.json" stack-ft3 stack-scratch3 stack-ft1
      for y in return collision; do
        "$figures" curves --out "$out/transfer_stack3_$y.png" --title "complex.json: fine-tuned from simple.json vs from scratch, 2M steps" --y $y --window 200 \
          "$out/stack-ft3=fine-tuned, 3 frames" "$out/stack-scratch3=from scratch, 3 frames" "$out/stack-ft1=fine-tuned, 1 frame"
      done ;;
    transfer-stack-4m)
      # transfer-stack's three-frame pair again with 4M-step budgets (the schedules decay over
      # 4M steps), fine-tuned from transfer-stack's source; side by side, one actor and one
      # learner thread each, every 245th update's checkpoint and the final one evaluated twice
      transfer_pair stack-ft3-4m stack-scratch3-4m --frame-stack 3 --steps 4000000 "${stack_pair[@]}"
      for y in return collision; do
        "$figures" curves --out "$out/transfer_stack3_4m_$y.png" --title "complex.json, 3 frames, 4M steps: fine-tuned from simple.json vs from scratch" --y $y --window 200 \
          "$out/stack-ft3-4m=fine-tuned, 3 frames" "$out/stack-scratch3-4m=from scratch, 3 frames"
      done ;;
    transfer-penalty)
      # transfer-stack's one-frame control pair with a doubled collision penalty for both
      # runs (r_c -20): its source fine-tuned against RPPO from scratch, 2M-step budgets, side
      # by side, one actor and one learner thread each; every 245th update's checkpoint and
      # the final one evaluated twice
      transfer_pair penalty-ft penalty-scratch --collision-reward -20 --steps 2000000 "${stack_pair[@]}"
      "$figures" curves --out "$out/transfer_penalty_return.png" --title "complex.json, r_c = -20 for both: fine-tuned from simple.json vs from scratch, 2M steps" --y return --window 200 \
        "$out/penalty-ft=fine-tuned, r_c -20" "$out/penalty-scratch=from scratch, r_c -20"
      "$figures" curves --out "$out/transfer_penalty_collision.png" --title "complex.json, r_c = -20 for both: fine-tuned from simple.json vs from scratch, 2M steps" --y collision --window 200 \
        "$out/penalty-ft=fine-tuned, r_c -20" "$out/penalty-scratch=from scratch, r_c -20" "$out/stack-ft1=fine-tuned, r_c -10 (transfer-stack's control)" ;;
    transfer-seed2 | transfer-seed3)
      # transfer-4m's one-frame pair with its 4M-step budgets on training seed 2 or 3,
      # fine-tuned from transfer-stack's source; side by side, one actor and one learner thread
      # each, every 245th update's checkpoint and the final one evaluated twice
      seed=${stage#transfer-seed}
      transfer_pair "seed$seed-ft-4m" "seed$seed-scratch-4m" --steps 4000000 "${pair_flags[@]}" --seed "$seed"
      for y in return collision; do
        "$figures" curves --out "$out/transfer_seed${seed}_$y.png" --title "complex.json, training seed $seed, 4M steps: fine-tuned from simple.json vs from scratch" --y $y --window 200 \
          "$out/seed$seed-ft-4m=fine-tuned" "$out/seed$seed-scratch-4m=from scratch"
      done ;;
    transfer-wide)
      # transfer-4m's one-frame pair seen through a wider camera, 87 degrees horizontal (the
      # Kinect's 57 misses the moving columns on a collision course): a simple-world RPPO
      # source trained here with that camera (2M steps) beside RPPO from scratch on
      # complex.json with it, then the source fine-tuned on complex.json (it keeps the
      # source's camera); 4M-step budgets on complex.json, one actor and one learner thread
      # per run, every 245th update's checkpoint and the final one evaluated twice
      train wide-scratch-4m train --algo rppo "${obs[@]}" --camera-fov 87 --steps 4000000 "${stack_pair[@]}" &
      lane_b=$!
      train wide-source train --world "$worlds/simple.json" --algo rppo "${obs[@]}" --camera-fov 87 --steps 2000000 --seed 1 --actor-threads 1 --learner-threads 1
      train wide-ft-4m finetune --from "$out/wide-source/checkpoint.ckpt" --steps 4000000 "${stack_pair[@]}"
      wait $lane_b
      evaluate_source wide-source "$worlds/simple.json"
      evaluate_kept_twice "$worlds/complex.json" wide-ft-4m wide-scratch-4m
      for y in return collision; do
        "$figures" curves --out "$out/transfer_wide_$y.png" --title "complex.json, 87-degree camera, 4M steps: fine-tuned from simple.json vs from scratch" --y $y --window 200 \
          "$out/wide-ft-4m=fine-tuned, 87 degrees" "$out/wide-scratch-4m=from scratch, 87 degrees"
      done ;;
    transfer-warmup)
      # after transfer-wide: its 87-degree fine-tuning again with a 100-update learning-rate
      # warm-up, from transfer-wide's source, and from a source trained on simple.json with the
      # action bound (its means start inside the clip range, so that the bound's penalty does
      # not drive the first updates); both against transfer-wide's run from scratch, 4M-step
      # budgets, one actor and one learner thread per run, every 245th update's checkpoint and
      # the final one evaluated twice; the figures show the first 1.5M steps
      train wide-ft-warmup-4m finetune --from "$out/wide-source/checkpoint.ckpt" --lr-warmup 100 --steps 4000000 "${stack_pair[@]}" &
      lane_b=$!
      train wide-source-bound train --world "$worlds/simple.json" --algo rppo "${obs[@]}" --camera-fov 87 --action-bound 1 --steps 2000000 --seed 1 --actor-threads 1 --learner-threads 1
      train wide-ft-bound-4m finetune --from "$out/wide-source-bound/checkpoint.ckpt" --lr-warmup 100 --steps 4000000 "${stack_pair[@]}"
      wait $lane_b
      evaluate_source wide-source-bound "$worlds/simple.json"
      evaluate_kept_twice "$worlds/complex.json" wide-ft-warmup-4m wide-ft-bound-4m
      for y in return collision; do
        "$figures" curves --out "$out/transfer_warmup_$y.png" --title "complex.json, 87-degree camera, the first 1.5M steps: fine-tuned with a warm-up vs from scratch" --y $y --window 200 --max-x 1500000 \
          "$out/wide-ft-4m=fine-tuned (transfer-wide)" "$out/wide-ft-warmup-4m=fine-tuned, warm-up" "$out/wide-ft-bound-4m=fine-tuned from a bounded source, warm-up" "$out/wide-scratch-4m=from scratch"
      done ;;
    transfer-warmup-seed2)
      # after transfer-wide: transfer-warmup's fine-tuning (transfer-wide's source, a 100-update
      # warm-up) against RPPO from scratch with the 87-degree camera, both on training seed 2,
      # side by side, 4M-step budgets, one actor and one learner thread each, every 245th
      # update's checkpoint and the final one evaluated twice
      train wide-scratch-seed2-4m train --algo rppo "${obs[@]}" --camera-fov 87 --steps 4000000 "${pair_flags[@]}" --seed 2 &
      lane_b=$!
      train wide-ft-warmup-seed2-4m finetune --from "$out/wide-source/checkpoint.ckpt" --lr-warmup 100 --steps 4000000 "${pair_flags[@]}" --seed 2
      wait $lane_b
      evaluate_kept_twice "$worlds/complex.json" wide-ft-warmup-seed2-4m wide-scratch-seed2-4m
      for y in return collision; do
        "$figures" curves --out "$out/transfer_warmup_seed2_$y.png" --title "complex.json, 87-degree camera, training seed 2: fine-tuned with a warm-up vs from scratch" --y $y --window 200 \
          "$out/wide-ft-warmup-seed2-4m=fine-tuned, warm-up" "$out/wide-scratch-seed2-4m=from scratch"
      done ;;
    transfer-shrink)
      # after transfer-warmup: its warm-up fine-tuning from transfer-wide's source blended with
      # the run's own fresh initialisation (--source-weight 0.8: shrink and perturb), otherwise
      # the same run; 4M steps, one actor and one learner thread, every 245th update's
      # checkpoint and the final one evaluated twice
      train wide-ft-shrink-4m finetune --from "$out/wide-source/checkpoint.ckpt" --lr-warmup 100 --source-weight 0.8 --steps 4000000 "${stack_pair[@]}"
      evaluate_kept_twice "$worlds/complex.json" wide-ft-shrink-4m
      for y in return collision; do
        "$figures" curves --out "$out/transfer_shrink_$y.png" --title "complex.json, 87-degree camera: fine-tuned from a shrunk source vs as it is vs from scratch" --y $y --window 200 \
          "$out/wide-ft-shrink-4m=fine-tuned, source weight 0.8, warm-up" "$out/wide-ft-warmup-4m=fine-tuned, warm-up (transfer-warmup)" "$out/wide-scratch-4m=from scratch"
      done ;;
    transfer-moving)
      # after transfer-wide and transfer-warmup-seed2: a simple-world source that has seen
      # obstacles move (simple_moving.json: simple.json's room and furniture with two columns
      # moving at complex.json's speeds), trained with transfer-wide's source recipe, then
      # fine-tuned with transfer-warmup's recipe on training seeds 1 and 2 side by side,
      # against the runs from scratch of transfer-wide (seed 1) and transfer-warmup-seed2
      # (seed 2); 4M-step budgets on complex.json, every 245th update's checkpoint and the
      # final one evaluated twice
      train moving-source train --world "$worlds/simple_moving.json" --algo rppo "${obs[@]}" --camera-fov 87 --steps 2000000 --seed 1 --actor-threads 1 --learner-threads 1 --keep-checkpoints 245
      train moving-ft-4m finetune --from "$out/moving-source/checkpoint.ckpt" --lr-warmup 100 --steps 4000000 "${stack_pair[@]}" &
      lane_b=$!
      train moving-ft-seed2-4m finetune --from "$out/moving-source/checkpoint.ckpt" --lr-warmup 100 --steps 4000000 "${pair_flags[@]}" --seed 2
      wait $lane_b
      evaluate_source moving-source "$worlds/simple_moving.json"
      asl_json "$out/eval_moving-source-simple.json" eval --policy "$out/moving-source/checkpoint.ckpt" --world "$worlds/simple.json" --episodes 20
      evaluate_kept_twice "$worlds/complex.json" moving-ft-4m moving-ft-seed2-4m
      for y in return collision; do
        "$figures" curves --out "$out/transfer_moving_$y.png" --title "complex.json, 87-degree camera, the first 2M steps: fine-tuned from a source that has seen columns move vs from scratch" --y $y --window 200 --max-x 2000000 \
          "$out/moving-ft-4m=fine-tuned from simple_moving.json, seed 1" "$out/wide-scratch-4m=from scratch, seed 1" \
          "$out/moving-ft-seed2-4m=fine-tuned from simple_moving.json, seed 2" "$out/wide-scratch-seed2-4m=from scratch, seed 2"
      done ;;
    transfer-moving-stack)
      # transfer-moving with three stacked frames for every run: a source trained on
      # simple_moving.json with an 87-degree camera and --frame-stack 3 (two moving columns
      # seen over 0.4 s), fine-tuned with transfer-warmup's recipe (it keeps the source's three
      # frames), beside RPPO from scratch with the same camera and frames; training seed 1,
      # 4M-step budgets on complex.json, every 245th update's checkpoint and the final one
      # evaluated twice; then the pair on training seed 2
      train moving-stack-scratch-4m train --algo rppo "${obs[@]}" --camera-fov 87 --frame-stack 3 --steps 4000000 "${stack_pair[@]}" &
      lane_b=$!
      train moving-stack-source train --world "$worlds/simple_moving.json" --algo rppo "${obs[@]}" --camera-fov 87 --frame-stack 3 --steps 2000000 --seed 1 --actor-threads 1 --learner-threads 1 --keep-checkpoints 245
      train moving-stack-ft-4m finetune --from "$out/moving-stack-source/checkpoint.ckpt" --lr-warmup 100 --steps 4000000 "${stack_pair[@]}"
      wait $lane_b
      # the same pair on training seed 2 (the fine-tuning from the same source)
      train moving-stack-scratch-seed2-4m train --algo rppo "${obs[@]}" --camera-fov 87 --frame-stack 3 --steps 4000000 "${pair_flags[@]}" --seed 2 &
      lane_b=$!
      train moving-stack-ft-seed2-4m finetune --from "$out/moving-stack-source/checkpoint.ckpt" --lr-warmup 100 --steps 4000000 "${pair_flags[@]}" --seed 2
      wait $lane_b
      evaluate_source moving-stack-source "$worlds/simple_moving.json"
      asl_json "$out/eval_moving-stack-source-simple.json" eval --policy "$out/moving-stack-source/checkpoint.ckpt" --world "$worlds/simple.json" --episodes 20
      evaluate_kept_twice "$worlds/complex.json" moving-stack-ft-4m moving-stack-scratch-4m moving-stack-ft-seed2-4m moving-stack-scratch-seed2-4m
      for y in return collision; do
        "$figures" curves --out "$out/transfer_moving_stack_$y.png" --title "complex.json, 87-degree camera, three frames: fine-tuned from a source that has seen columns move vs from scratch" --y $y --window 200 \
          "$out/moving-stack-ft-4m=fine-tuned from simple_moving.json, 3 frames" "$out/moving-stack-scratch-4m=from scratch, 3 frames"
        "$figures" curves --out "$out/transfer_moving_stack_seed2_$y.png" --title "complex.json, 87-degree camera, three frames, training seed 2: fine-tuned from a source that has seen columns move vs from scratch" --y $y --window 200 \
          "$out/moving-stack-ft-seed2-4m=fine-tuned from simple_moving.json, 3 frames, seed 2" "$out/moving-stack-scratch-seed2-4m=from scratch, 3 frames, seed 2"
      done ;;
    transfer-static-stack)
      # after transfer-moving-stack: its seed-1 fine-tuning from a three-frame source trained on
      # the static simple.json (the world the paper transfers from) with the 87-degree camera,
      # the source's recipe otherwise; so it says whether it is the source's moving columns or
      # its three frames that carry over; against transfer-moving-stack's run from scratch; and
      # beside it the fine-tuning on training seed 2, against transfer-moving-stack's seed-2 one
      train static-stack-source train --world "$worlds/simple.json" --algo rppo "${obs[@]}" --camera-fov 87 --frame-stack 3 --steps 2000000 --seed 1 --actor-threads 1 --learner-threads 1 --keep-checkpoints 245
      finetune_pair static-stack-source static-stack-ft 4
      evaluate_source static-stack-source "$worlds/simple.json"
      for y in return collision; do
        "$figures" curves --out "$out/transfer_static_stack_$y.png" --title "complex.json, 87-degree camera, three frames: fine-tuned from simple.json vs from scratch" --y $y --window 200 \
          "$out/static-stack-ft-4m=fine-tuned from simple.json, 3 frames" "$out/moving-stack-scratch-4m=from scratch, 3 frames"
        "$figures" curves --out "$out/transfer_static_stack_seed2_$y.png" --title "complex.json, 87-degree camera, three frames, training seed 2: fine-tuned from simple.json vs from scratch" --y $y --window 200 \
          "$out/static-stack-ft-seed2-4m=fine-tuned from simple.json, 3 frames, seed 2" "$out/moving-stack-scratch-seed2-4m=from scratch, 3 frames, seed 2"
      done ;;
    transfer-entropy)
      # after transfer-static-stack: its two fine-tunings with a four times larger entropy
      # bonus (ppo.entropy_coef 0.02 instead of 0.005): their policies' entropy fell to 0.45
      # while they collided with the moving columns; side by side
      finetune_pair static-stack-source static-stack-ft-ent02 4 --config "$root/bench/results/configs/finetune_entropy_0.02.json"
      variant_figures transfer_entropy "fine-tuned with entropy bonus 0.02 or 0.005, and from scratch" \
        "static-stack-ft-ent02-4m=fine-tuned, entropy 0.02" "static-stack-ft-4m=fine-tuned, entropy 0.005" "moving-stack-scratch-4m=from scratch" ;;
    transfer-critic-warmup)
      # after transfer-static-stack: its two fine-tunings with the critic trained alone for the
      # first 50 updates (--critic-warmup 50): the policy collects as copied while the copied
      # critic, fitted to simple.json's returns, learns complex.json's; side by side
      finetune_pair static-stack-source static-stack-ft-cw50 4 --critic-warmup 50
      variant_figures transfer_critic_warmup "fine-tuned with and without a critic warm-up, and from scratch" \
        "static-stack-ft-cw50-4m=fine-tuned, critic warm-up 50" "static-stack-ft-4m=fine-tuned" "moving-stack-scratch-4m=from scratch" ;;
    transfer-entropy-1m)
      # after transfer-entropy: its two fine-tunings with a 1M-step budget, so that the
      # learning rate and the clip range have decayed to their final values by 1M steps (half
      # of 2.01M, where the seed-2 run from scratch is first at the level); side by side
      finetune_pair static-stack-source static-stack-ft-ent02 1 --config "$root/bench/results/configs/finetune_entropy_0.02.json"
      variant_figures transfer_entropy_1m "fine-tuned with entropy bonus 0.02 on a 1M or a 4M budget, and from scratch" \
        "static-stack-ft-ent02-1m=fine-tuned, 1M budget" "static-stack-ft-ent02-4m=fine-tuned, 4M budget" "moving-stack-scratch-4m=from scratch" ;;
    transfer-entropy-2m)
      # after transfer-entropy: its two fine-tunings with a 2M-step budget, between
      # transfer-entropy-1m's (safe at 1M steps, but circling) and transfer-entropy's 4M (fast
      # but colliding); side by side
      finetune_pair static-stack-source static-stack-ft-ent02 2 --config "$root/bench/results/configs/finetune_entropy_0.02.json"
      variant_figures transfer_entropy_2m "fine-tuned with entropy bonus 0.02 on a 2M budget or 0.005 on 4M, and from scratch" \
        "static-stack-ft-ent02-2m=fine-tuned, entropy 0.02, 2M budget" "static-stack-ft-4m=fine-tuned, entropy 0.005, 4M budget" "moving-stack-scratch-4m=from scratch" ;;
    transfer-reuse)
      # after transfer-static-stack: its two fine-tunings learning from each sample twice (8
      # minibatches per update, as table2-reuse, where it halved RPPO's collisions at the Table
      # 2 budget); side by side
      finetune_pair static-stack-source static-stack-ft-ms8 4 --config "$root/bench/results/configs/ppo_minibatches8.json"
      variant_figures transfer_reuse "fine-tuned with 8 or 4 minibatches per update, and from scratch" \
        "static-stack-ft-ms8-4m=fine-tuned, 8 minibatches" "static-stack-ft-4m=fine-tuned, 4 minibatches" "moving-stack-scratch-4m=from scratch" ;;
    transfer-curriculum)
      # after transfer-static-stack: its source fine-tuned first on simple_moving.json (its room
      # with two moving columns) for 1M steps with the fine-tuning's recipe, so that it keeps
      # simple.json's driving and sees columns move; then that policy fine-tuned on complex.json
      # as transfer-static-stack's, seeds 1 and 2 side by side
      train curriculum-moving finetune --from "$out/static-stack-source/checkpoint.ckpt" --world "$worlds/simple_moving.json" --lr-warmup 100 --steps 1000000 --action-bound 1 --actor-threads 1 --learner-threads 1 --keep-checkpoints 245 --seed 1
      asl_json "$out/eval_static-stack-source-moving.json" eval --policy "$out/static-stack-source/checkpoint.ckpt" --world "$worlds/simple_moving.json" --episodes 20
      evaluate_source curriculum-moving "$worlds/simple_moving.json"
      asl_json "$out/eval_curriculum-moving-simple.json" eval --policy "$out/curriculum-moving/checkpoint.ckpt" --world "$worlds/simple.json" --episodes 20
      finetune_pair curriculum-moving curriculum-ft 4
      variant_figures transfer_curriculum "fine-tuned from simple.json then simple_moving.json vs from scratch" \
        "curriculum-ft-4m=fine-tuned, simple.json then simple_moving.json" "moving-stack-scratch-4m=from scratch" ;;
    transfer-penalty-stack)
      # after transfer-static-stack: its two fine-tunings with r_c doubled (--collision-reward
      # -20), which made the one-frame fine-tuning of transfer-penalty steadier; side by side
      finetune_pair static-stack-source static-stack-ft-rc20 4 --collision-reward -20
      variant_figures transfer_penalty_stack "fine-tuned with r_c -20 or -10, and from scratch" \
        "static-stack-ft-rc20-4m=fine-tuned, r_c -20" "static-stack-ft-4m=fine-tuned, r_c -10" "moving-stack-scratch-4m=from scratch" ;;
    transfer-static-1m)
      # after transfer-static-stack: its two fine-tunings with a 1M-step budget and the default
      # entropy bonus (transfer-entropy-1m's with 0.005 instead of 0.02); side by side
      finetune_pair static-stack-source static-stack-ft 1
      variant_figures transfer_static_1m "fine-tuned on a 1M or a 4M budget, and from scratch" \
        "static-stack-ft-1m=fine-tuned, 1M budget" "static-stack-ft-4m=fine-tuned, 4M budget" "moving-stack-scratch-4m=from scratch" ;;
    transfer-reset-log-std)
      # after transfer-static-stack: its two fine-tunings with the policy's log-std started at
      # its initial -0.5 (action noise 0.61) instead of the source's -0.94 (0.39), so that the
      # fine-tuning explores complex.json as widely as a run from scratch does at its start;
      # side by side
      finetune_pair static-stack-source static-stack-ft-logstd 4 --reset-log-std
      variant_figures transfer_reset_log_std "fine-tuned with the log-std reset or copied, and from scratch" \
        "static-stack-ft-logstd-4m=fine-tuned, log-std reset" "static-stack-ft-4m=fine-tuned, log-std copied" "moving-stack-scratch-4m=from scratch" ;;
    transfer-shrink-stack)
      # after transfer-static-stack: its two fine-tunings from its source blended with the
      # run's own fresh initialisation (--source-weight 0.8: shrink and perturb, as
      # transfer-shrink's one-frame run); side by side. First the blend itself on simple.json:
      # the checkpoint of a one-update fine-tuning whose warm-up keeps its step at a millionth
      train static-stack-source-w08 finetune --from "$out/static-stack-source/checkpoint.ckpt" --world "$worlds/simple.json" --source-weight 0.8 --lr-warmup 1000000 --steps 1024 --seed 1 --actor-threads 1 --learner-threads 1
      asl_json "$out/eval_static-stack-source-w08-simple.json" eval --policy "$out/static-stack-source-w08/checkpoint.ckpt" --world "$worlds/simple.json" --episodes 20
      finetune_pair static-stack-source static-stack-ft-sp08 4 --source-weight 0.8
      variant_figures transfer_shrink_stack "fine-tuned from the source blended (weight 0.8) or as it is, and from scratch" \
        "static-stack-ft-sp08-4m=fine-tuned, source weight 0.8" "static-stack-ft-4m=fine-tuned, source as it is" "moving-stack-scratch-4m=from scratch" ;;
    transfer-static-stack-seed3 | transfer-static-stack-seed4 | transfer-static-stack-seed5 | transfer-static-stack-seed6 | transfer-static-stack-seed7)
      # after transfer-static-stack: its seed-1 fine-tuning and transfer-moving-stack's seed-1
      # run from scratch, both on training seed 3 (or 4, 5, 6, 7), side by side: more draws of the pair
      seed=${stage##*-seed}
      train "static-stack-ft-seed$seed-4m" finetune --from "$out/static-stack-source/checkpoint.ckpt" --lr-warmup 100 --steps 4000000 "${pair_flags[@]}" --seed "$seed" &
      lane=$!
      train "moving-stack-scratch-seed$seed-4m" train --algo rppo "${obs[@]}" --camera-fov 87 --frame-stack 3 --steps 4000000 "${pair_flags[@]}" --seed "$seed"
      wait $lane
      evaluate_kept_twice "$worlds/complex.json" "static-stack-ft-seed$seed-4m" "moving-stack-scratch-seed$seed-4m"
      for y in return collision; do
        "$figures" curves --out "$out/transfer_static_stack_seed${seed}_$y.png" --title "complex.json, 87-degree camera, three frames, training seed $seed: fine-tuned from simple.json vs from scratch" --y $y --window 200 \
          "$out/static-stack-ft-seed$seed-4m=fine-tuned from simple.json, 3 frames, seed $seed" "$out/moving-stack-scratch-seed$seed-4m=from scratch, 3 frames, seed $seed"
      done ;;
    transfer-gamma)
      # after transfer-static-stack: its two fine-tunings with a discount of 0.995 instead of
      # 0.99 (ppo.gamma), so that a collision also costs the next ~200 steps' rewards in the
      # values, not ~100; side by side
      finetune_pair static-stack-source static-stack-ft-g995 4 --config "$root/bench/results/configs/finetune_gamma_0.995.json"
      variant_figures transfer_gamma "fine-tuned with a discount of 0.995 or 0.99, and from scratch" \
        "static-stack-ft-g995-4m=fine-tuned, discount 0.995" "static-stack-ft-4m=fine-tuned, discount 0.99" "moving-stack-scratch-4m=from scratch" ;;
    transfer-fresh-head)
      # after transfer-static-stack: its two fine-tunings with the actor's output layer kept at
      # its fresh initialisation (--fresh net.actor.4), so that the policy starts driving
      # straight ahead on the source's features and learns its steering in complex.json (LP-FT's
      # new head, tuned with the rest from the first update); side by side
      finetune_pair static-stack-source static-stack-ft-fresh-head 4 --fresh net.actor.4
      variant_figures transfer_fresh_head "fine-tuned with the actor's output layer fresh or copied, and from scratch" \
        "static-stack-ft-fresh-head-4m=fine-tuned, fresh actor output layer" "static-stack-ft-4m=fine-tuned, copied" "moving-stack-scratch-4m=from scratch" ;;
    transfer-lp-ft)
      # after transfer-fresh-head: its two fine-tunings with the fresh output layer trained
      # alone, with the critic, for the first 100 updates (--fresh-only 100), the trunk, the
      # relational block and the copied actor layers as copied, then everything (LP-FT:
      # the head fitted to the source's features before they are tuned); side by side
      finetune_pair static-stack-source static-stack-ft-lpft 4 --fresh net.actor.4 --fresh-only 100
      variant_figures transfer_lp_ft "fine-tuned as LP-FT, with the fresh output layer trained alone first or not, and from scratch" \
        "static-stack-ft-lpft-4m=fine-tuned, LP-FT" "static-stack-ft-fresh-head-4m=fine-tuned, fresh output layer" "moving-stack-scratch-4m=from scratch" ;;
    transfer-ema | transfer-ema-seed6 | transfer-ema-seed7)
      # after transfer-static-stack: transfer-static-stack-seed5's pair (or -seed6's, -seed7's),
      # each run also keeping a moving average of its weights (--ema-decay 0.99: about the last
      # 100 updates), side by side; every kept checkpoint evaluated twice with the average
      # (RUN_checkpoint_u*) and twice with its trained weights (RUN-trained_checkpoint_u*)
      seed=5 figure=transfer_ema
      if [[ $stage == *-seed* ]]; then seed=${stage##*-seed} figure=transfer_ema_seed${stage##*-seed}; fi
      train "static-stack-ft-ema-seed$seed-4m" finetune --from "$out/static-stack-source/checkpoint.ckpt" --lr-warmup 100 --steps 4000000 --ema-decay 0.99 "${pair_flags[@]}" --seed "$seed" &
      lane=$!
      train "moving-stack-scratch-ema-seed$seed-4m" train --algo rppo "${obs[@]}" --camera-fov 87 --frame-stack 3 --steps 4000000 --ema-decay 0.99 "${pair_flags[@]}" --seed "$seed"
      wait $lane
      for run in "static-stack-ft-ema-seed$seed-4m" "moving-stack-scratch-ema-seed$seed-4m"; do
        for ckpt in "$out/$run"/checkpoint_u*.ckpt; do
          evaluate_twice "$ckpt" "$worlds/complex.json" "${run}_$(basename "$ckpt" .ckpt)" --ema
          evaluate_twice "$ckpt" "$worlds/complex.json" "${run}-trained_$(basename "$ckpt" .ckpt)"
        done
      done
      for y in return collision; do
        "$figures" curves --out "$out/${figure}_$y.png" --title "complex.json, three frames, training seed $seed, runs keeping a moving average of their weights, in training" --y $y --window 200 \
          "$out/static-stack-ft-ema-seed$seed-4m=fine-tuned from simple.json, 3 frames, seed $seed" "$out/moving-stack-scratch-ema-seed$seed-4m=from scratch, 3 frames, seed $seed"
      done ;;
    transfer-ranges | transfer-ranges-history)
      # beyond the paper's camera-only observation: transfer-static-stack's recipe with the
      # lidar's nearest range in each of 16 sectors around the robot added to the state
      # (--range-sectors 16, scaled by 2 m), since three in four of that recipe's collisions
      # reach the robot from outside its camera's view. The source on simple.json (1M steps)
      # beside the run from scratch on complex.json, then the source's fine-tuning on
      # complex.json beside it (warm-up, seed 1, 4M-step budget); every kept checkpoint
      # evaluated twice. transfer-ranges-history: the same with the sectors of the last three
      # scans (--range-history 3), so that the state says which way a column moves
      ranges=("${sectors_obs[@]}") name=ranges figure=transfer_ranges label="16 lidar sectors"
      if [[ $stage == *-history ]]; then
        ranges+=(--range-history 3) name=history figure=transfer_ranges_history label="16 lidar sectors of 3 scans"
      fi
      train "$name-scratch-4m" train --algo rppo "${obs[@]}" "${ranges[@]}" --steps 4000000 "${stack_pair[@]}" &
      lane=$!
      train "$name-source" train --world "$worlds/simple.json" --algo rppo "${obs[@]}" "${ranges[@]}" --steps 1000000 --seed 1 --actor-threads 1 --learner-threads 1 --keep-checkpoints 245
      evaluate_source "$name-source" "$worlds/simple.json"
      train "$name-ft-4m" finetune --from "$out/$name-source/checkpoint.ckpt" --lr-warmup 100 --steps 4000000 "${stack_pair[@]}"
      wait $lane
      evaluate_kept_twice "$worlds/complex.json" "$name-ft-4m" "$name-scratch-4m"
      for y in return collision; do
        "$figures" curves --out "$out/${figure}_$y.png" --title "complex.json, three frames and $label: fine-tuned from simple.json vs from scratch" --y $y --window 200 \
          "$out/$name-ft-4m=fine-tuned from simple.json, lidar sectors" "$out/$name-scratch-4m=from scratch, lidar sectors"
      done ;;
    transfer-ranges-history-moving)
      # after transfer-ranges-history: a source with the sectors of the last three scans that
      # has seen columns move (simple_moving.json, 1M steps), so that what the history says
      # about a moving column is learned before complex.json; fine-tuned like
      # transfer-ranges-history's source and compared with that stage's run from scratch
      ranges=("${sectors_obs[@]}" --range-history 3)
      train history-moving-source train --world "$worlds/simple_moving.json" --algo rppo "${obs[@]}" "${ranges[@]}" --steps 1000000 --seed 1 --actor-threads 1 --learner-threads 1 --keep-checkpoints 245
      evaluate_source history-moving-source "$worlds/simple_moving.json"
      asl_json "$out/eval_history-moving-source-simple.json" eval --policy "$out/history-moving-source/checkpoint.ckpt" --world "$worlds/simple.json" --episodes 20
      train history-moving-ft-4m finetune --from "$out/history-moving-source/checkpoint.ckpt" --lr-warmup 100 --steps 4000000 "${stack_pair[@]}"
      evaluate_kept_twice "$worlds/complex.json" history-moving-ft-4m
      for y in return collision; do
        "$figures" curves --out "$out/transfer_ranges_history_moving_$y.png" --title "complex.json, three frames and 16 lidar sectors of 3 scans: fine-tuned from simple_moving.json or simple.json, and from scratch" --y $y --window 200 \
          "$out/history-moving-ft-4m=fine-tuned from simple_moving.json" "$out/history-ft-4m=fine-tuned from simple.json" "$out/history-scratch-4m=from scratch"
      done ;;
    transfer-ranges-history-bounded | transfer-ranges-history-bounded-2m)
      # after transfer-ranges-history and transfer-ranges-history-seed2, -seed3 and -seed4: the
      # history source trained with the action bound's penalty (--action-bound 1) that every
      # fine-tuning adds, so that fine-tuning keeps the source's loss and starts with its
      # action means inside the clip range; fine-tuned on training seeds 1 and 4 side by
      # side, then 2 and 3, each compared with that seed's run from scratch of the earlier
      # stages. -2m (after transfer-ranges-history-bounded): the same source on a 2M-step
      # budget, as the 1M-step one ends at 15 % collisions on simple.json, compared with the
      # 1M-step source's fine-tunings instead of those from the source without the bound
      ranges=("${sectors_obs[@]}" --range-history 3)
      name=history-bounded source_steps=1000000 figure=transfer_ranges_history_bounded
      this_label="fine-tuned from the bounded source" title="a source with or without the bound"
      if [[ $stage == *-2m ]]; then
        name=history-bounded-2m source_steps=2000000 figure+=_2m
        this_label="fine-tuned from the 2M-step bounded source" title="a bounded source of 2M or 1M steps"
      fi
      train "$name-source" train --world "$worlds/simple.json" --algo rppo "${obs[@]}" "${ranges[@]}" --action-bound 1 --steps "$source_steps" --seed 1 --actor-threads 1 --learner-threads 1 --keep-checkpoints 245
      evaluate_source "$name-source" "$worlds/simple.json"
      for seeds in "1 4" "2 3"; do
        read -r seed_a seed_b <<< "$seeds"
        train "$name-ft-seed$seed_a-4m" finetune --from "$out/$name-source/checkpoint.ckpt" --lr-warmup 100 --steps 4000000 "${pair_flags[@]}" --seed "$seed_a" &
        lane=$!
        train "$name-ft-seed$seed_b-4m" finetune --from "$out/$name-source/checkpoint.ckpt" --lr-warmup 100 --steps 4000000 "${pair_flags[@]}" --seed "$seed_b"
        wait $lane
      done
      evaluate_kept_twice "$worlds/complex.json" "$name-ft-seed1-4m" "$name-ft-seed2-4m" "$name-ft-seed3-4m" "$name-ft-seed4-4m"
      for seed in 1 2 3 4; do
        other=$(history_run ft "$seed") other_label="fine-tuned from the source without the bound" scratch=$(history_run scratch "$seed")
        [[ $stage == *-2m ]] && other=history-bounded-ft-seed$seed-4m other_label="fine-tuned from the 1M-step bounded source"
        for y in return collision; do
          "$figures" curves --out "$out/${figure}_seed${seed}_$y.png" --title "complex.json, 16 sectors of 3 scans, training seed $seed: fine-tuned from $title, and from scratch" --y $y --window 200 \
            "$out/$name-ft-seed$seed-4m=$this_label" "$out/$other=$other_label" "$out/$scratch=from scratch"
        done
      done ;;
    transfer-ranges-history-bounded-2m-rc20)
      # after transfer-ranges-history-bounded-2m: its source fine-tuned with one change each,
      # compared with that stage's fine-tunings and the runs from scratch of the earlier
      # stages: a doubled collision penalty for the fine-tuning (--collision-reward -20; a
      # return without collision does not include it, so the level is measured as before) on
      # training seeds 1 to 4, and on seed 2 a 2M-step budget instead of 4M (the learning rate
      # and the clip range decay over 2M steps), two runs side by side
      source=$out/history-bounded-2m-source/checkpoint.ckpt
      rc20=(finetune --from "$source" --lr-warmup 100 --steps 4000000 "${pair_flags[@]}" --collision-reward -20)
      for seed in 2 3; do
        train "history-bounded-2m-ft-rc20-seed$seed-4m" "${rc20[@]}" --seed "$seed"
      done &
      lane=$!
      train history-bounded-2m-ft-seed2-2m finetune --from "$source" --lr-warmup 100 --steps 2000000 "${pair_flags[@]}" --seed 2
      for seed in 4 1; do
        train "history-bounded-2m-ft-rc20-seed$seed-4m" "${rc20[@]}" --seed "$seed"
      done
      wait $lane
      evaluate_kept_twice "$worlds/complex.json" history-bounded-2m-ft-rc20-seed{1,2,3,4}-4m history-bounded-2m-ft-seed2-2m
      for seed in 1 2 3 4; do
        scratch=$(history_run scratch "$seed")
        curves=("$out/history-bounded-2m-ft-rc20-seed$seed-4m=fine-tuned, r_c -20" "$out/history-bounded-2m-ft-seed$seed-4m=fine-tuned")
        [[ $seed == 2 ]] && curves+=("$out/history-bounded-2m-ft-seed2-2m=fine-tuned, 2M-step budget")
        for y in return collision; do
          "$figures" curves --out "$out/transfer_ranges_history_bounded_2m_rc20_seed${seed}_$y.png" --title "complex.json, 16 sectors of 3 scans, training seed $seed: the 2M-step bounded source fine-tuned" --y $y --window 200 \
            "${curves[@]}" "$out/$scratch=from scratch"
        done
      done ;;
    transfer-ranges-seed2 | transfer-ranges-seed3 | transfer-ranges-history-seed2 | transfer-ranges-history-seed3 | transfer-ranges-history-seed4 | transfer-ranges-history-nobound-seed4)
      # after transfer-ranges (or transfer-ranges-history): its fine-tuning from the same source
      # and its run from scratch, both on training seed 2 (or 3, or for the history 4), side by
      # side: another draw of the pair. -nobound-: both runs without the action bound's penalty
      # (--action-bound 0, the paper's loss and the source's), whose pull on the source's
      # action means, far outside the clip range, ends nearly every episode of the fine-tuning's
      # first 50k steps in a collision
      seed=${stage##*-seed}
      ranges=("${sectors_obs[@]}") name=ranges figure=transfer_ranges label="16 lidar sectors"
      if [[ $stage == *-history-* ]]; then
        ranges+=(--range-history 3) name=history figure=transfer_ranges_history label="16 lidar sectors of 3 scans"
      fi
      flags=("${pair_flags[@]}") variant=""
      if [[ $stage == *-nobound-* ]]; then
        for i in "${!flags[@]}"; do [[ ${flags[i]} == --action-bound ]] && flags[i + 1]=0; done
        variant=nobound- figure+=_nobound label+=", no action bound"
      fi
      ft="$name-ft-${variant}seed$seed-4m" scratch="$name-scratch-${variant}seed$seed-4m"
      train "$ft" finetune --from "$out/$name-source/checkpoint.ckpt" --lr-warmup 100 --steps 4000000 "${flags[@]}" --seed "$seed" &
      lane=$!
      train "$scratch" train --algo rppo "${obs[@]}" "${ranges[@]}" --steps 4000000 "${flags[@]}" --seed "$seed"
      wait $lane
      evaluate_kept_twice "$worlds/complex.json" "$ft" "$scratch"
      for y in return collision; do
        "$figures" curves --out "$out/${figure}_seed${seed}_$y.png" --title "complex.json, three frames and $label, training seed $seed: fine-tuned from simple.json vs from scratch" --y $y --window 200 \
          "$out/$ft=fine-tuned from simple.json, lidar sectors, seed $seed" "$out/$scratch=from scratch, lidar sectors, seed $seed"
      done ;;
    algos-complex)
      # PPO and D3QN from scratch on complex.json with transfer-4m's budget and recipe, beside
      # its RPPO from scratch; every 245th update's checkpoint kept and evaluated on the 100
      # episodes of seed 3000
      train complex-ppo-4m train --world "$worlds/complex.json" --algo ppo "${obs[@]}" --action-bound 1 --steps 4000000 --seed 1 --actor-threads 1 --learner-threads 1 --keep-checkpoints 245 &
      ppo=$!
      train complex-d3qn-4m train --world "$worlds/complex.json" --algo d3qn "${obs[@]}" --steps 4000000 --seed 1 --actor-threads 1 --learner-threads 1 --keep-checkpoints 245
      wait $ppo
      for run in complex-ppo-4m complex-d3qn-4m; do
        for ckpt in "$out/$run"/checkpoint_u*.ckpt "$out/$run/checkpoint.ckpt"; do
          asl_json "$out/eval100_${run}_$(basename "$ckpt" .ckpt).json" eval --policy "$ckpt" --world "$worlds/complex.json" --episodes 100 --seed 3000
        done
      done
      for y in return collision; do
        "$figures" curves --out "$out/complex_algos_$y.png" --title "complex.json from scratch: RPPO, PPO, D3QN" --y $y --window 200 \
          "$out/complex-scratch-4m=RPPO" "$out/complex-ppo-4m=PPO" "$out/complex-d3qn-4m=D3QN"
      done ;;
    table2-loops)
      # Table 2's runs trained with a simple-rotation detector that also catches the loops
      # the default lets through (30 s window, 4 m extent, r_s -0.5), evaluated on eq. (2)
      # with the default detector, as every Table 2 row: RPPO and PPO on seeds 1-6, then
      # D3QN on seed 1 (~70 minutes on 2 cores)
      table2_lane loops "$loops_train" "$loops_eval" rppo-1 rppo-2 rppo-3 rppo-4 rppo-5 rppo-6 d3qn-1 &
      lane_a=$!
      table2_lane loops "$loops_train" "$loops_eval" ppo-1 ppo-2 ppo-3 ppo-4 ppo-5 ppo-6
      wait $lane_a ;;
    table2-reuse)
      # Table 2's RPPO and PPO with 8 minibatches of 256 per update instead of 4: each sample
      # is learned from twice on average, as D3QN's batch of 64 every 32 steps does; seeds
      # 1-6, two lanes side by side (~95 minutes on 2 cores), evaluated like table2-seeds
      reuse="--config $root/bench/results/configs/ppo_minibatches8.json"
      table2_lane reuse "$reuse" "" rppo-1 rppo-2 rppo-3 rppo-4 rppo-5 rppo-6 &
      lane_a=$!
      table2_lane reuse "$reuse" "" ppo-1 ppo-2 ppo-3 ppo-4 ppo-5 ppo-6
      wait $lane_a
      # the curves of seed 1, beside table2-seeds' D3QN of seed 1
      "$figures" curves --out "$out/fig12_reuse_returns.png" --title "Episode return on simple.json (PPO variants: 8 minibatches per update; seed 1)" --window 100 --max-x $table2_steps \
        "$out/reuse-rppo-s1=RPPO" "$out/reuse-ppo-s1=PPO" "$out/simple-d3qn-s1=D3QN"
      "$figures" curves --out "$out/fig13_reuse_avg_reward.png" --title "Average instantaneous reward on simple.json (PPO variants: 8 minibatches; seed 1)" --y avg_reward --window 100 --max-x $table2_steps \
        "$out/reuse-rppo-s1=RPPO" "$out/reuse-ppo-s1=PPO" "$out/simple-d3qn-s1=D3QN" ;;
    circling)
      # the one-seed attempts at the Table 2 budget to make PPO and RPPO stop circling, each
      # evaluated on eq. (2) with the default detector (~35 minutes on 2 cores; the wide
      # detector with r_s -0.5 is table2-loops' seed 1): the wide detector with r_s -2; a
      # smaller initial action noise (log-std -1.0 and -1.6 instead of -0.5); new-ground
      # shaping of 0.1 per new 0.5 m square, for RPPO and PPO
      # first (after table2-seeds) one 100 s episode of each seed-1 policy, for the figures
      for algo in rppo ppo d3qn; do
        asl_json "$out/circling-$algo.json" explore --guidance none --world "$worlds/simple.json" --policy "$out/simple-$algo-s1/checkpoint.ckpt" --seconds 100 --patience 1000 --seed 5 --out "$out/circling-$algo"
        cp "$out/circling-$algo/map.png" "$out/circling_${algo}_simple.png"
      done
      asl_json "$out/circling-shipped-complex.json" explore --guidance none --world "$worlds/complex.json" --policy "$root/assets/policies/rppo_simple_to_complex.ckpt" --seconds 100 --patience 1000 --seed 5 --out "$out/circling-shipped-complex"
      cp "$out/circling-shipped-complex/map.png" "$out/circling_shipped_complex.png"
      configs="$root/bench/results/configs"
      table2_lane loops-r2 "--spin-window 30 --spin-extent 4 --spin-reward -2" "$loops_eval" rppo-1 &
      lane_a=$!
      table2_lane logstd1.0 "--config $configs/initial_log_std_minus1.0.json" "$loops_eval" rppo-1
      wait $lane_a
      table2_lane logstd1.6 "--config $configs/initial_log_std_minus1.6.json" "$loops_eval" rppo-1 &
      lane_a=$!
      table2_lane ground0.1 "--new-ground-reward 0.1" "$loops_eval" rppo-1 ppo-1
      wait $lane_a ;;
    table2-seeds)
      # Table 2 on six training seeds: RPPO, PPO and D3QN on simple.json with the Table 2
      # budget (each its own 512k-step schedule), seeds 1-6, two lanes side by side with one
      # actor and one learner thread per run; each final checkpoint is evaluated on the 20
      # episodes of seed 1000 (Table 2's) and on the 100 episodes of seed 3000
      table2_lane simple "" "" rppo-1 ppo-1 rppo-2 ppo-2 rppo-3 ppo-3 rppo-4 ppo-4 rppo-5 ppo-5 rppo-6 ppo-6 &
      lane_a=$!
      table2_lane simple "" "" d3qn-1 d3qn-2 d3qn-3 d3qn-4 d3qn-5 d3qn-6
      wait $lane_a ;;
    transfer-lr)
      # transfer-4m's fine-tuning with half the learning rate, a 2M-step budget, every 122nd
      # update's checkpoint kept and evaluated on the 100 episodes of seed 3000
      train complex-ft-lrhalf finetune --from "$out/simple-rppo-2m/checkpoint.ckpt" --world "$worlds/complex.json" --config "$root/bench/results/configs/finetune_lr_half.json" --action-bound 1 --steps 2000000 --seed 1 --actor-threads 1 --learner-threads 1 --keep-checkpoints 122
      for ckpt in "$out/complex-ft-lrhalf"/checkpoint_u*.ckpt "$out/complex-ft-lrhalf/checkpoint.ckpt"; do
        asl_json "$out/eval100_complex-ft-lrhalf_$(basename "$ckpt" .ckpt).json" eval --policy "$ckpt" --world "$worlds/complex.json" --episodes 100 --seed 3000
      done ;;
    finetune-freeze)
      train complex-finetune-f100 finetune --from "$out/simple-rppo/checkpoint.ckpt" --freeze-trunk 100 --world "$worlds/complex.json" --steps $finetune_steps --seed 1
      asl_json "$out/eval_complex-finetune-f100.json" eval --policy "$out/complex-finetune-f100/checkpoint.ckpt" --world "$worlds/complex.json" --episodes 20 ;;
    scratch-complex)
      train complex-scratch train --world "$worlds/complex.json" --algo rppo "${obs[@]}" --steps $finetune_steps --seed 1 ;;
    eval)
      for ckpt in simple-rppo/checkpoint.ckpt simple-rppo/checkpoint_512k.ckpt simple-ppo/checkpoint.ckpt simple-d3qn/checkpoint.ckpt simple-conv/checkpoint.ckpt; do
        [[ -f "$out/$ckpt" ]] || continue
        asl_json "$out/eval_${ckpt//\//_}.json" eval --policy "$out/$ckpt" --world "$worlds/simple.json" --episodes 20
      done
      for run in complex-finetune complex-scratch; do
        [[ -f "$out/$run/checkpoint.ckpt" ]] || continue
        asl_json "$out/eval_$run.json" eval --policy "$out/$run/checkpoint.ckpt" --world "$worlds/complex.json" --episodes 20
      done ;;
    explore)
      # the shipped policy (export) in the three worlds: the hybrid and the policy alone on seed
      # 1, then the hybrid on seeds 2-20 of unknown.json and 2-5 of complex.json, and the policy
      # alone on seeds 2-5 of unknown.json
      policy="$out/rppo_simple_to_complex.ckpt"
      for world in simple complex unknown; do
        asl_json "$out/explore_$world.json" explore --world "$worlds/$world.json" --policy "$policy" --seconds 300 --seed 1 --out "$out/explore_$world"
        asl_json "$out/explore_${world}_alone.json" explore --guidance none --world "$worlds/$world.json" --policy "$policy" --seconds 300 --seed 1 --out "$out/explore_${world}_alone"
      done
      for seed in $(seq 2 20); do
        asl_json "$out/explore_unknown_s$seed.json" explore --world "$worlds/unknown.json" --policy "$policy" --seconds 300 --seed "$seed" --out "$out/explore_unknown_s$seed"
      done
      for seed in 2 3 4 5; do
        asl_json "$out/explore_complex_s$seed.json" explore --world "$worlds/complex.json" --policy "$policy" --seconds 300 --seed $seed --out "$out/explore_complex_s$seed"
        asl_json "$out/explore_unknown_alone_s$seed.json" explore --guidance none --world "$worlds/unknown.json" --policy "$policy" --seconds 300 --seed $seed --out "$out/explore_unknown_alone_s$seed"
      done ;;
    figures)
      "$figures" curves --out "$out/fig11_returns.png" --title "Episode return: separable vs conventional 3x3 conv" --window 100 --max-x $table2_steps \
        "$out/simple-rppo=RPPO (separable)" "$out/simple-conv=conv (conventional)"
      "$figures" curves --out "$out/fig12_returns.png" --title "Episode return on simple.json" --window 100 --max-x $table2_steps \
        "$out/simple-rppo=RPPO" "$out/simple-ppo=PPO" "$out/simple-d3qn=D3QN"
      "$figures" curves --out "$out/fig13_avg_reward.png" --title "Average instantaneous reward on simple.json" --y avg_reward --window 100 --max-x $table2_steps \
        "$out/simple-rppo=RPPO" "$out/simple-ppo=PPO" "$out/simple-d3qn=D3QN"
      "$figures" curves --out "$out/rppo_simple_return.png" --window 100 "$out/simple-rppo=RPPO"
      "$figures" curves --out "$out/rppo_simple_collision.png" --y collision --window 100 "$out/simple-rppo=RPPO"
      for y in return collision; do
        "$figures" curves --out "$out/transfer_complex_$y.png" --title "complex.json: fine-tuned from simple.json vs from scratch" --y $y --window 100 \
          "$out/complex-finetune=RPPO fine-tuned" "$out/complex-scratch=RPPO from scratch"
      done
      for world in simple complex unknown; do
        "$figures" velocities --out "$out/explore_${world}_velocities.png" --title "Velocities, $world.json" "$out/explore_$world"
        cp "$out/explore_$world/map.png" "$out/explore_${world}_map.png"
      done ;;
    export)
      # the shipped policy: the final checkpoint of the 4M-step fine-tuning run (transfer-4m)
      # without its optimiser state
      "$asl" export-policy --from "$out/complex-ft-4m/checkpoint.ckpt" --out "$out/rppo_simple_to_complex.ckpt" --json ;;
    *) echo "unknown stage $stage" >&2; exit 2 ;;
  esac
done
