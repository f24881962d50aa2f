#!/usr/bin/env bash
# Timed CLI run of `fogcal calibrate` (issue 10 target: <= 2 s on one core, reading included):
# simulates the default hand-rotated schedule (24 cube attitudes by 90 deg turns, 300 s dwells
# at 100 Hz: ~2.0 h, ~0.73 M samples of gyro + accelerometer) into a temporary folder as a
# PSINS float64 binary log and as a samples CSV, then times one calibration of each
# (all sources, the information ladder, the JSON) on one core.
#   bash bench/calibrate.timed.sh [BUILD_DIR]      (default: build)
set -euo pipefail
build=${1:-build}
fogcal="$build/bin/fogcal"
[ -x "$fogcal" ] || { echo "error: $fogcal not found (build the fogcal target first)" >&2; exit 1; }
tmp=$(mktemp -d "${TMPDIR:-/tmp}/fogcal_calbench.XXXXXX")
trap 'rm -rf "$tmp"' EXIT

"$fogcal" simulate static --samples --rotations --dwell 300 --rate 100 --seed 1 \
  --out "$tmp/rot.csv" >/dev/null
echo "samples CSV: $(($(wc -l <"$tmp/rot.csv") - 1)) samples, $(du -h "$tmp/rot.csv" | cut -f1)"

# One core: TBB and Ceres see a single CPU.
one() { taskset -c 0 "$@"; }
start=$(date +%s.%N)
one "$fogcal" calibrate "$tmp/rot.csv" --lat 45.7 --json "$tmp/c.json" >/dev/null 2>&1
end=$(date +%s.%N)
wall=$(sed -n 's/^  "wall_s": *\([^,]*\),\{0,1\}$/\1/p' "$tmp/c.json")
awk -v a="$start" -v b="$end" -v w="$wall" \
  'BEGIN { printf "calibrate samples CSV: %.3f s whole command (reading, cutting, LM, ladder, JSON); wall_s %.3f s\n", b - a, w }'
