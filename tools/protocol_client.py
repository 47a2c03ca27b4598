#!/usr/bin/env python3
"""A client of the turner device protocol over a serial line, written from docs/protocol.md.

Standard library only. Usable as a module (Link, Client, the encoders and decode()) and as a
command:

    protocol_client.py PORT hello
    protocol_client.py PORT status
    protocol_client.py PORT mode idle|teleop|autonomous|safe
    protocol_client.py PORT task X Y T
    protocol_client.py PORT telemetry DECIMATION [--samples N]   (then turns it off again)
    protocol_client.py PORT upload MODEL.tmb
    protocol_client.py PORT heartbeat

Add --json for the decoded fields as JSON instead of lines of text.
"""
import argparse
import json
import math
import os
import select
import struct
import sys
import termios
import time
import tty
import zlib

# Enumerations (docs/protocol.md, "Enumerations" and "error").
MODES = ["idle", "teleop", "autonomous", "safe"]
SAFE_REASONS = ["none", "commanded", "link_lost", "model_output", "joint_limit", "torque_limit", "overruns",
                "joints_silent", "servo_fault"]
DEVICE_KINDS = {1: "SIL", 2: "Cortex-M4F", 3: "Cortex-M7"}
JOINT_FAULT_KINDS = ["none", "silent", "late", "hardware_error", "instruction_error", "bad_reply", "wrong_model",
                     "setup_refused"]
ERROR_CODES = {1: "unknown_message", 2: "malformed", 3: "version_unsupported", 4: "mode_refused", 5: "safe_latched",
               6: "no_model", 7: "no_task", 8: "bad_task", 9: "not_idle", 10: "upload_too_large", 11: "no_upload",
               12: "chunk_out_of_order", 13: "chunk_beyond_end", 14: "upload_incomplete", 15: "transfer_crc",
               16: "blob_refused", 17: "wrong_shape", 18: "self_test_failed", 19: "storage_failed",
               20: "bad_decimation", 21: "chunk_too_large"}
BLOB_FIELDS = ["header", "alignment", "magic", "version", "total_bytes", "crc", "scheme", "layers", "units", "inputs",
               "outputs", "fed_back_outputs", "input_headroom", "test_steps", "test_tolerance", "normalisation",
               "cell_frac_bits", "gate_bias", "row_multiplier", "row_shift", "gate_weights", "output_scale",
               "output_bias", "output_weights", "test_inputs", "test_outputs"]
BLOB_PROBLEMS = ["truncated", "misaligned", "wrong_value", "unsupported", "beyond_capacity", "not_multiple",
                 "not_finite", "empty_range", "out_of_range", "size_mismatch"]

HELLO, STATUS, SET_MODE, SET_TASK, SET_TELEMETRY, HEARTBEAT = 0x01, 0x02, 0x03, 0x04, 0x05, 0x06
UPLOAD_BEGIN, UPLOAD_CHUNK, UPLOAD_COMMIT = 0x10, 0x11, 0x12
HELLO_REPLY, STATUS_REPLY, ACK, CHUNK_ACK, COMMIT_REPLY, TELEMETRY, ERROR = 0x81, 0x82, 0x83, 0x91, 0x92, 0xC0, 0xE0

# Field tables: (offset from the type byte, struct format, name), as the page's tables give them.
HELLO_REPLY_FIELDS = [(1, "B", "version"), (2, "B", "kind"), (3, "H", "max_chunk"), (5, "I", "slot_capacity"),
                      (9, "H", "max_layers"), (11, "H", "max_units")]
IDENTITY_FIELDS = [(0, "B", "flags"), (1, "B", "slot"), (2, "I", "generation"), (6, "I", "crc"), (10, "I", "bytes"),
                   (14, "H", "layers"), (16, "H", "units"), (18, "f", "self_test_error")]
JOINT_FAULT_FIELDS = [(0, "B", "kind"), (1, "B", "arm"), (2, "B", "joint"), (3, "B", "servo_id"), (4, "B", "code")]
STATUS_FIELDS = [(1, "B", "mode"), (2, "B", "safe_reason"), (25, "B", "task_set"), (26, "f", "task_x_m"),
                 (30, "f", "task_y_m"), (34, "f", "task_T_s"), (38, "I", "ticks"), (42, "I", "overruns"),
                 (46, "I", "worst_tick_us"), (50, "H", "decimation"), (52, "I", "telemetry_sent"),
                 (56, "I", "telemetry_dropped"), (60, "I", "link_errors"), (64, "I", "upload_received"),
                 (68, "I", "rollbacks"), (77, "I", "bus_cycle_us"), (81, "I", "bus_cycle_mean_us"),
                 (85, "I", "replies_dropped")]
ERROR_FIELDS = [(1, "B", "code"), (2, "I", "a"), (6, "I", "b"), (10, "B", "blob_field"), (11, "B", "blob_problem"),
                (12, "I", "blob_layer"), (16, "I", "blob_index"), (20, "i", "blob_found"), (24, "i", "blob_expected"),
                (28, "i", "blob_lower")]
LENGTHS = {HELLO_REPLY: 13, STATUS_REPLY: 89, ACK: 1, CHUNK_ACK: 5, COMMIT_REPLY: 23, ERROR: 32}
PROTOCOL_VERSION = 3

THETA_UNIT, OMEGA_UNIT, TAU_UNIT = 1e-4, 1e-3, 1e-3
NOT_FINITE = -32768


class ProtocolError(Exception):
    """A reply that does not decode as the page says."""


class DeviceRefused(Exception):
    """The device answered with an error packet; .error holds its decoded fields."""

    def __init__(self, error):
        super().__init__(f"device refused: {error['name']} (a={error['a']}, b={error['b']})")
        self.error = error


# Serial framing: COBS(packet + CRC-32 LE) + 00.
def cobs_encode(data):
    out, block = bytearray(), bytearray()
    for byte in data:
        if byte == 0:
            out += bytes([len(block) + 1]) + block
            block = bytearray()
            continue
        block.append(byte)
        if len(block) == 254:
            out += b"\xff" + block
            block = bytearray()
    return bytes(out + bytes([len(block) + 1]) + block)


def cobs_decode(data):
    if 0 in data:
        return None
    out, at = bytearray(), 0
    while at < len(data):
        code = data[at]
        if at + code > len(data):
            return None
        out += data[at + 1:at + code]
        at += code
        if code != 0xFF and at < len(data):
            out.append(0)
    return bytes(out)


def frame(packet):
    return cobs_encode(packet + struct.pack("<I", zlib.crc32(packet))) + b"\x00"


class FrameDecoder:
    """Bytes in, packets out; damaged frames are counted and dropped."""

    def __init__(self):
        self.pending = bytearray()
        self.damaged = 0

    def feed(self, data):
        packets = []
        for byte in data:
            if byte != 0:
                self.pending.append(byte)
                continue
            encoded, self.pending = bytes(self.pending), bytearray()
            if not encoded:
                continue
            decoded = cobs_decode(encoded)
            if decoded is None or len(decoded) < 5 or zlib.crc32(decoded) != 0x2144DF1C:
                self.damaged += 1
                continue
            packets.append(decoded[:-4])
        return packets


class Link:
    """A serial port or pseudo-terminal in raw mode."""

    def __init__(self, path):
        self.fd = os.open(path, os.O_RDWR | os.O_NOCTTY | os.O_NONBLOCK)
        tty.setraw(self.fd)
        termios.tcflush(self.fd, termios.TCIOFLUSH)
        self.decoder = FrameDecoder()
        self.packets = []

    def close(self):
        os.close(self.fd)

    def send(self, packet):
        data = frame(packet)
        while data:
            select.select([], [self.fd], [], 1.0)
            data = data[os.write(self.fd, data):]

    def receive(self, timeout):
        """The next packet, waiting up to timeout seconds; None when none came."""
        deadline = time.monotonic() + timeout
        while not self.packets:
            left = deadline - time.monotonic()
            if left <= 0 or not select.select([self.fd], [], [], left)[0]:
                return None
            self.packets += self.decoder.feed(os.read(self.fd, 4096))
        return self.packets.pop(0)


# Requests (the message, without the sequence byte).
def hello(oldest=PROTOCOL_VERSION, newest=PROTOCOL_VERSION):
    return struct.pack("<BBB", HELLO, oldest, newest)


def status():
    return bytes([STATUS])


def set_mode(mode):
    return struct.pack("<BB", SET_MODE, MODES.index(mode) if isinstance(mode, str) else mode)


def set_task(x_m, y_m, T_s):
    return struct.pack("<Bfff", SET_TASK, x_m, y_m, T_s)


def set_telemetry(decimation):
    return struct.pack("<BH", SET_TELEMETRY, decimation)


def heartbeat():
    return bytes([HEARTBEAT])


def upload_crc(blob):
    """What upload_begin announces: the blob's own CRC, the CRC-32 of its bytes before the last 4."""
    return zlib.crc32(blob[:-4])


def upload_begin(size, crc):
    return struct.pack("<BII", UPLOAD_BEGIN, size, crc)


def upload_chunk(offset, data):
    return struct.pack("<BI", UPLOAD_CHUNK, offset) + bytes(data)


def upload_commit():
    return bytes([UPLOAD_COMMIT])


# Replies.
def fields(message, table, base=0):
    return {name: struct.unpack_from("<" + fmt, message, base + offset)[0] for offset, fmt, name in table}


def identity(message, base):
    m = fields(message, IDENTITY_FIELDS, base)
    m["present"] = bool(m["flags"] & 1)
    m["confirmed"] = bool(m["flags"] & 2)
    return m


def arm(message, base):
    values = struct.unpack_from("<24h", message, base)

    def real(codes, unit):
        return [math.nan if c == NOT_FINITE else c * unit for c in codes]

    return {"theta": real(values[0:8], THETA_UNIT), "omega": real(values[8:16], OMEGA_UNIT),
            "tau": real(values[16:24], TAU_UNIT)}


def decode(message):
    """A reply or telemetry message as a dict; 'type' names it."""
    try:
        return decode_fields(message)
    except (struct.error, IndexError) as e:
        raise ProtocolError(f"message {bytes(message[:8]).hex()}... of {len(message)} bytes: {e}") from e


def decode_fields(message):
    kind = message[0]
    if kind == TELEMETRY:
        sequence, mode, flags = struct.unpack_from("<HBB", message, 1)
        has_leader = bool(flags & 1)
        if len(message) != (101 if has_leader else 53):
            raise ProtocolError(f"telemetry of {len(message)} bytes with flags {flags:#04x}")
        t = {"type": "telemetry", "sequence": sequence, "mode": MODES[mode], "has_leader": has_leader,
             "follower": arm(message, 5)}
        if has_leader:
            t["leader"] = arm(message, 53)
        return t
    if kind not in LENGTHS:
        raise ProtocolError(f"unknown reply type {kind:#04x}")
    if len(message) != LENGTHS[kind]:
        raise ProtocolError(f"reply {kind:#04x} of {len(message)} bytes, not {LENGTHS[kind]}")
    if kind == HELLO_REPLY:
        m = fields(message, HELLO_REPLY_FIELDS)
        m["kind_name"] = DEVICE_KINDS.get(m["kind"], "unknown")
        return {"type": "hello_reply", **m}
    if kind == STATUS_REPLY:
        m = {"type": "status_reply", **fields(message, STATUS_FIELDS[:2]), "model": identity(message, 3)}
        m.update(fields(message, STATUS_FIELDS[2:15]))
        m["joint_fault"] = fields(message, JOINT_FAULT_FIELDS, 72)
        m.update(fields(message, STATUS_FIELDS[15:]))
        m["mode"] = MODES[m["mode"]]
        m["safe_reason"] = SAFE_REASONS[m["safe_reason"]]
        m["joint_fault"]["kind_name"] = JOINT_FAULT_KINDS[m["joint_fault"]["kind"]]
        return m
    if kind == ACK:
        return {"type": "ack"}
    if kind == CHUNK_ACK:
        return {"type": "chunk_ack", "next_offset": struct.unpack_from("<I", message, 1)[0]}
    if kind == COMMIT_REPLY:
        return {"type": "commit_reply", "active": identity(message, 1)}
    m = fields(message, ERROR_FIELDS)
    m = {"code": m["code"], "name": ERROR_CODES.get(m["code"], "unknown"), **m}
    if m["code"] == 16:
        m["blob_field_name"] = BLOB_FIELDS[m["blob_field"]]
        m["blob_problem_name"] = BLOB_PROBLEMS[m["blob_problem"]]
    return {"type": "error", **m}


class Client:
    """Requests with sequence numbers and resends; telemetry is collected on the side."""

    def __init__(self, link, first_sequence=None):
        self.link = link
        self.sequence = first_sequence if first_sequence is not None else os.urandom(1)[0]
        self.telemetry = []

    def exchange(self, packet, timeout=0.2, tries=3):
        """Sends packet as it is (resending it on a timeout); the reply packet with its number."""
        for _ in range(tries):
            self.link.send(packet)
            deadline = time.monotonic() + timeout
            while (p := self.link.receive(deadline - time.monotonic())) is not None:
                if len(p) >= 2 and p[1] == TELEMETRY:
                    self.telemetry.append(decode(p[1:]))
                elif len(p) >= 2 and p[0] == packet[0]:
                    return p
        kind = f"{packet[1]:#04x}" if len(packet) > 1 else "of a sequence number alone"
        raise TimeoutError(f"no reply to request {kind} (sequence {packet[0]}) after {tries} tries")

    def request(self, message, timeout=0.2):
        self.sequence = (self.sequence + 1) % 256
        reply = decode(self.exchange(bytes([self.sequence]) + message, timeout)[1:])
        if reply["type"] == "error":
            raise DeviceRefused(reply)
        return reply

    def collect(self, seconds):
        """The telemetry kept so far and what arrives within seconds; other packets are dropped."""
        deadline = time.monotonic() + seconds
        while (p := self.link.receive(deadline - time.monotonic())) is not None:
            if len(p) >= 2 and p[1] == TELEMETRY:
                self.telemetry.append(decode(p[1:]))
        samples, self.telemetry = self.telemetry, []
        return samples

    def upload(self, blob, max_chunk):
        self.request(upload_begin(len(blob), upload_crc(blob)))
        for at in range(0, len(blob), max_chunk):
            ack = self.request(upload_chunk(at, blob[at:at + max_chunk]), timeout=1.0)
            if ack["next_offset"] != at + len(blob[at:at + max_chunk]):
                raise ProtocolError(f"chunk at {at} acknowledged with {ack['next_offset']}")
        return self.request(upload_commit(), timeout=20.0)


def text(d, indent=""):
    lines = []
    for key, value in d.items():
        if isinstance(value, dict):
            lines.append(f"{indent}{key}:")
            lines += text(value, indent + "  ")
        elif isinstance(value, list):
            lines.append(f"{indent}{key:18} " + " ".join(f"{v:8.4f}" for v in value))
        elif isinstance(value, float):
            lines.append(f"{indent}{key:18} {value:.6g}")
        elif key == "crc":
            lines.append(f"{indent}{key:18} {value:08x}")
        else:
            lines.append(f"{indent}{key:18} {value}")
    return lines


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("port")
    parser.add_argument("--json", action="store_true", help="print the decoded fields as JSON")
    sub = parser.add_subparsers(dest="command", required=True)
    sub.add_parser("hello")
    sub.add_parser("status")
    sub.add_parser("heartbeat")
    p = sub.add_parser("mode")
    p.add_argument("mode", choices=MODES)
    p = sub.add_parser("task")
    for name in ("x", "y", "T"):
        p.add_argument(name, type=float)
    p = sub.add_parser("telemetry")
    p.add_argument("decimation", type=int)
    p.add_argument("--samples", type=int, default=5)
    p = sub.add_parser("upload")
    p.add_argument("model")
    args = parser.parse_args()

    client = Client(Link(args.port))
    results = []
    try:
        h = client.request(hello())
        if args.command == "hello":
            results.append(h)
        elif args.command == "status":
            results.append(client.request(status()))
        elif args.command == "heartbeat":
            results.append(client.request(heartbeat()))
        elif args.command == "mode":
            results.append(client.request(set_mode(args.mode)))
        elif args.command == "task":
            results.append(client.request(set_task(args.x, args.y, args.T)))
        elif args.command == "telemetry":
            client.request(set_telemetry(args.decimation))
            deadline = time.monotonic() + 5.0
            samples = []
            while len(samples) < args.samples and time.monotonic() < deadline:
                samples += client.collect(0.05)
            client.request(set_telemetry(0))
            results += samples[:args.samples]
        elif args.command == "upload":
            with open(args.model, "rb") as f:
                results.append(client.upload(f.read(), h["max_chunk"]))
    except DeviceRefused as e:
        results.append(e.error)
    finally:
        client.link.close()
    for r in results:
        print(json.dumps(r) if args.json else "\n".join(text(r)))
    return 1 if any(r["type"] == "error" for r in results) else 0


if __name__ == "__main__":
    sys.exit(main())
