"""UDP packets between a running grouser model and hardware or an outside program (grouser issue
12 item 3; ``grouser realtime SCENARIO --udp LISTEN_PORT --send HOST:PORT``).

Packet layout, version 1. Every field little-endian; one packet per UDP datagram::

    offset  size  type      field
    0       4     bytes     magic  b"GRSR"
    4       2     uint16    version (1)
    6       2     uint16    count: the number of float64 fields after the header
    8       4     uint32    seq: the sender's sequence number, +1 per packet
    12      4     uint32    ack: outputs: seq of the last input packet applied (0: none yet);
                            inputs: 0 (ignored)
    16      8     float64   time: outputs: simulated time of the values, s;
                            inputs: the sender's own time stamp, s (not read)
    24      8*count float64 the values, in the order of the scenario's ``io.inputs`` (packets
                            to grouser) or ``io.outputs`` (packets from it), SI units

Inputs (to grouser): ``count`` must equal the number of configured inputs; a NaN field leaves that
input as it was. Outputs (from grouser): one packet per frame, sent at the frame's deadline, its
values the channels at ``time``.

What arrives is never allowed to stop the loop. A packet too short, of another magic, version or
count, or with a value the model refuses (infinite; a negative set-point) is counted
``malformed``; one whose seq repeats the last applied is ``duplicated``; one older than it is
``late`` (out of order); a jump in seq counts the packets skipped as ``lost``. Dropped packets
change nothing: the last good input holds. The first packet sets where seq starts.
"""
from __future__ import annotations

import math
import socket
import struct

import numpy as np

from ..errors import SpecError

MAGIC = b"GRSR"
VERSION = 1
HEADER = struct.Struct("<4sHHIId")
HEADER_SIZE = HEADER.size            # 24
MAX_FIELDS = 1024


def pack(seq: int, ack: int, time: float, values) -> bytes:
    """One packet (the sample client's and the tests' way to make one)."""
    values = np.asarray(values, "<f8")
    return HEADER.pack(MAGIC, VERSION, values.size, seq & 0xFFFFFFFF, ack & 0xFFFFFFFF, float(time)) + values.tobytes()


def unpack(data: bytes):
    """(seq, ack, time, values) of a packet, or None if it is not a well-formed one."""
    if len(data) < HEADER_SIZE:
        return None
    magic, version, count, seq, ack, time = HEADER.unpack_from(data)
    if magic != MAGIC or version != VERSION or len(data) != HEADER_SIZE + 8 * count:
        return None
    return seq, ack, time, np.frombuffer(data, "<f8", count, HEADER_SIZE)


def parse_address(text: str, field: str = "--send") -> tuple[str, int]:
    """'HOST:PORT' -> (host, port), or a SpecError naming the field."""
    host, sep, port = str(text).rpartition(":")
    if not sep or not host or not port.isdigit() or not 0 < int(port) < 65536:
        raise SpecError(field, text, "HOST:PORT, e.g. 127.0.0.1:25001")
    return host, int(port)


def check_port(port, field: str = "--udp") -> int:
    if isinstance(port, bool) or not isinstance(port, int) or not 0 <= port < 65536:
        raise SpecError(field, port, "a UDP port number, 0-65535 (0: any free port)")
    return port


def resolve_io(sim, inputs=None, outputs=None) -> tuple[list[str], list[str]]:
    """The input and output names a link carries: given ones, else the scenario's ``io:``
    section, else every input the model takes and a few chassis channels. Checked against the
    model (SpecError with the field path)."""
    io = sim.scenario.io
    inputs = list(inputs if inputs else io.inputs or sim.inputs)
    outputs = list(outputs if outputs else io.outputs or DEFAULT_OUTPUTS)
    for k, name in enumerate(inputs):
        if name not in sim.inputs:
            raise SpecError(f"io.inputs[{k}]", name, "one of the inputs this model takes: " + ", ".join(sim.inputs))
    known = set(sim.outputs)
    for k, name in enumerate(outputs):
        if name not in known:
            raise SpecError(f"io.outputs[{k}]", name, "a channel of this scenario (grouser channels SCENARIO)")
    if len(inputs) > MAX_FIELDS or len(outputs) > MAX_FIELDS:
        raise SpecError("io", f"{len(inputs)} inputs, {len(outputs)} outputs", f"at most {MAX_FIELDS} each")
    return inputs, outputs


DEFAULT_OUTPUTS = ["chassis.pos.x", "chassis.vel.x", "chassis.pitch", "chassis.acc.z"]


class UdpLink:
    """The model's end: a non-blocking socket bound on ``listen`` (host, port), sending to
    ``send`` (host, port). ``receive(sim)`` drains what arrived and applies the newest good input;
    ``send(sim, frame)`` sends the outputs. Counters in ``counts``."""

    def __init__(self, sim, listen: tuple[str, int], send: tuple[str, int] | None, inputs, outputs):
        self.sim = sim
        self.inputs, self.outputs = resolve_io(sim, inputs, outputs)
        names = sim.outputs
        self._index = np.array([names.index(n) for n in self.outputs], np.int64)
        self.sock = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
        try:
            self.sock.bind(listen)
        except OSError as exc:
            self.sock.close()
            raise SpecError("--udp", f"{listen[0]}:{listen[1]}", f"a free UDP port to listen on ({exc.strerror})") from None
        self.sock.setblocking(False)
        self.port = self.sock.getsockname()[1]
        self.send_to = send
        n = len(self.outputs)
        self._packet = bytearray(HEADER_SIZE + 8 * n)
        self._values = np.frombuffer(self._packet, "<f8", n, HEADER_SIZE)
        self._pending = {}
        self.last_seq = None
        self.seq = 0
        self.counts = {"received": 0, "applied": 0, "lost": 0, "late": 0, "duplicated": 0,
                       "malformed": 0, "sent": 0, "send_errors": 0}

    def receive(self) -> int:
        """Drain the socket; apply each good input packet in arrival order (the newest wins).
        Returns the number applied."""
        applied = 0
        c = self.counts
        while True:
            try:
                data = self.sock.recv(65536)
            except (BlockingIOError, InterruptedError):
                break
            except OSError:
                # An ICMP port-unreachable from an earlier send surfaces here on Linux: not an input.
                continue
            c["received"] += 1
            p = unpack(data)
            if p is None or p[3].size != len(self.inputs):
                c["malformed"] += 1
                continue
            seq, _, _, values = p
            last = self.last_seq
            if last is not None:
                if seq == last:
                    c["duplicated"] += 1
                    continue
                if seq < last:
                    c["late"] += 1
                    continue
                c["lost"] += seq - last - 1
            pending = self._pending
            pending.clear()
            for name, v in zip(self.inputs, values.tolist()):
                if not math.isnan(v):
                    pending[name] = v
            try:
                self.sim.set_inputs(pending)
            except SpecError:
                c["malformed"] += 1
                continue
            self.last_seq = seq
            c["applied"] += 1
            applied += 1
        return applied

    def send(self) -> None:
        """Send the output channels at the simulation's current time."""
        if self.send_to is None:
            return
        row = self.sim.peek()
        np.take(row, self._index, out=self._values)
        self.seq += 1
        HEADER.pack_into(self._packet, 0, MAGIC, VERSION, self._values.size, self.seq & 0xFFFFFFFF,
                         (self.last_seq or 0) & 0xFFFFFFFF, self.sim.time)
        try:
            self.sock.sendto(self._packet, self.send_to)
            self.counts["sent"] += 1
        except OSError:
            # Nobody listening yet, a full buffer: counted, and the loop goes on.
            self.counts["send_errors"] += 1

    def close(self) -> None:
        self.sock.close()


class UdpClient:
    """The outside program's end (the sample client, examples/hil/, and the tests): sends input
    packets to the model and reads its output packets."""

    def __init__(self, listen_port: int, model: tuple[str, int], host: str = "127.0.0.1"):
        self.sock = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
        self.sock.bind((host, listen_port))
        self.port = self.sock.getsockname()[1]
        self.model = model
        self.seq = 0

    def send(self, values, time: float = 0.0) -> int:
        """Send one input packet; returns its seq."""
        self.seq += 1
        self.sock.sendto(pack(self.seq, 0, time, values), self.model)
        return self.seq

    def receive(self, timeout: float | None = 1.0):
        """The next well-formed output packet as (seq, ack, time, values), or None on timeout."""
        self.sock.settimeout(timeout)
        while True:
            try:
                data = self.sock.recv(65536)
            except (socket.timeout, BlockingIOError):
                return None
            except OSError:
                continue
            p = unpack(data)
            if p is not None:
                return p

    def close(self) -> None:
        self.sock.close()
