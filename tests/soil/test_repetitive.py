"""Unloading and reloading from the deepest sinkage reached (Madsen et al. 2010, eqs. 4.4-4.5)."""
import numpy as np
import pytest

from grouser.soil.bekker import bekker_pressure
from grouser.soil.params import SOIL_NCOL, SOIL_AU, SOIL_K0, SOIL_KC, SOIL_KPHI, SOIL_N, soil_params
from grouser.soil.repetitive import (plastic_sinkage, reload_pressure, soil_plastic_sinkage,
                                     soil_pressure, unload_slope)
from grouser.spec.soil import load_soil

EXACT = 1e-12
B = 0.2


def _row(name, **repetitive):
    s = load_soil(name)
    if repetitive:
        s = s.model_copy(update={"repetitive": s.repetitive.model_copy(update=repetitive)})
    return soil_params(s)


def _args(p):
    return p[SOIL_KC], p[SOIL_KPHI], p[SOIL_N], p[SOIL_K0], p[SOIL_AU]


@pytest.mark.parametrize("name, extra", [("dry_sand", {}), ("lete_sand", {"k0": 2e7}),
                                         ("heavy_clay", {}), ("snow", {"k0": 5e5, "A_u": 1e8})])
def test_unloading_and_reloading_follow_eq_4_4_exactly(name, extra):
    p = _row(name, **extra)
    k_c, k_phi, n, k0, A_u = _args(p)
    for z_u in (0.02, 0.05, 0.12):
        p_u = (k_c / B + k_phi) * z_u ** n
        k_u = k0 + A_u * z_u
        assert unload_slope(k0, A_u, z_u) == k_u
        assert k_u > p_u / z_u          # eq. 4.5 governs, not the secant guard
        z_p = plastic_sinkage(k_c, k_phi, n, k0, A_u, B, z_u)
        assert z_p == pytest.approx(z_u - p_u / k_u, rel=EXACT)
        # On the line: p = p_u - k_u (z_u - z), to round-off of p_u.
        for z in np.linspace(z_p, z_u, 21)[:-1]:
            expected = p_u - k_u * (z_u - z)
            assert reload_pressure(k_c, k_phi, n, k0, A_u, B, z_u, z) == pytest.approx(
                expected, rel=EXACT, abs=EXACT * p_u)
            assert soil_pressure(p, B, z_u, z) == reload_pressure(k_c, k_phi, n, k0, A_u, B, z_u, z)
        # Below the rut's surface the plate is off the soil; past z_u it is back on eq. 4.1.
        assert reload_pressure(k_c, k_phi, n, k0, A_u, B, z_u, z_p - 1e-4) == 0.0
        for z in (z_u, 1.01 * z_u, 2 * z_u):
            assert soil_pressure(p, B, z_u, z) == bekker_pressure(k_c, k_phi, n, B, z)
        # Continuous at z_u: the line ends at p_u.
        assert soil_pressure(p, B, z_u, z_u * (1 - 1e-15)) == pytest.approx(p_u, rel=1e-12)
        assert soil_plastic_sinkage(p, B, z_u) == z_p


def test_virgin_soil_is_the_bekker_curve():
    p = _row("dry_sand")
    assert p.shape == (SOIL_NCOL,)
    for z in (0.0, 0.003, 0.04):
        assert soil_pressure(p, B, 0.0, z) == bekker_pressure(p[SOIL_KC], p[SOIL_KPHI], p[SOIL_N], B, z)


def test_the_reload_line_is_stiffer_than_the_virgin_curve_for_dry_sand():
    # Unload-reload is the nearly elastic branch: at z_u = 5 cm the line's slope k_u = A_u z_u =
    # 2.5e7 N/m^3 against the virgin tangent n p_u / z_u = 1.6e6, so the rebound p_u / k_u
    # (~3 mm) is a small part of the sinkage.
    p = _row("dry_sand")
    z_u = 0.05
    p_u = soil_pressure(p, B, 0.0, z_u)
    k_u = unload_slope(p[SOIL_K0], p[SOIL_AU], z_u)
    assert k_u > 10 * p[SOIL_N] * p_u / z_u
    rebound = z_u - soil_plastic_sinkage(p, B, z_u)
    assert rebound == pytest.approx(p_u / k_u, rel=1e-12)
    assert 1e-3 < rebound < 5e-3


@pytest.mark.parametrize("name, z_u", [("heavy_clay", 0.005), ("dry_sand", 1e-3)])
def test_below_the_secant_the_soil_rebounds_to_its_surface_and_no_further(name, z_u):
    # Heavy clay, n = 0.11: eq. 4.5's k_u = A_u z_u = 2.5e6 N/m^3 at 5 mm, the secant p_u / z_u
    # 1.2e7; unloading along eq. 4.4 would cross p = 0 above the undisturbed surface. The guard
    # unloads along the secant instead: p = p_u z / z_u, no rut, 0 at z <= 0.
    p = _row(name)
    p_u = soil_pressure(p, B, 0.0, z_u)
    assert unload_slope(p[SOIL_K0], p[SOIL_AU], z_u) < p_u / z_u
    assert soil_plastic_sinkage(p, B, z_u) == 0.0
    for z in (0.1 * z_u, 0.5 * z_u, 0.9 * z_u):
        assert soil_pressure(p, B, z_u, z) == pytest.approx(p_u * z / z_u, rel=EXACT)
    assert soil_pressure(p, B, z_u, 0.0) == 0.0
    assert soil_pressure(p, B, z_u, -1e-3) == 0.0
    assert soil_plastic_sinkage(p, B, 0.0) == 0.0
