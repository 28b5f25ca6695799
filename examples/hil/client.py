"""Sample UDP client for ``grouser realtime --udp`` (packet layout: src/grouser/hil/udp.py).

Start the model, then this client (or the other way round), on one machine:

    grouser realtime m113_flat --duration 20 --udp 25001 --send 127.0.0.1:25002 \
        --inputs left.sprocket.speed,right.sprocket.speed --outputs chassis.pos.x,chassis.vel.x
    python examples/hil/client.py --listen 25002 --model 127.0.0.1:25001 --frames 2000

Each output packet that arrives is answered with one input packet: here both sprockets ramped to
5 rad/s over the first 2 s of simulated time. The client prints, at the end, the packets it got,
the round trip (an input sent -> the first output whose ack says it was applied) p50/p99, and
the last outputs. Replace ``inputs_for`` with the hardware's or the controller's own law.
"""
from __future__ import annotations

import argparse
import json
import time

import numpy as np

from grouser.hil.udp import UdpClient, parse_address


def inputs_for(t: float, outputs: np.ndarray) -> list[float]:
    omega = 5.0 * min(1.0, t / 2.0)
    return [omega, omega]


def run(listen: int, model: tuple[str, int], frames: int, timeout: float = 2.0, law=inputs_for) -> dict:
    """Answer up to ``frames`` output packets; stop at the first ``timeout`` s without one."""
    client = UdpClient(listen, model)
    sent_at: dict[int, float] = {}
    rtt = []
    got = 0
    last = None
    acked = 0
    try:
        while got < frames:
            p = client.receive(timeout)
            if p is None:
                break
            now = time.perf_counter()
            got += 1
            seq, ack, t, values = p
            if ack > acked and ack in sent_at:
                rtt.append(now - sent_at.pop(ack))
                acked = ack
            last = (t, values.tolist())
            s = client.send(law(t, values), t)
            sent_at[s] = time.perf_counter()
    finally:
        client.close()
    q = (lambda p: float(np.percentile(rtt, p))) if rtt else (lambda p: float("nan"))
    return {"received": got, "round_trips": len(rtt), "rtt_p50": q(50), "rtt_p99": q(99),
            "last_time": last[0] if last else None, "last_outputs": last[1] if last else None}


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--listen", type=int, default=25002, help="UDP port to receive outputs on")
    ap.add_argument("--model", default="127.0.0.1:25001", help="HOST:PORT the model listens on")
    ap.add_argument("--frames", type=int, default=1000)
    args = ap.parse_args()
    print(json.dumps(run(args.listen, parse_address(args.model, "--model"), args.frames)))


if __name__ == "__main__":
    main()
