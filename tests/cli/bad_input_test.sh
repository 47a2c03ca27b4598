#!/usr/bin/env bash
# Whatever wrong thing a user points the tools at, the answer is one line on stderr that names
# it, and an exit status from 1 to 127: never a signal, never a hang. The device commands on
# paths that are no serial port and on a CAN interface that is not there; an unknown command;
# a truncated and an empty model; a dataset whose episodes cannot be read.
#   bad_input_test.sh TURNER TURNER_DEVICE
set -uo pipefail
turner="$1"
device="$2"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cases=0
failures=0
fail() {
  echo "FAIL: $*" >&2
  failures=$((failures + 1))
}

# expect_refusal WORDS... -- COMMAND...: COMMAND fails within 10 s with a status below 128 and
# exactly one line on stderr, which holds every one of WORDS.
expect_refusal() {
  local words=()
  while [[ $1 != -- ]]; do
    words+=("$1")
    shift
  done
  shift
  cases=$((cases + 1))
  timeout -k 2 10 "$@" </dev/null >"$work/out" 2>"$work/err"
  local status=$?
  local seen="'$*' (status $status): $(cat "$work/err")"
  if [[ $status -eq 124 ]]; then
    fail "hung, stopped after 10 s: $seen"
  elif [[ $status -eq 0 ]]; then
    fail "accepted: $seen"
  elif [[ $status -ge 128 ]]; then
    fail "ended by a signal: $seen"
  elif [[ $(wc -l <"$work/err") -ne 1 ]]; then
    fail "not one line on stderr: $seen"
  else
    for w in "${words[@]}"; do grep -qF -- "$w" "$work/err" || fail "does not say '$w': $seen"; done
  fi
}

"$turner" train --synthetic --completion-times 1 --layers 1 --units 8 --batch 20 --feedback-warmup 1 --epochs 1 \
  --out "$work/run" >/dev/null 2>&1 || fail "no model to flash: turner train failed"
model="$work/run/model-float.tmb"

# The device commands are found from the help, so that a new one is not left out.
declare -A required=([status]="" [mode]="idle" [logs]="--out $work/never.h5" [flash]="$model")
link_commands=()
for c in $("$turner" --help | awk '/^Subcommands:/ { on = 1; next } on && NF { print $1 }'); do
  if "$turner" "$c" --help | grep -q -- '--serial'; then link_commands+=("$c"); fi
done
[[ " ${link_commands[*]} " == *" status "* && " ${link_commands[*]} " == *" flash "* ]] ||
  fail "the help lists no device commands: '${link_commands[*]}'"

touch "$work/regular"
mkdir "$work/folder"
declare -A serial_words=(
  [/dev/null]="/dev/null is a character device, not a serial port (a terminal device)"
  ["$work/regular"]="$work/regular is a regular file, not a serial port (a terminal device)"
  ["$work/folder"]="$work/folder is a directory, not a serial port (a terminal device)"
  ["$work/no-such-tty"]="no serial device at $work/no-such-tty"
)
# The CAN words hold on every kernel: with SocketCAN the interface is missing, without it
# AF_CAN is.
can_words="CAN interface 'nosuch0'"

for c in "${link_commands[@]}"; do
  if [[ ! -v required[$c] ]]; then
    fail "'turner $c' takes --serial: give its required arguments in this test"
    continue
  fi
  read -ra args <<<"${required[$c]}"
  for path in "${!serial_words[@]}"; do
    expect_refusal "${serial_words[$path]}" -- "$turner" "$c" "${args[@]}" --serial "$path"
  done
  expect_refusal "$can_words" -- "$turner" "$c" "${args[@]}" --can nosuch0
done

for path in "${!serial_words[@]}"; do
  expect_refusal "${serial_words[$path]}" -- "$device" --plant dynamixel --leader-bus "$path" --follower-bus "$path" \
    --pty --seconds 1
done
expect_refusal "$can_words" -- "$device" --plant model --can nosuch0 --seconds 1

expect_refusal "unknown command 'frobnicate'" "turner --help" -- "$turner" frobnicate
expect_refusal "no command given" "turner --help" -- "$turner"
expect_refusal "unknown command 'frobnicate'" "turner model --help" -- "$turner" model frobnicate

whole=$(stat -c %s "$model")
head -c 3000 "$model" >"$work/cut.tmb"
cut_words="the header declares a total size of $whole bytes but the file holds 3000 (truncated"
expect_refusal "$work/cut.tmb" "$cut_words" -- "$turner" model info "$work/cut.tmb"
expect_refusal "$work/cut.tmb" "$cut_words" -- "$turner" flash "$work/cut.tmb" --serial /dev/null

: >"$work/empty.tmb"
expect_refusal "$work/empty.tmb is empty (0 bytes), not a model blob" -- \
  "$turner" flash "$work/empty.tmb" --unchecked --serial /dev/null
grep -q "smaller" "$work/err" && fail "an empty file is told to be a smaller model: $(cat "$work/err")"

mkdir -p "$work/dataset/episodes"
entry() {
  printf '{"id":"%s","file":"episodes/%s.h5","split":"%s","source":"demonstration","object":"pancake",' "$1" "$1" "$2"
  printf '"mass_kg":0.03,"position":"center","command_x_m":0,"command_y_m":0,"command_T_s":4,"success":true,'
  printf '"completion_time_s":4,"round":0}'
}
printf '{"format":"turner-dataset","format_version":1,"episodes":[%s,%s]}\n' "$(entry damaged train)" \
  "$(entry missing validation)" >"$work/dataset/manifest.json"
echo "not HDF5" >"$work/dataset/episodes/damaged.h5"
expect_refusal "2 could not be read" "$work/dataset/episodes/damaged.h5: not an HDF5 file" \
  "no episode file at $work/dataset/episodes/missing.h5" -- \
  "$turner" train --dataset "$work/dataset" --out "$work/never" --layers 1 --units 8 --epochs 1

if ((failures > 0)); then
  echo "$failures of $cases refusals were not one clear line and a non-zero exit" >&2
  exit 1
fi
echo "$cases refusals, each one line naming what was wrong and a non-zero exit below 128"
