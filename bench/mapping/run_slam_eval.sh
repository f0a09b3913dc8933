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
print("| log | seed | ATE SLAM (m) | ATE odometry (m) | RPE 1 m (m) | RPE 5 m (m) | filter CPU (s) | ms/scan (CPU) | real time × (CPU) | real time × (wall) | peak RSS, process (MiB) | RSS growth (MiB) | maps, peak (MiB) | resamplings |")
print("|---|---|---|---|---|---|---|---|---|---|---|---|---|---|")
for log in ["intel", "csail", "aces"]:
    for s in (1, 2, 3):
        r = json.load(open(f"{out}/{log}_{s}.json"))
        rt = lambda v: f"({v:.0f})" if log == "csail" else f"{v:.0f}"
        print(f"| {log} | {s} | {r['ate_rmse_m']:.3f} | {r['odom_ate_rmse_m']:.2f} | {r['rpe_1m_m']:.3f} | {r['rpe_5m_m']:.3f} | "
              f"{r['processing_cpu_s']:.1f} | {1000*r['processing_cpu_s']/r['scans']:.1f} | {rt(r['realtime_factor_cpu'])} | {rt(r['realtime_factor'])} | "
              f"{r['peak_rss_mb']:.0f} | {r['peak_rss_growth_mb']:.0f} | {r['peak_map_mb']:.0f} | {r['resamplings']} |")
for log in ["intel", "csail", "aces"]:
    rows = [json.load(open(f"{out}/{log}_{s}.json")) for s in (1, 2, 3)]
    print(f"{log}: median ATE {statistics.median(r['ate_rmse_m'] for r in rows):.3f} m, "
          f"RPE 1 m {statistics.median(r['rpe_1m_m'] for r in rows):.3f} m")
PY
