"""The closed-loop example (examples/closed_loop.py) for 20 frames: the loop
must close (the residual falls well below the turbulence). And threads: the
GIL is released while a frame is reconstructed, and reconstructions in
threads give the serial results."""
import importlib.util
import threading
import time

import numpy as np

import nlcwfs
from conftest import ROOT, SMALL, same_bits


def load_example():
    spec = importlib.util.spec_from_file_location("closed_loop", ROOT / "examples/closed_loop.py")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def test_closed_loop_of_20_frames_closes():
    example = load_example()
    flags = {k: v for k, v in SMALL.items() if k != "seed"}
    residual, open_loop = example.closed_loop(frames=20, **flags)
    print("\nclosed-loop residual, nm RMS per frame:", " ".join(f"{r:.1f}" for r in residual))
    print(f"frames 10-19: open loop {np.mean(open_loop[10:]):.1f} nm, closed loop {np.mean(residual[10:]):.1f} nm")
    assert len(residual) == 20 and np.all(np.isfinite(residual))
    assert residual[0] == open_loop[0]  # nothing corrected yet
    # The flow moves one detector pixel a frame: the lag leaves about a third (measured 0.32).
    assert np.mean(residual[10:]) < 0.5 * np.mean(open_loop[10:])
    # Without flow only the reconstruction and the actuator fit remain (measured 5%).
    frozen, still = example.closed_loop(frames=20, shift_px=0, **flags)
    assert np.mean(frozen[10:]) < 0.1 * np.mean(still[10:])


def test_reconstructions_in_threads_match_the_serial_ones():
    sensor = nlcwfs.Sensor(**SMALL)
    frames = [sensor.simulate(sensor.screen(s)) for s in range(4)]
    serial = [sensor.reconstruct(f).phase for f in frames]
    threaded = [None] * len(frames)

    def work(i):
        threaded[i] = sensor.reconstruct(frames[i]).phase

    threads = [threading.Thread(target=work, args=(i,)) for i in range(len(frames))]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    assert all(same_bits(a, b) for a, b in zip(serial, threaded))


def test_python_runs_while_a_thread_reconstructs():
    # With the GIL held for a whole reconstruction, this thread would stall
    # for all of it; released, it only waits for the scheduler. All 20 loops
    # (tol 0): the default method converges in a few, and a call of a few
    # milliseconds is within a loaded scheduler's gaps.
    sensor = nlcwfs.Sensor(**SMALL, tol=0.0)
    frame = sensor.simulate(sensor.screen(0))
    start = time.perf_counter()
    sensor.reconstruct(frame, engine="fixed")
    call = time.perf_counter() - start
    done = threading.Event()

    def work():
        sensor.reconstruct(frame, engine="fixed")
        sensor.reconstruct(frame, engine="fixed")
        done.set()

    worker = threading.Thread(target=work)
    last, gap, steps = time.perf_counter(), 0.0, 0
    worker.start()
    while not done.is_set():
        now = time.perf_counter()
        gap, last, steps = max(gap, now - last), now, steps + 1
    worker.join()
    print(f"\none fixed reconstruction {call:.3f} s; meanwhile {steps} steps here, longest stall {gap:.4f} s")
    assert gap < 0.5 * call
