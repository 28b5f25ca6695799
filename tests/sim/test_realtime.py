"""The pacer's accounting of overruns (sim/realtime.py run_realtime): a frame whose own work
needs more CPU than its period is the loop's overrun, with the frames that catch up after it; a
frame whose core was taken from it (here: the thread put to sleep, which its CPU clock does not
count, as it does not count a hypervisor's steal) is the machine's."""
import os
import time

import pytest

import grouser
from grouser.sim.realtime import run_realtime, steal_seconds

PERIOD = 2e-3


def _sim():
    return grouser.Simulation(grouser.load_scenario({
        "vehicle": "m113", "track_model": "massless", "terrain": {"type": "plane"},
        "duration": 0.2, "step": 0.002, "output_step": 0.02}))


def _run(hold):
    """40 frames with ``hold(k)`` in each frame's computing."""
    def slack(k, deadline, overruns):
        hold(k)
        return False
    return run_realtime(_sim(), PERIOD, duration=40 * PERIOD, slack=slack)


def test_a_frame_that_burns_more_cpu_than_its_period_is_the_loops_own_overrun():
    def burn(k):
        if k == 10:
            t = time.thread_time()
            while time.thread_time() - t < 3.5 * PERIOD:   # CPU work: 3.5 periods
                pass
    stats = _run(burn)
    # Frame 10 ends 2.5 periods late; frames 11 and 12 catch up past their deadlines too (the
    # shared machine may add a few of its own elsewhere, never these).
    assert stats["overruns"] >= 3, stats
    assert stats["overruns_platform"] <= stats["overruns"] - 3, stats


def test_a_frame_whose_core_is_taken_is_the_machines_overrun():
    def taken(k):
        if k == 10:
            time.sleep(3.5 * PERIOD)                        # off the CPU: 3.5 periods
    stats = _run(taken)
    assert stats["overruns"] >= 3, stats
    # Every overrun here needed less CPU than its period, unless the machine was so loaded that
    # a 2 ms frame of a massless step took over 2 ms of CPU, which the CPU clock would show.
    assert stats["compute_cpu_p99"] < PERIOD, stats
    assert stats["overruns_platform"] == stats["overruns"], stats


def test_steal_is_read_where_the_os_reports_it():
    s = steal_seconds()
    if s is None:
        pytest.skip("no /proc/stat here")
    assert s >= 0.0
    stats = _run(lambda k: None)
    # stolen CPU seconds summed over the CPUs: at most the wall time on each of them
    assert stats["steal"] is not None and 0.0 <= stats["steal"] <= stats["wall_time"] * os.cpu_count() + 0.02, stats


def test_the_platform_stall_probe_counts_consistently():
    from grouser.bench import platform_stalls

    row = platform_stalls(seconds=0.3)
    assert row["seconds"] == pytest.approx(0.3, abs=0.01)
    counts = [row[f"gaps_over_{b}"] for b in ("0.1ms", "0.5ms", "1ms", "10ms")]
    assert counts == sorted(counts, reverse=True), row
    # every gap counted is at least 0.1 ms and at most the longest
    assert row["gaps_over_0.1ms"] * 1e-4 <= row["lost"] + 1e-12, row
    assert row["lost"] <= row["gaps_over_0.1ms"] * row["longest_gap"] + 1e-12, row
