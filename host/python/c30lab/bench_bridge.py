"""Bridge throughput (docs/performance.md): SCARA samples per second through
(a) the Machine's mailbox API from Python, no bus, and (b) c30lab.bridge on a
python-can virtual bus with c30lab.bus_host's plant, bridge in a thread.

    python -m c30lab.bench_bridge --firmware build/firmware/scara.out --samples 2000
"""
import argparse
import threading
import time

import numpy as np

from . import _emu, bridge, bus_host, c30float, protocol as P


def direct(firmware, samples):
    m = _emu.Machine()
    m.load(firmware)
    m.run_until_idle(1_000_000)
    for joint, (kp, kit, kd) in enumerate(bus_host.pid_gains(j) for j in bus_host.INERTIA):
        m.post(P.MSG_CONFIG, [joint, P.CTRL_PID, *c30float.from_float64([kp, kit, kd, 0.0])])
        m.run_until_idle(m.cycle + 200_000)
    words = np.concatenate([[0], c30float.from_float64(np.full(20, 0.1))]).astype(np.uint32).tolist()
    m.take_replies()
    start = time.perf_counter()
    for k in range(samples):
        words[0] = k
        m.run_until(m.cycle + 20_000 - m.cycle % 20_000)
        m.post(P.MSG_SAMPLE, words)
        m.run_until_idle(m.cycle + 20_000)
        m.take_replies()
    return samples / (time.perf_counter() - start)


def virtual(firmware, samples):
    m = _emu.Machine()
    m.load(firmware)
    dsp, host = bridge.open_bus("virtual", "c30bench"), bridge.open_bus("virtual", "c30bench")
    b = bridge.Bridge(m, dsp, period_cycles=20_000)
    stop = []

    def serve():
        while not stop:
            msg = dsp.recv(0.05)
            if msg is not None:
                b.handle(msg)

    t = threading.Thread(target=serve)
    t.start()
    try:
        r = bus_host.run_plant(bus_host.BusHost(host), samples=samples)
    finally:
        stop.append(1)
        t.join()
        dsp.shutdown()
        host.shutdown()
    return r["samples_per_second"]


def main(argv=None):
    p = argparse.ArgumentParser(prog="c30lab.bench_bridge", description=__doc__.splitlines()[0])
    p.add_argument("--firmware", required=True)
    p.add_argument("--samples", type=int, default=2000)
    a = p.parse_args(argv)
    d, v = direct(a.firmware, a.samples), virtual(a.firmware, a.samples)
    print(f"mailbox API from Python: {d:.0f} samples/s ({2 * d:.0f} messages/s)")
    print(f"bridge, virtual bus:     {v:.0f} samples/s ({2 * v:.0f} messages/s, {3 * v:.0f} frames/s)")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
