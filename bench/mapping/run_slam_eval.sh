#!/bin/bash
# Runs `asl slam-eval` on the three CARMEN logs with seeds 1, 2, 3 (default noise, 30 particles)
# and prints the table of docs/BENCHMARKS.md (SLAM). Usage:
#   bench/mapping/run_slam_eval.sh ASL_BINARY OUT_DIR [extra slam-eval flags...]
# Needs ../shared/datasets/carmen (see its README). Runs one evaluation at a time (one core).
set -euo pipefail
asl=${1:?path to the asl binary}
out=${2:?output folder}
shift 2
data="$(cd "$(dirname "$0")/../../.." && pwd)/shared/datasets/carmen"
mkdir -p "$out"
for log in intel csail aces; do
  for seed in 1 2 3; do
    "$asl" slam-eval --log "$data/$log-corrected.log.gz" --seed "$seed" --out "$out/${log}_$seed" \
      "$@" --json > "$out/${log}_$seed.json"
  done
done
python3 - "$out" <<'PY'
import json, statistics, sys
out = sys.argv[1]
print("| log | seed | ATE SLAM (m) | ATE odometry (m) | RPE 1 m (m) | RPE 5 m (m) | ms/scan | real time × (wall) | real time × (CPU) | peak RSS (MiB) | maps (MiB) |")
print("|---|---|---|---|---|---|---|---|---|---|---|")
for log in ["intel", "csail", "aces"]:
    rows = [json.load(open(f"{out}/{log}_{s}.json")) for s in (1, 2, 3)]
    for s, r in zip((1, 2, 3), rows):
        print(f"| {log} | {s} | {r['ate_rmse_m']:.3f} | {r['odom_ate_rmse_m']:.2f} | {r['rpe_1m_m']:.3f} | "
              f"{r['rpe_5m_m']:.3f} | {r['ms_per_scan']:.1f} | {r['realtime_factor']:.0f} | "
              f"{r['realtime_factor_cpu']:.0f} | {r['peak_rss_mb']:.0f} | {r['peak_map_mb']:.0f} |")
    print(f"| **{log} median** | | **{statistics.median(r['ate_rmse_m'] for r in rows):.3f}** | | "
          f"{statistics.median(r['rpe_1m_m'] for r in rows):.3f} | {statistics.median(r['rpe_5m_m'] for r in rows):.3f} | | | | | |")
PY
