#!/usr/bin/env bash
# Times `make test` (.ci/run) as CI sees it: on a fresh clone of this repository's HEAD with an
# empty ccache (clean), then after a one-line change to a Release-only file and to a reader that
# both trees build (incremental, ccache warm). Not part of `make bench`: it takes ~15 min and
# both cores. Usage: bench/ci_time.sh [WORK_DIR]   (default: a new folder under /tmp)
set -euo pipefail
repo=$(cd "$(dirname "$0")/.." && pwd)
work=${1:-$(mktemp -d /tmp/fogcal-ci-time.XXXXXX)}
mkdir -p "$work"
[ -e "$work/main" ] && { echo "ci_time: $work/main exists; give an empty WORK_DIR"; exit 2; }
git clone -q "$repo" "$work/main"
# The tests that read ../shared find it beside the clone, as in the repository's own checkout.
[ -e "$repo/../shared" ] && ln -sfn "$(cd "$repo/../shared" && pwd)" "$work/shared"
export CCACHE_DIR=$work/ccache
cd "$work/main"
run() {  # label
  local start rc=0
  start=$(date +%s)
  .ci/run > "$work/$1.log" 2>&1 || rc=$?
  printf '%-28s %5d s  exit %d  (log %s)\n' "$1" $(($(date +%s) - start)) "$rc" "$work/$1.log"
  [ "$rc" -eq 0 ] || exit "$rc"
}
touch_file() {  # file: a unique one-line change
  echo "static_assert(true, \"ci_time $(date +%s%N)\");" >> "$1"
}
echo "ci_time: $(git log --oneline -1) in $work"
run clean
for f in src/report/nav_report.cpp src/io/imu_csv.cpp; do
  touch_file "$f"
  run "incremental_$(basename "$f" .cpp)"
  git checkout -q "$f"
done
