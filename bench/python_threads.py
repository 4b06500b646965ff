#!/usr/bin/env python3
"""Reconstructions from Python threads: the module releases the GIL while the
GS loop runs, so T threads reconstruct T frames at once. Prints the wall
time of the same frames on 1 and on 2 threads, the speed-up, and the
process's CPU time over the wall time of each (above 1: threads ran at
once; on a machine shared with other work the speed-up says less).

    PYTHONPATH=build/python /usr/bin/python3 bench/python_threads.py [--frames 8] [--engine double]
"""
import argparse
import time
from concurrent.futures import ThreadPoolExecutor

import nlcwfs


def wall_time(sensor, frames, engine, threads):
    start, cpu = time.perf_counter(), time.process_time()
    with ThreadPoolExecutor(max_workers=threads) as pool:
        results = list(pool.map(lambda f: sensor.reconstruct(f, engine=engine), frames))
    wall = time.perf_counter() - start
    return wall, (time.process_time() - cpu) / wall, results


def main():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--frames", type=int, default=8)
    p.add_argument("--engine", choices=["double", "fixed"], default="double")
    a = p.parse_args()
    # The main job's sensor (D/r0 = 8, 4 px per r0, n = 128).
    sensor = nlcwfs.Sensor(dr0=8, px_per_r0=4, oversample=2)
    frames = [sensor.simulate(sensor.screen(s)) for s in range(a.frames)]
    wall_time(sensor, frames[:1], a.engine, 1)  # FFT plans and wisdom made once, outside the timing
    one, cpu_one, serial = wall_time(sensor, frames, a.engine, 1)
    two, cpu_two, threaded = wall_time(sensor, frames, a.engine, 2)
    same = all((s.phase == t.phase).all() for s, t in zip(serial, threaded))
    print(f"{a.frames} frames, n = {sensor.n}, {a.engine} engine: 1 thread {one:.3f} s, 2 threads {two:.3f} s, "
          f"speed-up {one / two:.2f}x, CPU/wall {cpu_one:.2f} and {cpu_two:.2f}, same phases: {same}")


if __name__ == "__main__":
    main()
