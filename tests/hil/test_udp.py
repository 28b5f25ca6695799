"""The UDP link of ``grouser realtime --udp`` (hil/udp.py): a client in another process drives
the model over 127.0.0.1 and sees its own inputs come back in the outputs; malformed, duplicated,
late and lost packets are counted and never stop the loop; the last good input holds."""
import json
import socket
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

import grouser
from grouser.errors import SpecError
from grouser.hil.udp import HEADER_SIZE, UdpLink, pack, unpack
from grouser.sim.realtime import run_realtime

CLIENT = Path(__file__).resolve().parents[2] / "examples" / "hil" / "client.py"
INPUTS = ["left.sprocket.speed", "right.sprocket.speed"]
OUTPUTS = ["chassis.pos.x", "left.sprocket.speed", "right.sprocket.speed"]


def _sim(duration=2.0):
    return grouser.Simulation(grouser.load_scenario(dict(
        vehicle="m113", track_model="massless", terrain={"type": "plane"}, driver={"type": "none"},
        duration=duration, step=0.002, output_step=0.01)))


def _free_port() -> int:
    with socket.socket(socket.AF_INET, socket.SOCK_DGRAM) as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def test_packets_round_trip():
    p = pack(7, 3, 1.25, [1.0, -2.5])
    assert len(p) == HEADER_SIZE + 16
    seq, ack, t, v = unpack(p)
    assert (seq, ack, t, v.tolist()) == (7, 3, 1.25, [1.0, -2.5])
    assert unpack(p[:-1]) is None and unpack(b"XXXX" + p[4:]) is None


def test_client_in_another_process_drives_the_model():
    # The sample client answers every output packet with sprocket speeds 5 min(1, t/2) rad/s
    # for the output's time t. After 1.5 s of paced running the model's sprocket speed must be
    # the client's law at a time just behind the model's: the loop's lag (a frame, plus the
    # client process's scheduling on a shared machine) under 0.2 s, i.e. within 0.5 rad/s.
    sim = _sim()
    client_port = _free_port()
    link = UdpLink(sim, ("127.0.0.1", 0), ("127.0.0.1", client_port), INPUTS, OUTPUTS)
    proc = subprocess.Popen([sys.executable, str(CLIENT), "--listen", str(client_port), "--model",
                             f"127.0.0.1:{link.port}", "--frames", "100000"],
                            stdout=subprocess.PIPE, text=True)
    try:
        # The client needs its imports before it listens: wait for its first answer, boundedly.
        for _ in range(3000):
            if link.receive():
                break
            link.send()
            sim.peek()
            import time
            time.sleep(0.002)
        assert link.counts["applied"] >= 1, "the client never answered"
        stats = run_realtime(sim, period=0.002, duration=1.5, link=link)
    finally:
        link.close()
        out, _ = proc.communicate(timeout=30)      # the client stops 2 s after the last packet
    client = json.loads(out.strip().splitlines()[-1])
    assert stats["frames"] == 750
    c = stats["udp"]
    assert c["malformed"] == 0 and c["applied"] > 100 and c["sent"] >= 750
    assert client["received"] > 100 and client["round_trips"] > 50
    t = sim.time
    law = 5.0 * min(1.0, t / 2.0)
    out = sim.step(0)
    assert out["left.sprocket.speed"] == out["right.sprocket.speed"]
    assert law - 0.5 < out["left.sprocket.speed"] <= law
    # and the client saw the model's outputs: its last packet's time is the model's end
    assert client["last_time"] == pytest.approx(t, abs=0.01)


def test_bad_packets_are_counted_and_the_last_good_input_holds():
    sim = _sim(0.1)
    link = UdpLink(sim, ("127.0.0.1", 0), None, INPUTS, OUTPUTS)
    tx = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
    to = ("127.0.0.1", link.port)
    try:
        good = pack(10, 0, 0.0, [1.0, 2.0])
        for data in (good,                                   # applied (first: seq starts at 10)
                     b"garbage",                             # too short
                     b"XXXX" + good[4:],                     # wrong magic
                     good[:4] + b"\x02\x00" + good[6:],      # version 2
                     pack(11, 0, 0.0, [1.0, 2.0, 3.0]),      # three values for two inputs
                     good[:-3],                              # cut short
                     pack(11, 0, 0.0, [np.inf, 0.0]),        # a value the model refuses
                     good,                                   # seq 10 again: duplicated
                     pack(14, 0, 0.0, [3.0, np.nan]),        # applied; 11-13 lost; NaN holds
                     pack(12, 0, 0.0, [9.0, 9.0])):          # older than 14: late
            tx.sendto(data, to)
        import time
        deadline = time.monotonic() + 5.0
        while link.counts["received"] < 10 and time.monotonic() < deadline:
            link.receive()
    finally:
        tx.close()
        link.close()
    c = link.counts
    assert (c["received"], c["applied"], c["malformed"], c["duplicated"], c["late"], c["lost"]) == (10, 2, 6, 1, 1, 3)
    out = sim.step(1)
    assert (out["left.sprocket.speed"], out["right.sprocket.speed"]) == (3.0, 2.0)


def test_bad_io_names_are_spec_errors():
    sim = _sim(0.1)
    with pytest.raises(SpecError, match="io.inputs"):
        UdpLink(sim, ("127.0.0.1", 0), None, ["left.tensioner.setpoint"], OUTPUTS)
    with pytest.raises(SpecError, match=r"io.outputs\[1\]"):
        UdpLink(sim, ("127.0.0.1", 0), None, INPUTS, ["chassis.pos.x", "chassis.warp"])
