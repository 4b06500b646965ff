"""Shared fixtures of the Python tests (CTest label python, scripts/pytest.sh).

The module comes from PYTHONPATH (build/python); the command it is compared
with from NLCWFS_EXE (build/apps/nlcwfs/nlcwfs by default). FITS files are
read with astropy (python3-astropy)."""
import os
import pathlib
import subprocess

import numpy as np
import pytest
from astropy.io import fits

ROOT = pathlib.Path(__file__).resolve().parents[2]

# A small sensor that the fixed engine supports (n = 64): D/r0 = 4 at 4 px
# per r0 (a 16 px pupil), truth at 2x oversampling, the design's planes.
SMALL = {"dr0": 4, "px_per_r0": 4, "n": 64, "oversample": 2, "seed": 5}


def flags_of(keywords):
    """Keywords as the command's flags: px_per_r0=4 -> --px-per-r0=4."""
    out = []
    for key, value in keywords.items():
        flag = "--" + key.replace("_", "-")
        if value is True:
            out.append(flag)
        elif isinstance(value, (list, tuple)):
            out.append(flag + "=" + ",".join(repr(v) for v in value))
        else:
            out.append(flag + "=" + (repr(value) if isinstance(value, float) else str(value)))
    return out


@pytest.fixture(scope="session")
def exe():
    path = pathlib.Path(os.environ.get("NLCWFS_EXE", ROOT / "build/apps/nlcwfs/nlcwfs"))
    assert path.is_file(), f"the nlcwfs binary is not at {path}; build it or set NLCWFS_EXE"
    return str(path)


@pytest.fixture
def cli(exe):
    """Runs the command; returns (exit status, stdout, stderr)."""

    def run(*args):
        p = subprocess.run([exe, *args], capture_output=True, text=True, timeout=120)
        return p.returncode, p.stdout, p.stderr

    return run


def read_fits(path):
    """The first HDU's data as native-endian float64 (FITS stores big-endian)."""
    with fits.open(path) as f:
        return np.ascontiguousarray(f[0].data, dtype=np.float64)


def same_bits(a, b):
    a, b = np.asarray(a), np.asarray(b)
    return a.shape == b.shape and a.dtype == b.dtype and a.tobytes() == b.tobytes()
