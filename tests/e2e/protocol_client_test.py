#!/usr/bin/env python3
"""tools/protocol_client.py, the client written from docs/protocol.md alone, against turner-device
on pseudo-terminals. With the model plant: hello and its version range, refusals of ranges
below and above; uploads (the blob's own CRC announced, the whole file's residue and a wrong
CRC refused, a chunk above max_chunk refused, two refused blobs whose error tails are checked
field by field); telemetry off at start, then decoded in idle (the rest pose), autonomous and
teleop (the leader's block) and SAFE; the mode rules and their errors; a packet of its sequence
number alone, a heartbeat too long; the replay rule, a new message under a reused number
included; dropped telemetry as gaps; requests carried out while the host does not read, every
reply arriving or counted; and the status field by field against what `turner status` prints
for the same device, the model identity after the flags byte included. On Dynamixel buses
(`turner servo-emulator`): the bus cycle, and a servo's fault with its arm, joint, ID and bits.

    protocol_client_test.py TURNER TURNER_DEVICE PROTOCOL_CLIENT
"""
import importlib.util
import math
import os
import re
import shutil
import struct
import subprocess
import sys
import tempfile
import time
import zlib

sys.dont_write_bytecode = True  # no __pycache__ in the source tree
turner, device, client_path = sys.argv[1:4]
spec = importlib.util.spec_from_file_location("protocol_client", client_path)
pc = importlib.util.module_from_spec(spec)
spec.loader.exec_module(pc)

# turner-device's rest pose (host/device/main.cpp), where --plant model starts both arms.
REST_POSE = [0.0, -0.2, 0.0, -2.1, 0.0, -0.7, 0.0, 0.0]
RESIDUE = 0x2144DF1C


def check(condition, what):
    if not condition:
        raise AssertionError(what)


def refused(client, message, code, a=0, b=0):
    """The request is refused with this code and these numbers, and a zero blob tail."""
    try:
        reply = client.request(message)
    except pc.DeviceRefused as e:
        err = e.error
        check((err["code"], err["a"], err["b"]) == (code, a, b),
              f"request {message.hex()}: error {err}, expected code {code}, a {a}, b {b}")
        if code != 16:
            tail = [err[k] for k in ("blob_field", "blob_problem", "blob_layer", "blob_index", "blob_found",
                                     "blob_expected", "blob_lower")]
            check(tail == [0] * 7, f"error {code} with a blob tail {tail}")
        return err
    raise AssertionError(f"request {message.hex()} was accepted ({reply}), expected error {code}")


processes = []


def wait_for(path, pattern, seconds=30):
    """The first match of pattern in the file a started process writes."""
    for _ in range(seconds * 10):
        m = re.search(pattern, open(path).read())
        if m:
            return m
        time.sleep(0.1)
    raise AssertionError(f"no '{pattern}' in {path}: {open(path).read()}")


def start(work, name, *command):
    out = os.path.join(work, name + ".out")
    processes.append(subprocess.Popen(command, stdout=open(out, "w"), stderr=subprocess.STDOUT))
    return out


def make_model(work):
    small = ["--synthetic", "--completion-times", "1", "--layers", "1", "--batch", "20", "--feedback-warmup", "1",
             "--epochs", "1"]
    subprocess.run([turner, "train", *small, "--units", "8", "--out", f"{work}/a"], check=True, capture_output=True)
    subprocess.run([turner, "quantize", f"{work}/a/model-float.tmb", "--synthetic", "--completion-times", "1",
                    "--out", f"{work}/a.tmb"], check=True, capture_output=True)
    return open(f"{work}/a.tmb", "rb").read()


def turner_status(port):
    r = subprocess.run([turner, "status", "--serial", port], capture_output=True, text=True, timeout=30)
    check(r.returncode == 0, f"turner status failed: {r.stderr}")
    return {line[:10].strip(): line[11:] for line in r.stdout.splitlines() if line[:10].strip()}


def statuses_around_turner_status(client, port):
    """The status this client decodes, then what `turner status` prints (the port is its alone
    meanwhile), then the status again from a new client: returns the three and that client."""
    before = client.request(pc.status())
    client.link.close()
    printed = turner_status(port)
    client = pc.Client(pc.Link(port))
    client.request(pc.hello())
    return before, printed, client.request(pc.status()), client


def uploads(client, blob, max_chunk):
    """A damaged blob, wrong announced CRCs, a chunk too large, then the intact blob."""
    check(zlib.crc32(blob) == RESIDUE, f"the CRC over the whole blob is {zlib.crc32(blob):08x}, not the residue")
    damaged = bytearray(blob)
    damaged[300] ^= 0x55
    damaged = bytes(damaged)
    stored = struct.unpack("<I", blob[-4:])[0]
    check(pc.upload_crc(blob) == stored, f"the blob's own CRC {pc.upload_crc(blob):08x} is not its last 4 bytes")
    try:
        client.upload(damaged, max_chunk)
        raise AssertionError("a damaged blob was committed")
    except pc.DeviceRefused as e:
        err = e.error
        found = err["blob_found"] & 0xFFFFFFFF
        expected = err["blob_expected"] & 0xFFFFFFFF
        check((err["code"], err["blob_field_name"], err["blob_problem_name"]) == (16, "crc", "wrong_value"),
              f"damaged blob: {err}")
        check(found == stored and expected == zlib.crc32(damaged[:-4]),
              f"damaged blob: found {found:08x}, expected {expected:08x}; the blob stores {stored:08x}")
        check((err["blob_layer"], err["blob_index"], err["blob_lower"]) == (0, 0, 0), f"damaged blob: {err}")
    check(not client.request(pc.status())["model"]["present"], "the damaged blob became a model")

    # A blob with its CRC intact and one gate bias of layer 1 out of range: every field of the
    # tail is set, the lower bound negative. Row 3's bias sits at 636 + 4·3 in a 1-layer int8 blob
    # (nn/model_blob_layout.hpp: 104-byte header, 132 normalisation floats, cell_frac_bits).
    crafted = bytearray(blob)
    crafted[648:652] = struct.pack("<i", 1 << 25)
    crafted[-4:] = struct.pack("<I", zlib.crc32(crafted[:-4]))
    try:
        client.upload(bytes(crafted), max_chunk)
        raise AssertionError("a blob with a bias out of range was committed")
    except pc.DeviceRefused as e:
        err = e.error
        tail = (err["blob_field_name"], err["blob_problem_name"], err["blob_layer"], err["blob_index"],
                err["blob_found"], err["blob_expected"], err["blob_lower"])
        check(tail == ("gate_bias", "out_of_range", 1, 3, 1 << 25, 1 << 24, -(1 << 24)), f"bias out of range: {err}")

    # The whole file's CRC is the residue, the same for every intact blob: it names no model.
    for announced in (0x12345678, RESIDUE):
        client.request(pc.upload_begin(len(blob), announced))
        for at in range(0, len(blob), max_chunk):
            client.request(pc.upload_chunk(at, blob[at:at + max_chunk]), timeout=1.0)
        refused(client, pc.upload_commit(), 15, stored, announced)

    client.request(pc.upload_begin(len(blob), pc.upload_crc(blob)))
    refused(client, pc.upload_chunk(0, blob[:2 * max_chunk]), 21, 2 * max_chunk, max_chunk)
    check(client.request(pc.status())["upload_received"] == 0, "a refused chunk was written")

    active = client.upload(blob, max_chunk)["active"]
    check(active["present"] and active["confirmed"], f"the model is not active and confirmed: {active}")
    check((active["crc"], active["bytes"], active["layers"], active["units"]) == (stored, len(blob), 1, 8),
          f"commit reply {active}: expected CRC {stored:08x}, {len(blob)} bytes, 1 x 8")
    check(active["generation"] >= 1 and math.isfinite(active["self_test_error"]), f"commit reply {active}")
    return active


def compare_status(hello, before, printed, after):
    """The decoded fields against `turner status` (printed), read between before and after."""
    check(printed["device"].startswith(f"SIL (host process), protocol {pc.PROTOCOL_VERSION},") and
          hello["kind"] == 1 and hello["version"] == pc.PROTOCOL_VERSION, f"device: {printed['device']} vs {hello}")
    capacity = re.match(r"models up to (\d+) x (\d+), (\d+) bytes a slot; upload chunks of (\d+) bytes",
                        printed["capacity"])
    check(capacity and [int(g) for g in capacity.groups()] ==
          [hello["max_layers"], hello["max_units"], hello["slot_capacity"], hello["max_chunk"]],
          f"capacity: {printed['capacity']} vs {hello}")
    for s in (before, after):
        check(s["mode"] == printed["mode"] == "idle" and s["safe_reason"] == "none", f"mode: {printed['mode']} vs {s}")
        m = s["model"]
        line = (f"{m['layers']} x {m['units']}, {m['bytes']} bytes, CRC-32 {m['crc']:08x}, slot {m['slot']}, "
                f"generation {m['generation']}, {'confirmed' if m['confirmed'] else 'on probation'}, "
                f"self-test max error {m['self_test_error']:.3g}")
        check(m["present"] and printed["model"] == line, f"model: '{printed['model']}' vs decoded '{line}'")
        task = f"x {s['task_x_m']:.3f} m, y {s['task_y_m']:.3f} m, T {s['task_T_s']:.2f} s"
        check(s["task_set"] == 1 and printed["task"] == task, f"task: '{printed['task']}' vs decoded '{task}'")
        check((s["upload_received"], s["rollbacks"], s["bus_cycle_us"], s["bus_cycle_mean_us"]) ==
              (hello["max_chunk"], 0, 0, 0), f"status {s}")
        check(s["joint_fault"]["kind_name"] == "none" and "servo" not in printed and "joint bus" not in printed,
              f"joint fault {s['joint_fault']} / {printed}")
    loop = re.match(r"(\d+) ticks of 2 ms, (\d+) overruns, worst tick (\d+) us", printed["loop"])
    telemetry = re.match(r"every (\d+) tick\(s\), [0-9.]+ Hz, (\d+) samples sent, (\d+) dropped", printed["telemetry"])
    link = re.match(r"(\d+) damaged or malformed frames received by the device, (\d+) replies dropped",
                    printed["link"])
    check(loop and telemetry and link, f"unexpected status text {printed}")
    check(before["decimation"] == after["decimation"] == int(telemetry.group(1)), f"telemetry: {printed['telemetry']}")
    counts = [("ticks", loop, 1), ("overruns", loop, 2), ("worst_tick_us", loop, 3), ("telemetry_sent", telemetry, 2),
              ("telemetry_dropped", telemetry, 3), ("link_errors", link, 1), ("replies_dropped", link, 2)]
    for name, match, group in counts:
        check(before[name] <= int(match.group(group)) <= after[name],
              f"{name}: turner printed {match.group(group)}, decoded {before[name]} before and {after[name]} after")
    check(after["ticks"] > before["ticks"], "the device's ticks did not advance")
    check(after["link_errors"] == before["link_errors"] == 2 and after["telemetry_dropped"] > 0,
          f"link errors {after['link_errors']}, dropped {after['telemetry_dropped']}: 2 damaged frames and some")


def overflow(client):
    """Telemetry nobody reads: the samples the link has no room for are counted and leave gaps."""
    before = client.request(pc.status())
    client.request(pc.set_telemetry(1))
    time.sleep(3.0)  # 500 samples a second fill the pseudo-terminal and the device's buffer
    samples = client.collect(0.3)
    client.request(pc.set_telemetry(0))
    samples += client.collect(0.1)
    after = client.request(pc.status())
    gaps = sum((b["sequence"] - a["sequence"] - 1) % 65536 for a, b in zip(samples, samples[1:]))
    sent, dropped = after["telemetry_sent"] - before["telemetry_sent"], after["telemetry_dropped"] - before[
        "telemetry_dropped"]
    check(dropped > 0 and gaps == dropped and len(samples) == sent,
          f"{len(samples)} samples with {gaps} missing; the device sent {sent} and dropped {dropped}")


def unread_replies(client):
    """Requests while nobody reads: each is carried out, and each reply reaches the host or is
    counted as dropped. The device's buffer is full only once the pseudo-terminal's is, and the
    requests must be read before the host reads again, which a busy machine may take longer to
    reach: tried with longer waits until replies are dropped."""
    for wait in (3.0, 6.0, 12.0):
        before = client.request(pc.status())
        client.request(pc.set_telemetry(1))
        time.sleep(wait)  # as in overflow(): the pseudo-terminal and the device's buffer fill
        sent = []
        for message in [pc.status()] * 8 + [pc.set_telemetry(0)]:
            client.sequence = (client.sequence + 1) % 256
            sent.append(client.sequence)
            client.link.send(bytes([client.sequence]) + message)
        time.sleep(wait / 6)  # the device reads them while nobody reads its replies
        answered = set()
        while (p := client.link.receive(0.3)) is not None:
            if len(p) >= 2 and p[1] != pc.TELEMETRY and p[0] in sent:
                answered.add(p[0])
        after = client.request(pc.status())
        dropped = after["replies_dropped"] - before["replies_dropped"]
        check(after["decimation"] == 0, "the set_telemetry sent while nobody read was not carried out")
        check(len(answered) + dropped == len(sent),
              f"{len(answered)} of {len(sent)} replies arrived, {dropped} counted as dropped")
        if dropped > 0:
            return
    raise AssertionError(f"no reply dropped after {wait} s of telemetry nobody read: "
                         f"{after['telemetry_dropped'] - before['telemetry_dropped']} samples dropped")


def dynamixel(work):
    """The bus cycle and the joint fault on Dynamixel buses: `turner servo-emulator` serves the
    servos and makes follower θ4 (servo ID 5) overload after 2 s."""
    emulator = start(work, "emulator", turner, "servo-emulator", "--links", f"{work}/bus", "--seconds", "60", "--fault",
                     "follower:4:overload@2")
    wait_for(emulator, "follower bus on")
    device_out = start(work, "dynamixel-device", device, "--plant", "dynamixel", "--leader-bus", f"{work}/bus/leader",
                       "--follower-bus", f"{work}/bus/follower", "--pty", "--seconds", "60")
    port = wait_for(device_out, r"serial link on (/dev/pts/\d+)").group(1)
    wait_for(emulator, "all 16 servos in current mode, torque on")
    client = pc.Client(pc.Link(port))
    client.request(pc.hello())
    before, printed, after, client = statuses_around_turner_status(client, port)
    cycle = re.match(r"cycle mean (\d+) us, worst (\d+) us", printed.get("joint bus", ""))
    check(cycle and before["bus_cycle_us"] <= int(cycle.group(2)) <= after["bus_cycle_us"] and
          0 < int(cycle.group(1)) <= int(cycle.group(2)), f"bus cycle: {printed} vs {before} and {after}")
    means = (before["bus_cycle_mean_us"], after["bus_cycle_mean_us"])
    check(min(means) / 2 <= int(cycle.group(1)) <= 2 * max(means), f"mean bus cycle {printed['joint bus']}: {means}")

    wait_for(emulator, "follower joint 4 overload")
    # The alert bit sends the device to SAFE; the servo's Hardware Error Status, the fault's
    # code, is read by the bus's next request (arm_servos.hpp), a period or more later.
    for _ in range(50):
        s = client.request(pc.status())
        if s["mode"] == "safe" and s["joint_fault"]["code"] != 0:
            break
        time.sleep(0.2)
    client.link.close()
    f = s["joint_fault"]
    check((s["mode"], s["safe_reason"]) == ("safe", "servo_fault"),
          f"after the overload: {s['mode']}, {s['safe_reason']}")
    check((f["kind_name"], f["arm"], f["joint"], f["servo_id"], f["code"]) == ("hardware_error", 1, 4, 5, 0x20),
          f"joint fault {f}: expected the follower (arm 1) joint 4, servo ID 5, bits 0x20")
    printed = turner_status(port)
    servo = f"{['leader', 'follower'][f['arm']]} joint {f['joint']} (servo ID {f['servo_id']}): hardware error " \
            f"(overload, bits 0x{f['code']:08x})"
    check(printed.get("servo", "").startswith(servo), f"servo: '{printed.get('servo')}', decoded '{servo}'")


def check_samples(samples, mode, has_leader, what, least=10):
    check(len(samples) >= least, f"{what}: {len(samples)} samples")
    steps = {(b["sequence"] - a["sequence"]) % 65536 for a, b in zip(samples, samples[1:])}
    check(steps == {1}, f"{what}: sequence steps {sorted(steps)}")
    for s in samples:
        check(s["mode"] == mode and s["has_leader"] == has_leader, f"{what}: sample {s['sequence']} in {s['mode']}")
        arms = [s["follower"]] + ([s["leader"]] if has_leader else [])
        check(all(math.isfinite(v) for a in arms for q in a.values() for v in q), f"{what}: non-finite in {s}")


def telemetry_and_modes(client):
    client.request(pc.set_telemetry(1))
    client.telemetry.clear()
    idle = client.collect(0.3)
    check_samples(idle, "idle", False, "idle")
    for s in idle:
        f = s["follower"]
        check(all(abs(t - r) < 0.05 for t, r in zip(f["theta"], REST_POSE)), f"idle θ {f['theta']} not near the rest")
        check(all(abs(w) < 0.5 for w in f["omega"]), f"idle θ̇ {f['omega']}")

    # From the rest pose. This one-epoch model soon gives an output out of range, and the device
    # goes to SAFE on its own.
    client.request(pc.set_mode("autonomous"))
    client.telemetry.clear()
    samples = client.collect(0.1)
    autonomous = [s for s in samples if s["mode"] == "autonomous"]
    check(autonomous and samples[:len(autonomous)] == autonomous, f"autonomous: {[s['mode'] for s in samples]}")
    check_samples(autonomous, "autonomous", True, "autonomous (the model's leader)", least=1)
    s = client.request(pc.status())
    check(s["mode"] in ("autonomous", "safe") and s["safe_reason"] in ("none", "model_output"),
          f"autonomous: {s['mode']}, {s['safe_reason']}")
    client.request(pc.set_mode("idle"))

    client.request(pc.set_mode("teleop"))
    client.telemetry.clear()
    teleop = client.collect(0.2)
    check_samples(teleop, "teleop", True, "teleop")
    for s in teleop:
        for a in (s["follower"], s["leader"]):
            check(all(abs(t - r) < 1.0 for t, r in zip(a["theta"], REST_POSE)), f"teleop θ {a['theta']}")
    refused(client, pc.set_mode("autonomous"), 4, 1, 2)
    client.request(pc.set_mode("safe"))
    refused(client, pc.set_mode("teleop"), 5, 1)
    s = client.request(pc.status())
    check((s["mode"], s["safe_reason"]) == ("safe", "commanded"), f"after safe: {s['mode']}, {s['safe_reason']}")
    client.telemetry.clear()
    check_samples(client.collect(0.1), "safe", False, "safe")
    client.request(pc.set_mode("idle"))
    s = client.request(pc.status())
    check((s["mode"], s["safe_reason"]) == ("idle", "none"), f"after idle: {s['mode']}, {s['safe_reason']}")

    client.request(pc.set_telemetry(0))
    client.telemetry.clear()
    check(client.collect(0.1) == [], "telemetry after it was turned off")


def errors_and_replay(client):
    refused(client, pc.set_telemetry(501), 20, 501)
    refused(client, bytes([0x07]), 1, 0x07)
    refused(client, bytes([pc.STATUS, 0]), 2, pc.STATUS, 2)
    refused(client, b"", 2, 0, 0)  # a packet of its sequence number alone
    refused(client, bytes([pc.HEARTBEAT, 0]), 2, pc.HEARTBEAT, 2)
    refused(client, pc.set_task(0.0, 0.0, 0.0), 8, 2)
    refused(client, pc.set_mode(4), 2, pc.SET_MODE, 2)

    # A resent request is answered from memory, not run again: the same bytes, the same ticks.
    client.sequence = (client.sequence + 1) % 256
    packet = bytes([client.sequence, pc.STATUS])
    first = client.exchange(packet)
    time.sleep(0.05)
    again = client.exchange(packet)
    check(again == first, "a resent status was answered differently")
    later = client.request(pc.status())
    check(later["ticks"] > pc.decode(first[1:])["ticks"], "a new status request was not run")

    # Another message under the number just used is a new request, carried out.
    check(pc.decode(client.exchange(bytes([client.sequence]) + pc.set_telemetry(250))[1:])["type"] == "ack",
          "a set_telemetry under the status's number got the status reply")
    check(client.request(pc.status())["decimation"] == 250, "a set_telemetry under a reused number was not run")
    client.request(pc.set_telemetry(0))
    client.collect(0.1)


def main():
    work = tempfile.mkdtemp()
    try:
        blob = make_model(work)
        device_out = start(work, "device", device, "--pty", "--plant", "model")
        port = wait_for(device_out, r"serial link on (/dev/pts/\d+)").group(1)
        started = time.monotonic()

        client = pc.Client(pc.Link(port))
        hello = client.request(pc.hello())
        version = pc.PROTOCOL_VERSION
        check(client.request(pc.hello(1, 5))["version"] == version, f"hello 1..5 did not choose version {version}")
        refused(client, pc.hello(version + 1, 5), 3, version + 1, version)  # the tool is newer
        refused(client, pc.hello(1, version - 1), 3, version - 1, version)  # the tool is older
        s = client.request(pc.status())
        check((s["decimation"], s["telemetry_sent"]) == (0, 0), f"telemetry not off at start: {s}")
        check(client.collect(0.2) == [], "telemetry arrived before it was turned on")
        uploads(client, blob, hello["max_chunk"])
        client.request(pc.set_task(0.1, -0.05, 4.5))
        telemetry_and_modes(client)
        errors_and_replay(client)
        overflow(client)
        unread_replies(client)

        # What `turner status` is compared with: two damaged frames (too short, bad CRC), an upload
        # in progress, telemetry on.
        os.write(client.link.fd, bytes([0x03, 0x01, 0x02, 0x00]))
        damaged = bytearray(pc.frame(bytes([0x01, pc.STATUS])))
        damaged[-2] ^= 0x01
        os.write(client.link.fd, bytes(damaged))
        client.request(pc.upload_begin(len(blob), pc.upload_crc(blob)))
        client.request(pc.upload_chunk(0, blob[:hello["max_chunk"]]))
        client.request(pc.set_telemetry(250))
        before, printed, after, client = statuses_around_turner_status(client, port)
        compare_status(hello, before, printed, after)
        client.link.close()
        dynamixel(work)
        print("protocol client against turner-device (model plant, Dynamixel buses): every decoded field as "
              f"expected ({time.monotonic() - started:.1f} s)")
        return 0
    except (AssertionError, pc.ProtocolError, pc.DeviceRefused, TimeoutError) as e:
        print(f"FAIL: {e}", file=sys.stderr)
        for name in sorted(os.listdir(work)):
            if name.endswith(".out"):
                print(f"--- {name}:\n" + open(f"{work}/{name}").read(), file=sys.stderr)
        return 1
    finally:
        for p in processes:
            p.terminate()
            p.wait(timeout=10)
        shutil.rmtree(work, ignore_errors=True)


if __name__ == "__main__":
    sys.exit(main())
