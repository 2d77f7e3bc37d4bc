"""Controllers from Python: the two-phase protocol, gains, telemetry, errors."""

import math

import numpy as np
import pytest

import hosm

ALL = [
    (hosm.Eq14, {}), (hosm.Eq18, {}), (hosm.Eq19, {}),
    (hosm.SuperTwisting, dict(rho1=1.5, rho0=1.1)),
    (hosm.ImplicitSuperTwisting, dict(rho1=1.5, rho0=1.1)),
    (hosm.SmoothPI, dict(alpha1=0.05, alpha0=5.0)),
    (hosm.FirstOrderSMC, dict(rho=2.0)),
    (hosm.ContinuousFirstOrder, dict(rho=2.0)),
    (hosm.BoundaryLayer, dict(rho=2.0, epsilon=0.01)),
    (hosm.Linear, dict(k=3.0)),
]


@pytest.mark.parametrize("cls,kwargs", ALL, ids=lambda x: getattr(x, "__name__", ""))
def test_protocol_process_equals_output_advance(cls, kwargs):
    a = cls(**kwargs, T=2e-3)
    b = a.copy()
    sigma = np.sin(np.arange(200) * 0.05) * np.exp(-np.arange(200) * 0.01)
    u = []
    for s in sigma:
        uk = a.output(float(s))
        a.advance(float(s), uk)
        u.append(uk)
    np.testing.assert_array_equal(b.process(sigma), np.array(u))
    assert a.sample_index == b.sample_index == 200
    assert a.sample_period == 2e-3
    for name, value in kwargs.items():
        assert a.gains[name] == value
    t = a.telemetry
    assert t["sample_index"] == 200 and t["fault_count"] == 0 and t["law_resets"] == 0
    a.reset()
    assert a.sample_index == 0


def test_output_does_not_advance():
    c = hosm.Eq19()
    u1 = c.output(0.3)
    assert c.output(0.3) == u1 and c.sample_index == 0
    # eq. 19 at the initial state: -10 sigma - 1.05 sqrt|sigma| sign(sigma), integral 0
    assert u1 == pytest.approx(-10 * 0.3 - 1.05 * math.sqrt(0.3), rel=1e-15)
    c.advance(0.3, u1)
    assert c.telemetry["integral"] == 1e-3  # w += T sign(sigma) (the super-twisting term)


def test_paper_gains_and_observer_telemetry():
    c = hosm.Eq14()
    assert c.gains == dict(k=10.0, alpha1=0.05, alpha0=5.0, obs_rho1=3.0, obs_rho0=4.0)
    assert hosm.Eq18().gains["deadband"] == 2.5e-6
    assert hosm.Eq19().gains == dict(k=10.0, rho1=1.05, rho0=1.4)
    c.advance(1.0, c.output(1.0))
    t = c.telemetry
    assert {"f_hat", "f_hat_smooth"} <= set(t)
    assert t["f_hat"] == 3.0  # observer (15): f_hat_1 = rho1 sig(e)^1/2 with e = sigma_0 - z_0 = 1


def test_fault_policy_is_reported():
    c = hosm.Eq19()
    c.advance(0.1, c.output(0.1))
    u = c.output(float("nan"))
    assert math.isfinite(u)
    assert c.telemetry["last_sample_faulted"]
    c.advance(float("nan"), u)
    assert c.telemetry["fault_count"] == 1
    c.advance(0.1, c.output(0.1))
    assert not c.telemetry["last_sample_faulted"] and c.telemetry["fault_count"] == 1


@pytest.mark.parametrize("make,parameter", [
    (lambda: hosm.Eq14(alpha1=-1.0), "alpha1"),
    (lambda: hosm.Eq14(obs_rho0=0.0), "rho0"),
    (lambda: hosm.Eq18(deadband=-1e-6), "width"),
    (lambda: hosm.Eq19(rho1=float("nan")), "rho1"),
    (lambda: hosm.Eq19(T=0.0), "sample_period"),
    (lambda: hosm.SuperTwisting(rho1=1.0, rho0=-2.0), "rho0"),
    (lambda: hosm.BoundaryLayer(rho=1.0, epsilon=0.0), "epsilon"),
    (lambda: hosm.Linear(k=float("inf")), "k"),
    (lambda: hosm.SecondOrderLag(mu=0.0), "time_constant"),
    (lambda: hosm.DisturbanceFamily(b=float("nan")), "b"),
    (lambda: hosm.SlidingVariablePlant(sigma0=float("inf")), "sigma0"),
])
def test_bad_gains_raise_value_error_naming_the_parameter(make, parameter):
    with pytest.raises(ValueError, match=f"parameter '{parameter}'"):
        make()


def test_process_rejects_bad_arrays():
    c = hosm.Eq19()
    with pytest.raises(ValueError, match="parameter 'sigma'.*1-D float64"):
        c.process(np.zeros(5, dtype=np.float32))
    with pytest.raises(ValueError, match="parameter 'sigma'"):
        c.process(np.zeros((2, 2)))
    assert c.process(np.zeros(0)).shape == (0,)
