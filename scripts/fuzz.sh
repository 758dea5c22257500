#!/usr/bin/env bash
# A fuzzing campaign: builds the sanitize preset (clang; ASan + UBSan + coverage on every
# library), runs fuzz_TARGET for MINUTES from its committed corpus, minimizes the corpus with
# what the campaign found into tests/fuzz/corpus/TARGET, keeps crashes in
# tests/fuzz/crashes/TARGET and appends the campaign's figures (executions, exec/s, coverage,
# findings) to bench/fuzz/results.tsv. Two campaigns at a time fill a 2-core machine.
# usage: scripts/fuzz.sh TARGET MINUTES [extra libFuzzer flags]
set -euo pipefail
cd "$(dirname "$0")/.."
target=${1:?usage: scripts/fuzz.sh TARGET MINUTES}
minutes=${2:?usage: scripts/fuzz.sh TARGET MINUTES}
shift 2
if [ ! -f build/sanitize/build.ninja ]; then cmake --preset sanitize >/dev/null; fi
cmake --build build/sanitize --target "fuzz_$target"
bin=build/sanitize/tests/fuzz/fuzz_$target
corpus=tests/fuzz/corpus/$target
crashes=tests/fuzz/crashes/$target
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
mkdir -p "$crashes" bench/fuzz
log=$work/log
status=0
mkdir -p "$work/found"
"$bin" -max_total_time=$((minutes * 60)) -timeout=20 -rss_limit_mb=4096 -print_final_stats=1 \
  -artifact_prefix="$crashes/" "$@" "$work/found" "$corpus" >"$log" 2>&1 || status=$?
# The committed corpus becomes the smallest set of old and new inputs that keeps every feature
# edge covered (libFuzzer's merge into an empty directory, hit counts ignored); the rest goes.
minimal=$work/minimal
mkdir -p "$minimal"
if "$bin" -merge=1 -use_counters=0 "$minimal" "$corpus" "$work/found" >/dev/null 2>&1 && [ -n "$(ls "$minimal")" ]; then
  rm -f "$corpus"/*
  cp "$minimal"/* "$corpus"/
fi
execs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log" | tail -1)
speed=$(sed -n 's/^stat::average_exec_per_sec: *//p' "$log" | tail -1)
cov=$(grep -o 'cov: [0-9]*' "$log" | tail -1 | cut -d' ' -f2)
findings=$(ls "$crashes" | wc -l)
printf '%s\t%s\t%s min\t%s execs\t%s exec/s\tcov %s\t%s findings\texit %s\n' \
  "$(date -u +%Y-%m-%dT%H:%MZ)" "$target" "$minutes" "${execs:-?}" "${speed:-?}" "${cov:-?}" \
  "$findings" "$status" | tee -a bench/fuzz/results.tsv
if [ "$status" -ne 0 ]; then tail -60 "$log"; fi
exit "$status"
