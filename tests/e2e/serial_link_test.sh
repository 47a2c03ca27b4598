#!/usr/bin/env bash
# End to end over real pseudo-terminals with libserial, as a user would do it: the SIL device
# (turner-device --pty) and the Cortex-M4F firmware under QEMU (-serial pty). Flashes two
# models and checks that each becomes active by its identity and self-test, that a damaged
# upload is refused with the old model kept, streams 500 Hz telemetry into an episode with no
# sample lost (with the leader in teleop), switches modes (SAFE latched until idle), and checks
# the one-line errors for a missing and a busy port and for --can on a kernel without AF_CAN.
#   serial_link_test.sh TURNER TURNER_DEVICE M4F_DEVICE_IMAGE
set -euo pipefail
turner="$1" device="$2" image="$3"
source "$(dirname "$0")/common.sh"
crc_of() { "$turner" model info "$1" | grep -oP 'CRC-32 \K[0-9a-f]{8}'; }

small=(--synthetic --completion-times 1 --layers 1 --batch 20 --feedback-warmup 1 --epochs 1)
for m in a:8 b:12; do
  "$turner" train "${small[@]}" --units "${m#*:}" --out "$work/${m%:*}" >/dev/null
  "$turner" quantize "$work/${m%:*}/model-float.tmb" --synthetic --completion-times 1 --out "$work/${m%:*}.tmb" >/dev/null
done
crc_a=$(crc_of "$work/a.tmb")
crc_b=$(crc_of "$work/b.tmb")

"$device" --pty --plant mujoco >"$work/sil.out" 2>&1 &
pids+=($!)
sil=$(pty_of "$work/sil.out" 'serial link on ')
for m in a b; do
  out=$("$turner" flash "$work/$m.tmb" --serial "$sil" 2>/dev/null) || fail "flash $m: $out"
  grep -q "confirmed: the flashed model" <<<"$out" || fail "flash $m not confirmed: $out"
  grep "upload efficiency" <<<"$out"
done
"$turner" status --serial "$sil" | grep -q "CRC-32 $crc_b, .*confirmed" || fail "model b is not the active one"

cp "$work/b.tmb" "$work/damaged.tmb"
printf 'X' | dd of="$work/damaged.tmb" bs=1 seek=300 conv=notrunc status=none
cp "$work/a.tmb" "$work/damaged-a.tmb"
printf 'X' | dd of="$work/damaged-a.tmb" bs=1 seek=300 conv=notrunc status=none
if "$turner" flash "$work/damaged-a.tmb" --unchecked --serial "$sil" >/dev/null 2>"$work/err"; then
  fail "a damaged blob was accepted"
fi
grep -q "the device refused the model: model blob refused: CRC-32" "$work/err" || fail "unexpected refusal: $(cat "$work/err")"
"$turner" status --serial "$sil" | grep -q "CRC-32 $crc_b" || fail "the refused upload replaced the active model"

out=$("$turner" logs --serial "$sil" --out "$work/episode.h5" --seconds 3)
echo "$out" | tail -2
grep -qP "the device sent [1-9][0-9]+ and dropped 0; 0 lost on the link, 0 gaps" <<<"$out" || fail "samples lost: $out"
[[ -s "$work/episode.h5" ]] || fail "no episode written"

# Modes on the identified joint model: with nobody holding the leader, the MuJoCo pair sinks on
# θ6 under wrist gravity the model of eqs. (9)–(16) leaves out, until the angle limit trips SAFE.
"$device" --pty --plant model >"$work/model.out" 2>&1 &
pids+=($!)
sil=$(pty_of "$work/model.out" 'serial link on ')
out=$("$turner" logs --serial "$sil" --out "$work/teleop.h5" --seconds 1 --mode teleop)
grep -qP "recorded ([1-9][0-9]+) samples \(\1 with the leader\)" <<<"$out" || fail "teleop samples lack the leader: $out"
"$turner" mode teleop --serial "$sil" | grep -q "now in teleop" || fail "teleop not entered"
if "$turner" mode autonomous --serial "$sil" 2>"$work/err" >/dev/null; then fail "autonomous entered from teleop"; fi
grep -q "cannot go from teleop to autonomous" "$work/err" || fail "unexpected: $(cat "$work/err")"
"$turner" mode safe --serial "$sil" >/dev/null
if "$turner" mode teleop --serial "$sil" 2>"$work/err" >/dev/null; then fail "SAFE was left for teleop"; fi
grep -q "latched in SAFE (commanded by the host)" "$work/err" || fail "unexpected: $(cat "$work/err")"
"$turner" mode idle --serial "$sil" | grep -q "now in idle" || fail "idle did not clear SAFE"

# Line-buffered, so that "recording" shows once the logger holds the port.
stdbuf -oL "$turner" logs --serial "$sil" --out "$work/hold.h5" --seconds 2 >"$work/hold.out" &
holder=$!
wait_for "$work/hold.out" "recording"
if "$turner" status --serial "$sil" 2>"$work/err" >/dev/null; then fail "a busy port was opened"; fi
grep -q "is busy: another program holds it" "$work/err" || fail "unexpected error: $(cat "$work/err")"
[[ $(wc -l <"$work/err") -eq 1 ]] || fail "not one line: $(cat "$work/err")"
wait "$holder"
set +e
"$turner" status --serial /dev/pts/9999 2>"$work/err"
status=$?
set -e
[[ $status -ne 0 && $(wc -l <"$work/err") -eq 1 ]] || fail "missing port: status $status, $(cat "$work/err")"
grep -q "no serial device at /dev/pts/9999" "$work/err" || fail "unexpected error: $(cat "$work/err")"

# This machine's kernel may lack AF_CAN (the SocketCAN VM test covers CAN itself); either way
# --can gives one line saying what to check.
set +e
"$turner" status --can turnercan0 2>"$work/err"
status=$?
set -e
[[ $status -ne 0 && $(wc -l <"$work/err") -eq 1 ]] || fail "CAN error: status $status, $(cat "$work/err")"
grep -qE "this kernel has no SocketCAN \(AF_CAN\)|no CAN interface 'turnercan0'" "$work/err" || fail "unexpected: $(cat "$work/err")"
cat "$work/err"

qemu-system-arm -M mps2-an386 -nographic -monitor none -serial pty -semihosting-config enable=on,target=native \
  -kernel "$image" >"$work/qemu.out" 2>&1 &
pids+=($!)
m4=$(pty_of "$work/qemu.out" 'char device redirected to ')
out=$("$turner" flash "$work/a.tmb" --serial "$m4" 2>/dev/null) || fail "flash to the M4F: $out"
grep -q "confirmed: the flashed model" <<<"$out" || fail "M4F flash not confirmed: $out"
grep "upload efficiency" <<<"$out"
"$turner" status --serial "$m4" | grep -q "Cortex-M4F" || fail "the QEMU device is not a Cortex-M4F"
"$turner" status --serial "$m4" | grep -q "CRC-32 $crc_a, .*confirmed" || fail "model a is not active on the M4F"
out=$("$turner" logs --serial "$m4" --out "$work/m4.h5" --seconds 1)
grep -qP "dropped 0; 0 lost on the link" <<<"$out" || fail "M4F samples lost: $out"
echo "SIL and Cortex-M4F over pseudo-terminals: flash, identity, refusal, logs and port errors as expected"
