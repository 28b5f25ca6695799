"""Generated ground: obstacles as profiles, and ISO 8608 random roads as profiles or grids.

Pure NumPy. Obstacles (stairs, a step, a cosine bump, a trapezoidal ditch) are piecewise-linear
profiles z(x), ground at z = 0 before them; a repeated x is a vertical riser.

Random roads follow ISO 8608:1995 ("Mechanical vibration - Road surface profiles - Reporting of
measured data"), Table 1: displacement PSD Gd(n) = Gd(n0) (n / n0)^-2 with n0 = 0.1 cycles/m and
Gd(n0) = 16e-6 m^3 for class A, four times more per class up to H (4^7 * 16e-6 m^3), the
geometric mean of each class. The road is a sum of cosines of random phase at the frequencies
k / L of a road of length L (the spectral representation of Shinozuka and Jan 1972), summed by one
inverse FFT. Each cosine carries the PSD integrated over its frequency bin, clipped to the ISO
8608 band 0.011 <= n <= 2.83 cycles/m, so the road's variance equals the band integral
Gd(n0) n0^2 (1/n_lo - 1/n_hi) exactly. A seeded numpy Generator draws the phases: the same seed
gives the same road.
"""
from __future__ import annotations

import math

import numpy as np

#: ISO 8608 reference spatial frequency, cycles/m.
ISO_N0 = 0.1
#: ISO 8608 spatial-frequency band of the classification, cycles/m.
ISO_BAND = (0.011, 2.83)
#: Gd(n0) of each class (ISO 8608 Table 1 geometric means), m^3.
ISO_GD0 = {c: 16e-6 * 4.0 ** k for k, c in enumerate("ABCDEFGH")}

#: Segments of a cosine bump: the chord error is h pi^2 / (4 * 512^2) < 1e-5 h.
BUMP_SEGMENTS = 512


def stairs(start: float, rise: float, run: float, steps: int, landing: float):
    """(x, z) of a flight of ``steps`` vertical risers of ``rise`` every ``run`` from x = start,
    the last one topped by a flat landing of length ``landing`` (m)."""
    k = np.arange(steps)
    xr = start + k * run
    x = np.concatenate([np.repeat(xr, 2), [xr[-1] + landing]])
    z = np.concatenate([np.stack([k * rise, (k + 1) * rise], axis=1).ravel(), [steps * rise]])
    return x, z


def step(start: float, height: float):
    """(x, z) of a vertical step of ``height`` (m, negative: down) at x = start."""
    return np.array([start, start]), np.array([0.0, height])


def bump(start: float, height: float, length: float):
    """(x, z) of a cosine bump z = h/2 (1 - cos(2 pi (x - start) / length)) on [start, start+length]."""
    s = np.linspace(0.0, 1.0, BUMP_SEGMENTS + 1)
    return start + length * s, 0.5 * height * (1.0 - np.cos(2.0 * np.pi * s))


def ditch(start: float, depth: float, width: float, wall_slope: float):
    """(x, z) of a trapezoidal ditch ``width`` wide at the top from x = start, ``depth`` deep,
    walls at ``wall_slope`` (rad) from horizontal. Raises ValueError if the walls meet above the
    bottom (width too small for the depth and slope)."""
    wall = depth / math.tan(wall_slope) if wall_slope < math.pi / 2 else 0.0
    if 2.0 * wall > width:
        raise ValueError(f"walls {wall:.3g} m wide each do not fit in a {width:.3g} m ditch")
    x = np.array([start, start + wall, start + width - wall, start + width])
    return x, np.array([0.0, -depth, -depth, 0.0])


def iso8608_psd(road_class: str, n):
    """Displacement PSD Gd(n) (m^3) of a class at spatial frequency n (cycles/m)."""
    return ISO_GD0[road_class] * (np.asarray(n, float) / ISO_N0) ** -2


def iso8608_variance(road_class: str, n_lo: float = ISO_BAND[0], n_hi: float = ISO_BAND[1]):
    """Variance (m^2) of a class's profile between n_lo and n_hi (cycles/m): integral of Gd."""
    return ISO_GD0[road_class] * ISO_N0 ** 2 * (1.0 / n_lo - 1.0 / n_hi)


def iso8608_paths(road_class: str, length: float, resolution: float, seed: int, paths: int = 1):
    """(x, z): ``paths`` independent profiles of a class, z of shape (paths, len(x)), x from 0 to
    ``length`` every ~``resolution`` m. Each starts at z = 0, so a flat lead-in joins smoothly."""
    n = max(int(round(length / resolution)), 4)
    dx = length / n
    dn = 1.0 / length
    k = np.arange(n // 2 + 1)
    nk = k * dn
    # Power of each bin [nk - dn/2, nk + dn/2] within the band; the Nyquist bin (k = n/2, n even)
    # would enter the inverse FFT at half weight, so it is left out.
    n_hi = min(ISO_BAND[1], 0.5 / dx)
    lo = np.clip(nk - 0.5 * dn, ISO_BAND[0], n_hi)
    hi = np.clip(nk + 0.5 * dn, ISO_BAND[0], n_hi)
    # Bins wholly outside the band have lo == hi and carry nothing.
    power = ISO_GD0[road_class] * ISO_N0 ** 2 * (1.0 / lo - 1.0 / hi)
    power[0] = 0.0
    if n % 2 == 0:
        power[-1] = 0.0
    amplitude = np.sqrt(2.0 * power)
    phase = np.random.default_rng(seed).uniform(0.0, 2.0 * np.pi, size=(paths, k.size))
    z = np.fft.irfft(0.5 * n * amplitude * np.exp(1j * phase), n=n, axis=1)
    # The sum of cosines has period L: closing the last sample onto the first keeps it continuous.
    z = np.concatenate([z, z[:, :1]], axis=1)
    return np.arange(n + 1) * dx, z - z[:, :1]


def iso8608_grid(road_class: str, length: float, width: float, resolution: float, seed: int,
                 gauge: float | None = None):
    """(x, y, z): an ISO 8608 road ``width`` wide centred on y = 0, z of shape (len(y), len(x)).

    Two independent profiles run along the wheel paths y = +gauge/2 (left) and -gauge/2 (right);
    gauge defaults to width/2. Between them z = cos(a) z_left + sin(a) z_right with a going from 0
    to pi/2 across: the variance stays that of the class at every y, the paths are uncorrelated,
    and the cross-section is smooth. Outside the paths the nearer path's profile extends.
    """
    gauge = 0.5 * width if gauge is None else gauge
    x, zp = iso8608_paths(road_class, length, resolution, seed, paths=2)
    ny = max(int(round(width / resolution)), 1) + 1
    y = np.linspace(-0.5 * width, 0.5 * width, ny)
    a = 0.5 * np.pi * np.clip((0.5 * gauge - y) / gauge, 0.0, 1.0)
    return x, y, np.cos(a)[:, None] * zp[0] + np.sin(a)[:, None] * zp[1]
