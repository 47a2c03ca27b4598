#!/usr/bin/env bash
# Runs a libFuzzer target for a while on its corpus (kept between runs in the build folder)
# and states the executions and the findings; fails on a finding, leaving the input that
# triggered it next to the corpus.
#   run_fuzz.sh FUZZER SECONDS CORPUS_DIR [TURNER]   (TURNER: make a model blob as the seed)
set -euo pipefail
fuzzer="$1" seconds="$2" corpus="$3" turner="${4:-}"
mkdir -p "$corpus"
if [[ -n "$turner" && -z "$(ls -A "$corpus")" ]]; then
  work=$(mktemp -d)
  trap 'rm -rf "$work"' EXIT
  "$turner" train --synthetic --completion-times 1 --layers 1 --units 4 --batch 20 --feedback-warmup 1 --epochs 1 \
    --out "$work/run" >/dev/null 2>&1
  "$turner" quantize "$work/run/model-float.tmb" --synthetic --completion-times 1 --out "$work/m.tmb" >/dev/null 2>&1
  # First byte: 0 parses the blob as it is, 1 lets the target seal it (blob_parser_fuzz.cpp).
  for mode in 0 1; do
    { printf "\\x0$mode"; cat "$work/m.tmb"; } >"$corpus/seed-int8-$mode"
    { printf "\\x0$mode"; cat "$work/run/model-float.tmb"; } >"$corpus/seed-float-$mode"
  done
fi
log="$corpus.log"
set +e
"$fuzzer" -max_total_time="$seconds" -print_final_stats=1 -max_len=65536 -timeout=10 \
  -artifact_prefix="$corpus-finding-" "$corpus" >"$log" 2>&1
status=$?
set -e
runs=$(grep -oP 'stat::number_of_executed_units: \K[0-9]+' "$log" || echo 0)
inputs=$(ls "$corpus" | wc -l)
if [[ $status -ne 0 ]]; then
  grep -E "ERROR|SUMMARY|Test unit written" "$log" | head -5
  echo "$(basename "$fuzzer"): FINDING after $runs executions (corpus $inputs inputs): see $log"
  exit 1
fi
echo "$(basename "$fuzzer"): $runs executions in $seconds s, corpus $inputs inputs, no findings (no crash, leak, sanitizer report or timeout)"
