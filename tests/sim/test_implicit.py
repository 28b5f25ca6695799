"""RobSim's linearly implicit step (chassis/implicit.py; "Real-time model for simulation of
tracked vehicles", section 3.1): at a step three times the explicit step's stability limit the
massless M113's class D ride is stable and matches a 1 ms explicit reference, and on a linear
closed form (a hull heaving on its wheels' area-law contacts) the step's decay is the
theta-method's, where the explicit step at the same size grows.
"""
import numpy as np
import pytest

import grouser
from grouser.chassis.implicit import THETA
from grouser.errors import SpecError
from grouser.model import layout as L
from grouser.sim.run import build, prepare
from grouser.sim.step import run_steps_entry

STEP = 0.025            # implicit, s: 3.2 times the M113's explicit limit (7.9 ms)
BAND_STEP = 0.020       # the band's: 3.9 times its explicit limit (5.1 ms); its stretch, explicit, allows 21 ms
WINDOW = 1.0            # s: statistics after the rolling start's first second


def _ride(integrator, step, track_model):
    out = BAND_STEP if track_model == "band" else STEP
    sc = grouser.load_scenario("m113_iso_d", duration=6.0, step=step, output_step=out, integrator=integrator,
                               track_model=track_model)
    r = grouser.simulate(sc)
    keep = r.time >= WINDOW
    pitch = r["chassis.pitch"][keep]
    return np.mean(r["chassis.vel.x"][keep]), np.sqrt(np.mean((pitch - pitch.mean()) ** 2))


@pytest.fixture(scope="module", params=["massless", "wheeled", "band"])
def rides(request):
    """The wheeled model is the massless kernel without the belt: the same implicit step; the
    band adds its belt's tension, stepped explicitly inside it (its stretch's limit is far above
    the step), and its idler on its own link, whose contact and tensioner are linearised."""
    step = BAND_STEP if request.param == "band" else STEP
    return _ride("explicit", 0.001, request.param), _ride("implicit", step, request.param)


def test_the_step_is_three_times_the_explicit_limit():
    explicit = build(grouser.load_scenario("m113_iso_d"))
    assert STEP >= 3 * explicit.dt_max
    implicit = build(grouser.load_scenario("m113_iso_d", step=STEP, output_step=STEP, integrator="implicit"))
    assert implicit.dt == STEP and implicit.dt_max > STEP


def test_ride_matches_the_1ms_explicit_reference(rides):
    (v_ref, p_ref), (v, p) = rides
    print(f"mean speed {v / v_ref - 1:+.2%}, rms pitch {p / p_ref - 1:+.2%} against 1 ms explicit")
    assert v_ref == pytest.approx(15 / 3.6, rel=0.01)
    assert p_ref > 1e-3                                   # class D does pitch the hull
    assert v == pytest.approx(v_ref, rel=0.005)
    assert p == pytest.approx(p_ref, rel=0.02)


def test_the_band_takes_nearly_four_times_its_explicit_step():
    # The band's idler rides its own link on the ground (M113: 36 kg): explicit, its contact,
    # tensioner and the band's stretch together hold the step to 5.1 ms; implicit, only the
    # stretch stays explicit (21 ms), and the hull's motion would allow more.
    explicit = build(grouser.load_scenario("m113_iso_d", track_model="band"))
    assert BAND_STEP >= 3.5 * explicit.dt_max
    implicit = build(grouser.load_scenario("m113_iso_d", track_model="band", step=BAND_STEP, output_step=BAND_STEP,
                                           integrator="implicit"))
    assert implicit.dt == BAND_STEP and implicit.dt_max > BAND_STEP
    with pytest.raises(SpecError, match="band's stretch"):
        build(grouser.load_scenario("m113_iso_d", track_model="band", step=STEP, output_step=STEP,
                                    integrator="implicit"))


def test_explicit_refuses_that_step():
    with pytest.raises(SpecError, match="contact"):
        build(grouser.load_scenario("m113_iso_d", step=STEP, output_step=STEP))


def test_auto_and_check_step():
    b = build(grouser.load_scenario("m113_iso_d", integrator="implicit", step="auto"))
    # auto: capped by the output step (10 ms), which is under a quarter-radian of the heave.
    assert b.dt == pytest.approx(0.01) and "implicit" in b.step_note
    with pytest.raises(SpecError, match="friction anchors"):
        build(grouser.load_scenario("m113_iso_d", integrator="implicit", step=0.05, output_step=0.05))
    with pytest.raises(SpecError, match="integrator"):
        build(grouser.load_scenario("m113_iso_d", integrator="implicit", track_model="segmented"))


def test_implicit_auto_is_never_below_the_explicit_step():
    # The robot's road wheels are fixed to its hull: its fastest hull mode is the contact's.
    robot = {"vehicle": "robot", "track_model": "massless", "terrain": {"type": "plane"}, "output_step": 0.05}
    explicit, implicit = (build(grouser.load_scenario({**robot, "integrator": i})) for i in ("explicit", "implicit"))
    assert implicit.dt >= explicit.dt and implicit.dt_max >= explicit.dt_max


def _theta_step(M, C, K, h, theta):
    """The theta-method's one-step matrix on (x, v) for M x'' + C x' + K x = 0 (chassis/implicit.py:
    (M + theta h C + theta^2 h^2 K) dv = -h (K x + C v) - theta h^2 K v, x+ = x + h (v + theta dv))."""
    A = M + theta * h * C + theta ** 2 * h ** 2 * K
    ax, av = -h * K / A, (-h * C - theta * h * h * K) / A
    return np.array([[1 + h * theta * ax, h * (1 + theta * av)], [ax, 1 + av]])


@pytest.fixture(scope="module")
def heave():
    """The robot (road wheels fixed to the hull) settled on flat ground, free in heave only."""
    robot = {"vehicle": "robot", "track_model": "massless", "terrain": {"type": "plane"}, "duration": 1.0,
             "output_step": 0.05}
    sc = grouser.load_scenario({**robot, "integrator": "implicit"})
    b, _, layout = prepare(sc)
    b.model.dof[L.DOF_RUN] = [0, 0, 0, 0, 0, 1]
    out = np.zeros((1, len(layout)))
    poses = np.zeros((1, 1 + b.off.nwheel + b.off.nshoe, 7))

    def step(dt, n=1):
        return run_steps_entry(b.model, b.terrain, b.inputs, b.workspace, b.state, dt, n, 1 << 30, 0, out, poses,
                               False)
    step(1e-5)
    ww = b.workspace.wheel
    dt_explicit = build(grouser.load_scenario(robot)).dt_max
    return b, step, ww[:, L.WS_WHEEL_LOAD].copy(), ww[:, L.WS_WHEEL_DELTA].copy(), ww[:, L.WS_WHEEL_KN + 2].copy(), \
        ww[:, L.WS_WHEEL_CN + 2].copy(), dt_explicit


def test_contact_jacobian_is_the_area_laws_derivative(heave):
    b, _, F, delta, kz, cz, _ = heave
    on = F > 0
    assert on.sum() >= 10
    assert F.sum() == pytest.approx(b.model.hull_mass * 9.81, rel=0.002)    # settled
    # Flat ground: F = kappa (4/3) sqrt(2R) delta^1.5 (RobSim eq. 3), so dF/d delta = 1.5 F / delta
    # (to the circular segment's departure from eq. 3, delta / R); damping hc kappa S = hc F.
    assert kz[on] == pytest.approx(1.5 * F[on] / delta[on], rel=0.01)
    assert cz[on] == pytest.approx(b.model.side[0, L.SIDE_HC] * F[on], rel=1e-6)


def test_heave_decays_as_the_theta_method_predicts(heave):
    b, step, F, delta, kz, cz, dt_explicit = heave
    x, o = b.state, b.off
    M, K, C = b.model.hull_mass, kz.sum(), cz.sum()
    h = 3 * dt_explicit
    assert np.sqrt(K / M) * h > 3.0                     # far past the explicit step's omega h = 2
    G = _theta_step(M, C, K, h, THETA)
    rho = max(abs(np.linalg.eigvals(G)))
    assert rho < 0.9
    z_eq, saved = x[2], x.copy()
    pred = np.array([0.0, 0.01])                        # 1 cm/s: a few percent of the sinkage
    x[o.V + 5] = pred[1]
    err = peak = 0.0
    for _ in range(30):
        step(h)
        pred = G @ pred
        err = max(err, abs(x[2] - z_eq - pred[0]))
        peak = max(peak, abs(pred[0]))
    # The contact's stiffness grows as delta^0.5: at an amplitude of a few percent of the
    # sinkage the nonlinearity moves the response by some 3 % of its peak.
    print(f"heave: omega h {np.sqrt(K / M) * h:.2f}, rho {rho:.3f}, error {err / peak:.3f} of the peak")
    assert err < 0.06 * peak
    assert abs(x[o.V + 5]) < 0.01 * rho ** 30 * 3
    # The explicit step at the same size: the same heave grows.
    x[:] = saved
    x[o.V + 5] = 0.01
    b.model.layout[L.LAYOUT_IMPLICIT] = 0
    try:
        status, done, _, _ = step(h, 30)
    finally:
        b.model.layout[L.LAYOUT_IMPLICIT] = 1
    print(f"explicit: status {status} after {done} steps, heave speed {x[o.V + 5]:.3g} m/s")
    assert status != 0 or abs(x[o.V + 5]) > 100 * 0.01
