"""On the same inputs, the module gives the same bits as the nlcwfs command."""
import json

import numpy as np
from astropy.io import fits

import nlcwfs
from conftest import SMALL, flags_of, read_fits, same_bits


def test_design_is_the_commands_json(cli):
    kw = {"diameter": 1.5, "wavelength": 633e-9, "dr0": 6, "px_per_r0": 4.5, "to_diameters": [2, 8.2]}
    rc, out, err = cli("design", "--json", *flags_of(kw))
    assert rc == 0, err
    assert nlcwfs.design(**kw) == json.loads(out)


def test_screen_has_the_commands_bits(cli, tmp_path):
    kw = {"seed": 7, "L0": 20.0, "l0": 0.002, "subharmonics": 2}
    rc, _, err = cli("screen", "--n=96", "--dx=0.01", "--r0=0.05", *flags_of(kw), "--out", str(tmp_path / "s.fits"))
    assert rc == 0, err
    s = nlcwfs.screen(96, 0.01, 0.05, **kw)
    assert s.shape == (96, 96) and s.dtype == np.float64 and s.flags.c_contiguous
    assert same_bits(s, read_fits(tmp_path / "s.fits"))


def test_propagate_has_the_commands_bits(cli, tmp_path):
    n = 64
    y, x = np.mgrid[0:n, 0:n] - n / 2
    u = np.exp(-(x**2 + y**2) / 200.0) * np.exp(1j * 0.05 * x * np.sin(y / 5.0))
    fits.PrimaryHDU(np.stack([u.real, u.imag])).writeto(tmp_path / "u.fits")
    for extra in ({}, {"fft": "kiss", "band_limit": True}):
        rc, _, err = cli("propagate", "--in", str(tmp_path / "u.fits"), "--z=-40.0", "--dx=0.001",
                         "--wavelength=6e-07", *flags_of(extra), "--out", str(tmp_path / "v.fits"), "--json")
        assert rc == 0, err
        v = nlcwfs.propagate(u, -40.0, 0.001, 6e-7, **extra)
        assert v.dtype == np.complex128 and v.shape == (n, n)
        ref = read_fits(tmp_path / "v.fits")
        assert same_bits(v, (ref[0] + 1j * ref[1]).astype(np.complex128))
        (tmp_path / "v.fits").unlink()


def test_arrays_come_out_without_a_copy():
    s = nlcwfs.screen(32, 0.01, 0.05)
    assert not s.flags.owndata and s.flags.c_contiguous  # the model's array, handed over
    sensor = nlcwfs.Sensor(**SMALL, planes=np.array([-4e4, 4e4, -5e4, 5e4]))
    assert sensor.planes == [-4e4, 4e4, -5e4, 5e4]
    r = sensor.reconstruct(sensor.simulate(sensor.screen(0)))
    for view in (r.phase, r.unwrapped, r.field):
        assert view.base is r and not view.flags.writeable


def test_simulate_has_the_commands_bits_with_noise(cli, tmp_path):
    kw = dict(SMALL, poisson=True, read_noise=2.0, photons=1e6)
    rc, _, err = cli("simulate", *flags_of(kw), "--screens=2", "--out", str(tmp_path / "sim"))
    assert rc == 0, err
    sensor = nlcwfs.Sensor(**kw)
    assert sensor.screen(1).shape == (sensor.fine_n, sensor.fine_n) == (128, 128)
    for s in (0, 1):
        intensities = sensor.simulate(sensor.screen(s), screen=s)
        assert intensities.shape == (len(sensor.planes), sensor.n, sensor.n)
        assert same_bits(intensities, read_fits(tmp_path / "sim" / f"intensities_s{s:03d}.fits"))


def reconstruct_both(cli, tmp_path, engine, kw, initial=None):
    """The command's reconstruction of screen 0 (its FITS and metrics) and the module's."""
    extra = ["--engine", engine]
    if initial is not None:
        fits.PrimaryHDU(initial).writeto(tmp_path / "initial.fits")
        extra += ["--initial", str(tmp_path / "initial.fits")]
    rc, out, err = cli("reconstruct", *flags_of(kw), *extra, "--out", str(tmp_path / "rec"), "--json")
    assert rc == 0, err
    sensor = nlcwfs.Sensor(**kw)
    truth = sensor.screen(0)
    r = sensor.reconstruct(sensor.simulate(truth), engine=engine, initial=initial)
    return json.loads(out), r, r.score(truth)


def assert_same_reconstruction(tmp_path, metrics, r, score):
    per = metrics["per_screen"][0]
    assert same_bits(r.phase, read_fits(tmp_path / "rec/reconstructed_phase.fits")[0])
    assert same_bits(r.unwrapped, read_fits(tmp_path / "rec/unwrapped_phase.fits")[0])
    assert same_bits(score.residual, read_fits(tmp_path / "rec/residual_phase.fits")[0])
    assert (r.iterations, r.converged) == (per["iterations"], per["converged"])
    assert (score.rms_wfe_nm, score.rms_wfe_wrapped_nm, score.strehl) == (
        per["rms_wfe_nm"], per["rms_wfe_wrapped_nm"], per["strehl"])


def test_reconstruct_double_has_the_commands_bits(cli, tmp_path):
    metrics, r, score = reconstruct_both(cli, tmp_path, "double", SMALL)
    assert_same_reconstruction(tmp_path, metrics, r, score)
    assert r.saturations is None and r.engine == "double"


def test_reconstruct_double_from_an_initial_phase_has_the_commands_bits(cli, tmp_path):
    start = nlcwfs.Sensor(**SMALL).screen(3)[::2, ::2].copy()  # a 64 x 64 phase, not the truth
    metrics, r, score = reconstruct_both(cli, tmp_path, "double", SMALL, initial=start)
    assert_same_reconstruction(tmp_path, metrics, r, score)


def test_reconstruct_fixed_has_the_commands_bits(cli, tmp_path):
    metrics, r, score = reconstruct_both(cli, tmp_path, "fixed", SMALL)
    assert_same_reconstruction(tmp_path, metrics, r, score)
    per = metrics["per_screen"][0]
    assert (r.saturations, r.detector_saturations) == (per["saturations"], per["detector_saturations"])
