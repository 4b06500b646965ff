#!/usr/bin/env python3
"""A closed adaptive-optics loop around the nlcwfs reconstructor.

A frozen-flow turbulence screen moves across the pupil by a few fine pixels
each frame. Each frame the sensor sees the turbulence minus the correction
applied so far, the reconstructor estimates that residual phase, and the
correction (a deformable mirror with one actuator per detector pixel) adds a
gain times the estimate. Prints the residual wavefront (nm RMS over the
pupil, piston removed) frame by frame and plots it against the frame number.

    PYTHONPATH=build/python /usr/bin/python3 examples/closed_loop.py --out closed_loop.png
"""
import argparse

import numpy as np

import nlcwfs


def residual_nm(phase, pupil, wavelength):
    """RMS of a detector-pitch phase over the pupil, piston removed, in nm."""
    v = phase[pupil]
    return float(np.sqrt(np.mean((v - v.mean()) ** 2)) * wavelength / (2 * np.pi) * 1e9)


def bin_mean(fine, k):
    n = fine.shape[0] // k
    return fine.reshape(n, k, n, k).mean(axis=(1, 3))


def closed_loop(frames=20, gain=0.6, shift_px=2, engine="double", seed=11, **flags):
    """Runs the loop; returns the residual (nm) before each frame's correction
    and the open-loop turbulence (nm) of the same frames."""
    sensor = nlcwfs.Sensor(**flags)
    k, fine_n = sensor.oversample, sensor.fine_n
    # One screen twice as wide as the pupil grid: the flow shifts a window along it.
    wide = nlcwfs.screen(2 * fine_n, sensor.fine_dx, sensor.r0, seed=seed)
    correction = np.zeros((fine_n, fine_n))
    residual, open_loop = [], []
    for frame in range(frames):
        x0 = (frame * shift_px) % fine_n
        turbulence = np.ascontiguousarray(wide[:fine_n, x0:x0 + fine_n])
        seen = turbulence - correction
        residual.append(residual_nm(bin_mean(seen, k), sensor.pupil, sensor.wavelength))
        open_loop.append(residual_nm(bin_mean(turbulence, k), sensor.pupil, sensor.wavelength))
        r = sensor.reconstruct(sensor.simulate(seen), engine=engine)
        # The estimate is on the detector grid: each actuator covers a K x K block of the fine grid.
        correction += gain * np.kron(r.unwrapped * sensor.pupil, np.ones((k, k)))
    return residual, open_loop


def main():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--frames", type=int, default=20)
    p.add_argument("--gain", type=float, default=0.6)
    p.add_argument("--engine", choices=["double", "fixed"], default="double")
    p.add_argument("--out", default="closed_loop.png", help="PNG of the residual against frame number")
    a = p.parse_args()
    # The main job's sensor (D/r0 = 8, 4 px per r0, n = 128), truth at 2x oversampling.
    residual, open_loop = closed_loop(a.frames, a.gain, engine=a.engine, dr0=8, px_per_r0=4, oversample=2)
    for frame, (r, o) in enumerate(zip(residual, open_loop)):
        print(f"frame {frame:3d}  residual {r:8.2f} nm  open loop {o:8.2f} nm")

    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from matplotlib.ticker import MaxNLocator

    fig, ax = plt.subplots(figsize=(6, 4))
    ax.semilogy(open_loop, "o--", label="open loop (turbulence)")
    ax.semilogy(residual, "o-", label=f"closed loop, gain {a.gain}, {a.engine} engine")
    ax.xaxis.set_major_locator(MaxNLocator(integer=True))
    ax.set_xlabel("frame number")
    ax.set_ylabel("residual wavefront error (nm RMS, pupil)")
    ax.set_title("nlcwfs closed loop, frozen flow")
    ax.legend()
    fig.tight_layout()
    fig.savefig(a.out, dpi=120)
    print(f"wrote {a.out}")


if __name__ == "__main__":
    main()
