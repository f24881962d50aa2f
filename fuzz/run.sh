#!/usr/bin/env bash
# Runs every libFuzzer harness of build-fuzz/bin for SECONDS seconds each on a copy of its seed
# corpus (fuzz/corpus/<name>/, copied into build-fuzz/fuzz-work/<name>/corpus, which keeps what
# earlier runs found) with its dictionary; exits non-zero when any harness reports a finding
# (crash, sanitizer report, leak, timeout, out-of-memory), whose reproducer is left in
# build-fuzz/fuzz-work/<name>/. Usage: fuzz/run.sh SECONDS [BUILD_DIR] [NAME...]
set -u
seconds=${1:?usage: fuzz/run.sh SECONDS [BUILD_DIR] [NAME...]}
build=${2:-build-fuzz}
shift $(( $# >= 2 ? 2 : 1 ))
# FUZZ_ROOT: where corpus/ and dict/ are (default: this folder; fuzz/selftest uses another).
src=${FUZZ_ROOT:-$(cd "$(dirname "$0")" && pwd)}
names=("$@")
if [ ${#names[@]} -eq 0 ]; then
  for d in "$src"/corpus/*/; do names+=("$(basename "$d")"); done
fi
# Largest input per format: JSON files are small, logs get room for a few hundred samples.
max_len() {
  case $1 in
    coefficients|prior|noise_model|trajectory|mcs_scenario) echo 4096 ;;
    psins_bin) echo 8192 ;;
    *) echo 16384 ;;
  esac
}
# The harnesses write each input to a file in TMPDIR (fuzz_input.hpp). On a disk file system
# every rewrite waits on the journal and a harness idles a third of its time; in memory (tmpfs)
# a 10-s run executes about 2.4x more inputs. FUZZ_TMPDIR overrides the choice.
scratch_root=${FUZZ_TMPDIR:-}
if [ -z "$scratch_root" ] && [ -d /dev/shm ] && [ -w /dev/shm ]; then scratch_root=/dev/shm; fi
if [ -n "$scratch_root" ]; then
  TMPDIR=$(mktemp -d "$scratch_root/fogcal-fuzz.XXXXXX") || exit 1
  export TMPDIR
  trap 'rm -rf "$TMPDIR"' EXIT
fi
export ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1:allocator_may_return_null=0}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}
# FUZZ_PARALLEL harnesses run at once (default 1; `make fuzz-smoke` uses one more than cores).
parallel=${FUZZ_PARALLEL:-1}
run_one() {  # name -> $work/rc, $work/last.log
  local name=$1 bin=$build/bin/fuzz_$1 work=$build/fuzz-work/$1
  mkdir -p "$work/corpus"
  rm -f "$work/rc"
  [ -x "$bin" ] || { echo "fuzz: $bin missing (make fuzz-build)"; echo 127 > "$work/rc"; return; }
  cp -n "$src/corpus/$name"/* "$work/corpus/" 2>/dev/null
  echo "fuzz: $name for ${seconds}s"
  nice "$bin" "$work/corpus" -dict="$src/dict/$name.dict" -max_len="$(max_len "$name")" \
    -max_total_time="$seconds" -timeout=20 -rss_limit_mb=2048 -print_final_stats=1 \
    -artifact_prefix="$work/" > "$work/last.log" 2>&1
  echo $? > "$work/rc"
}
for name in "${names[@]}"; do
  while [ "$(jobs -rp | wc -l)" -ge "$parallel" ]; do wait -n; done
  run_one "$name" &
done
wait
failed=()
summary=()
for name in "${names[@]}"; do
  work=$build/fuzz-work/$name
  log=$work/last.log
  rc=$(cat "$work/rc" 2>/dev/null || echo 127)
  execs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log" 2>/dev/null | tail -1)
  summary+=("$(printf '%-16s %10s executions  exit %d' "$name" "${execs:-?}" "$rc")")
  if [ "$rc" -ne 0 ]; then
    failed+=("$name")
    echo "fuzz: $name FOUND something (exit $rc), log $log:"
    grep -E "ERROR|SUMMARY|runtime error|terminate|what\(\)|Test unit written" "$log" | head -20
  fi
done
printf '%s\n' "${summary[@]}"
if [ ${#failed[@]} -ne 0 ]; then
  echo "fuzz: findings or failures in: ${failed[*]}"
  exit 1
fi
echo "fuzz: no findings in ${#names[@]} harnesses"
