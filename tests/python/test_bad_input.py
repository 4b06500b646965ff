"""Bad input raises ValueError, with the command's message where the
command has the same input."""
import numpy as np
import pytest

import nlcwfs
from conftest import SMALL, flags_of

PREFIX = "nlcwfs: error: "


def cli_message(cli, *args):
    rc, _, err = cli(*args)
    assert rc == 2, err
    line = err.strip().splitlines()[-1]
    assert line.startswith(PREFIX), err
    return line[len(PREFIX):]


@pytest.mark.parametrize("kw", [{"dr0": -1}, {"diameter": 1e308}, {"px_per_r0": 0.1}, {"to_diameters": [1, -2]}])
def test_design_refuses_like_the_command(cli, kw):
    with pytest.raises(ValueError) as e:
        nlcwfs.design(**kw)
    assert str(e.value) == cli_message(cli, "design", *flags_of(kw))


@pytest.mark.parametrize("kw", [{"n": 7}, {"r0": 0}, {"seed": -3}, {"subharmonics": 4}])
def test_screen_refuses_like_the_command(cli, tmp_path, kw):
    args = dict({"n": 32, "dx": 0.01, "r0": 0.05}, **kw)
    with pytest.raises(ValueError) as e:
        nlcwfs.screen(args.pop("n"), args.pop("dx"), args.pop("r0"), **args)
    full = dict({"n": 32, "dx": 0.01, "r0": 0.05}, **kw)
    assert str(e.value) == cli_message(cli, "screen", *flags_of(full), "--out", str(tmp_path / "s.fits"))


def test_propagate_refuses_bad_values(cli, tmp_path):
    u = np.ones((16, 16), dtype=complex)
    with pytest.raises(ValueError) as e:
        nlcwfs.propagate(u, 1.0, -0.001)
    assert str(e.value) == cli_message(cli, "propagate", "--in", "u.fits", "--z=1", "--dx=-0.001", "--out", "v.fits")
    with pytest.raises(ValueError, match="the field is zero everywhere"):
        nlcwfs.propagate(np.zeros((16, 16), dtype=complex), 1.0, 0.001)
    with pytest.raises(ValueError, match="allowed: a square"):
        nlcwfs.propagate(np.ones((16, 8), dtype=complex), 1.0, 0.001)
    with pytest.raises(ValueError, match="allowed: kiss or fftw|fft"):
        nlcwfs.propagate(u, 1.0, 0.001, fft="fast")


@pytest.mark.parametrize("kw", [{"n": 7}, {"planes": [1.0, 1.0]}, {"oversample": 17}, {"max_iter": 0},
                                {"dr0": 4, "px_per_r0": 4, "n": 10}, {"fft": "fast"}])
def test_sensor_refuses_like_the_command(cli, tmp_path, kw):
    with pytest.raises(ValueError) as e:
        nlcwfs.Sensor(**kw)
    assert str(e.value) == cli_message(cli, "reconstruct", *flags_of(kw), "--out", str(tmp_path / "rec"))


def test_sensor_refuses_an_unknown_keyword_and_a_value_for_an_on_off_flag():
    with pytest.raises(ValueError, match="unknown keyword 'pixels'; allowed: diameter, wavelength"):
        nlcwfs.Sensor(pixels=4)
    with pytest.raises(ValueError, match="poisson = 1: allowed: True or False"):
        nlcwfs.Sensor(poisson=1)


def test_reconstruct_refuses_like_the_command(cli, tmp_path):
    sensor = nlcwfs.Sensor(**SMALL)
    intensities = sensor.simulate(sensor.screen(0))
    with pytest.raises(ValueError) as e:
        sensor.reconstruct(intensities, engine="single")
    assert str(e.value) == cli_message(cli, "reconstruct", *flags_of(SMALL), "--engine", "single")
    wide = nlcwfs.Sensor(**SMALL, data_bits=40)
    with pytest.raises(ValueError) as e:
        wide.reconstruct(intensities)
    assert str(e.value) == cli_message(cli, "reconstruct", *flags_of(SMALL), "--data-bits=40")
    with pytest.raises(ValueError) as e:
        wide.reconstruct(intensities, engine="fixed")
    assert str(e.value) == cli_message(cli, "reconstruct", *flags_of(SMALL), "--data-bits=40", "--engine=fixed")
    odd = dict(SMALL, n=66)
    with pytest.raises(ValueError) as e:
        nlcwfs.Sensor(**odd).reconstruct(np.ones((4, 66, 66)), engine="fixed")
    assert str(e.value) == cli_message(cli, "reconstruct", *flags_of(odd), "--engine=fixed")
    with pytest.raises(ValueError, match="fixed engine always starts from a flat phase"):
        sensor.reconstruct(intensities, engine="fixed", initial=np.zeros((64, 64)))


def test_arrays_of_the_wrong_shape_are_refused():
    sensor = nlcwfs.Sensor(**SMALL)
    with pytest.raises(ValueError, match=r"intensities: shape \(3, 64, 64\); allowed: \(4, 64, 64\)"):
        sensor.reconstruct(np.ones((3, 64, 64)))
    with pytest.raises(ValueError, match=r"intensities: a 2-D array; allowed: shape \(P, N, N\)"):
        sensor.reconstruct(np.ones((64, 64)))
    with pytest.raises(ValueError, match="phase screen is 64 x 64, the oversampled grid needs 128 x 128"):
        sensor.simulate(np.zeros((64, 64)))
    with pytest.raises(ValueError, match="intensities: every intensity is zero; allowed: planes that hold light"):
        sensor.reconstruct(np.zeros((4, 64, 64)))
    with pytest.raises(ValueError, match="intensity plane 1 holds NaN or Inf"):
        sensor.reconstruct(np.full((4, 64, 64), np.nan))
    with pytest.raises(ValueError, match="initial: phase is 32 x 32, the grid is 64 x 64"):
        sensor.reconstruct(np.ones((4, 64, 64)), initial=np.zeros((32, 32)))
    r = sensor.reconstruct(sensor.simulate(sensor.screen(0)))
    with pytest.raises(ValueError, match="truth: phase is 64 x 64; allowed: the phase given to simulate, 128 x 128"):
        r.score(np.zeros((64, 64)))
    with pytest.raises(ValueError, match="screen = -1: allowed: 0 to"):
        sensor.screen(-1)


def test_sensor_warns_like_the_command(cli, tmp_path):
    # 3 px per r0 warns (below the paper's 4-5); the design's planes no longer
    # do at D/r0 = 4 (Z_far >= 2 Z_T, model/design.hpp).
    coarse = dict(SMALL, px_per_r0=3)
    rc, _, err = cli("simulate", *flags_of(coarse), "--out", str(tmp_path / "sim"))
    assert rc == 0, err
    expected = [line[len("nlcwfs: warning: "):] for line in err.splitlines() if line.startswith("nlcwfs: warning: ")]
    assert expected, err
    with pytest.warns(UserWarning) as caught:
        nlcwfs.Sensor(**coarse)
    assert [str(w.message) for w in caught] == expected
