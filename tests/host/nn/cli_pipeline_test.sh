#!/usr/bin/env bash
# The model's whole path through the tool on small synthetic demonstrations: train, pause,
# resume, quantise, inspect; and the refusals a user meets (no data, an existing run, a
# damaged blob).
#   cli_pipeline_test.sh TURNER
set -euo pipefail
turner="$1"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
fail() { echo "FAIL: $*" >&2; exit 1; }
data=(--synthetic --completion-times 1)
small=(--layers 1 --units 8 --batch 20 --feedback-warmup 1)

out=$("$turner" train "${data[@]}" "${small[@]}" --out "$work/run" --epochs 3 --epochs-now 2)
grep -q "paused (resume with --resume) after 2 epochs" <<<"$out" || fail "the run did not pause after 2 epochs: $out"
[[ $(wc -l < "$work/run/loss.csv") -eq 3 ]] || fail "loss.csv should hold a header and 2 epochs"

if "$turner" train "${data[@]}" "${small[@]}" --out "$work/run" --epochs 3 2>"$work/err"; then
  fail "a second run into the same folder was accepted"
fi
grep -q "already holds a training run: pass --resume" "$work/err" || fail "unexpected refusal: $(cat "$work/err")"

out=$("$turner" train "${data[@]}" --out "$work/run" --resume)
grep -q "finished after 3 epochs" <<<"$out" || fail "the resumed run did not finish at epoch 3: $out"
[[ $(wc -l < "$work/run/loss.csv") -eq 4 ]] || fail "the resumed run lost or repeated epochs"
[[ -s "$work/run/loss.png" ]] || fail "no loss.png"

out=$("$turner" quantize "$work/run/model-float.tmb" "${data[@]}" --out "$work/model.tmb")
grep -q "self-test passed" <<<"$out" || fail "quantised blob failed its self-test: $out"
out=$("$turner" model info "$work/model.tmb")
grep -q "int8 weights" <<<"$out" || fail "model info does not show the scheme: $out"

if "$turner" train --out "$work/other" 2>"$work/err"; then fail "training without demonstrations was accepted"; fi
grep -q "no demonstrations chosen" "$work/err" || fail "unexpected refusal: $(cat "$work/err")"

printf 'corrupt' | dd of="$work/model.tmb" bs=1 seek=200 conv=notrunc status=none
if "$turner" model info "$work/model.tmb" 2>"$work/err"; then fail "a damaged blob was accepted"; fi
grep -q "model blob refused: CRC-32" "$work/err" || fail "unexpected refusal: $(cat "$work/err")"
echo "train, pause, resume, quantize, model info and refusals: all as expected"
