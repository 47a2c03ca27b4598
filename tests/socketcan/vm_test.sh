# Inside the VM (busybox sh): the SIL device on vcan0, the host tool against it over ISO-TP
# and raw CAN; flash, identity, refusal, 500 Hz logs, and the interface errors.
T=/bin/turner
fail() { echo "vm: FAIL: $*"; exit 1; }
echo "vm: kernel $(uname -r), $(ip -o link show vcan0 | cut -d' ' -f2-3)"
/bin/turner-device --can vcan0 --plant model >/tmp/device.out 2>&1 &
device=$!
sleep 1
grep -q "CAN link on vcan0" /tmp/device.out || fail "device did not start: $(cat /tmp/device.out)"
$T status --can vcan0 >/tmp/status 2>&1 || fail "status: $(cat /tmp/status) / device: $(cat /tmp/device.out)"
grep -q "SIL (host process)" /tmp/status || fail "status: $(cat /tmp/status)"
for m in a b; do
  $T flash /data/$m.tmb --can vcan0 >/tmp/flash 2>/dev/null || fail "flash $m: $(cat /tmp/flash)"
  grep -q "confirmed: the flashed model" /tmp/flash || fail "flash $m not confirmed: $(cat /tmp/flash)"
  grep -E "uploaded|upload efficiency" /tmp/flash | sed 's/^/vm: /'
done
$T status --can vcan0 | grep -q "CRC-32 $(cat /data/b.crc), .*confirmed" || fail "model b is not active"
if $T flash /data/damaged.tmb --unchecked --can vcan0 >/dev/null 2>/tmp/err; then fail "a damaged blob was accepted"; fi
grep -q "model blob refused: CRC-32" /tmp/err || fail "unexpected refusal: $(cat /tmp/err)"
$T status --can vcan0 | grep -q "CRC-32 $(cat /data/b.crc)" || fail "the refused upload replaced the active model"
$T logs --can vcan0 --out /tmp/episode.h5 --seconds 3 >/tmp/logs || fail "logs: $(cat /tmp/logs)"
sed 's/^/vm: /' /tmp/logs
grep -qE "dropped 0; 0 lost on the link, 0 gaps" /tmp/logs || fail "samples lost"
[ -s /tmp/episode.h5 ] || fail "no episode written"
$T status --can vcan0 | grep -E "loop|telemetry" | sed 's/^/vm: /'
if $T status --can vcan9 2>/tmp/err; then fail "a missing interface was opened"; fi
grep -q "no CAN interface 'vcan9'" /tmp/err || fail "unexpected error: $(cat /tmp/err)"
[ "$(wc -l </tmp/err)" -eq 1 ] || fail "not one line: $(cat /tmp/err)"
ip link add dev vcan1 type vcan
if $T status --can vcan1 2>/tmp/err; then fail "an interface that is down was used"; fi
grep -q "is down" /tmp/err || fail "unexpected error: $(cat /tmp/err)"
kill $device
echo "vm: CAN on vcan0 (ISO-TP and raw): flash, identity, refusal, logs and interface errors as expected"
exit 0
