#!/usr/bin/env bash
# The firmware on Dynamixel buses end to end, over real pseudo-terminals: `turner
# servo-emulator` serves the SIL arms' sixteen servos; the host build of the firmware
# (turner-device --plant dynamixel, libserial) sets them up, runs its 2 ms loop in real time
# and, when a servo stops answering, goes to SAFE naming it; the Cortex-M4F image under QEMU
# (buses on UART1 and UART2) sets the servos up through its UARTs and reports its bus cycle.
#   dynamixel_bus_test.sh TURNER TURNER_DEVICE M4F_DYNAMIXEL_IMAGE
set -euo pipefail
turner="$1" device="$2" image="$3"
source "$(dirname "$0")/common.sh"

# The host build: idle with its bus cycle measured, then SAFE when follower θ4 goes silent.
"$turner" servo-emulator --links "$work/bus" --seconds 60 --fault follower:4:silent@4 >"$work/emu.out" 2>&1 &
pids+=($!)
wait_for "$work/emu.out" "follower bus on"
"$device" --plant dynamixel --leader-bus "$work/bus/leader" --follower-bus "$work/bus/follower" --pty \
  --seconds 60 >"$work/dev.out" 2>&1 &
pids+=($!)
link=$(pty_of "$work/dev.out" 'serial link on ')
wait_for "$work/emu.out" "all 16 servos in current mode, torque on"
st=$("$turner" status --serial "$link")
echo "$st"
grep -q "joint bus  cycle mean" <<<"$st" || fail "no bus cycle in the status"
wait_for "$work/emu.out" "follower joint 4 silent"
# The device notices within a few cycles; asked again for up to 10 s, as a loaded machine may
# delay the status reply.
for _ in $(seq 50); do
  st=$("$turner" status --serial "$link")
  if grep -q "mode       safe (the joints stopped answering" <<<"$st"; then break; fi
  sleep 0.2
done
echo "$st"
grep -q "mode       safe (the joints stopped answering" <<<"$st" || fail "not SAFE after the servo went silent"
grep -q "follower joint 4 (servo ID 5): stopped answering" <<<"$st" || fail "the silent servo is not named"
kill "${pids[@]}" 2>/dev/null || true
wait 2>/dev/null || true
pids=()

# The Cortex-M4F image: the servos' setup through UART1 and UART2.
"$turner" servo-emulator --links "$work/bus2" --seconds 60 >"$work/emu2.out" 2>&1 &
pids+=($!)
wait_for "$work/emu2.out" "follower bus on"
qemu-system-arm -M mps2-an386 -nographic -monitor none -serial pty -serial "$(readlink "$work/bus2/leader")" \
  -serial "$(readlink "$work/bus2/follower")" -semihosting-config enable=on,target=native -kernel "$image" \
  >"$work/qemu.out" 2>&1 &
pids+=($!)
m4=$(pty_of "$work/qemu.out" 'char device redirected to ')
wait_for "$work/emu2.out" "all 16 servos in current mode, torque on"
wait_for "$work/qemu.out" "Dynamixel buses on UART1 and UART2, 2 ms loop running"
st=$("$turner" status --serial "$m4")
echo "$st"
grep -q "Cortex-M4F" <<<"$st" || fail "the QEMU device is not the Cortex-M4F"
grep -q "joint bus  cycle mean" <<<"$st" || fail "the M4F reports no bus cycle"
echo "Dynamixel buses over pseudo-terminals: host build and Cortex-M4F set the servos up; a silent servo is named in SAFE"
