"""Closed loops from Python: simulate() over the built-in plants and the state-space plant."""

import threading
import time

import numpy as np
import pytest

import hosm


def test_simulate_is_the_paper_scenario():
    """Eq14 + the paper's plant = hosm.paper.run('smooth'), bit for bit; likewise Eq18 and
    Eq19 behind the actuator (17)."""
    cases = [("smooth", hosm.Eq14(), None),
             ("smooth_actuator", hosm.Eq18(), hosm.SecondOrderLag()),
             ("super_twisting_actuator", hosm.Eq19(), hosm.SecondOrderLag(0.001))]
    for scenario, controller, actuator in cases:
        p = hosm.paper.run(scenario, tf=2.0)
        s = hosm.simulate(controller, hosm.SlidingVariablePlant(1.0), tf=2.0, actuator=actuator)
        for name in hosm.Trace.fields:
            np.testing.assert_array_equal(getattr(s, name), getattr(p, name), err_msg=name)
        m = dict(p.metrics)
        m.pop("scenario")
        assert s.metrics == m


def test_simulate_leaves_the_controller_alone():
    c = hosm.Eq19()
    hosm.simulate(c, hosm.SlidingVariablePlant(), tf=0.1)
    assert c.sample_index == 0


def test_state_space_of_order_one_is_the_paper_plant():
    ss = hosm.StateSpacePlant(np.zeros((1, 1)), np.ones((1, 1)), np.ones((1, 1)),
                              D=np.zeros((1, 1)), x0=np.ones(1),
                              disturbance=hosm.DisturbanceFamily())
    a = hosm.simulate(hosm.Eq14(), ss, tf=2.0)
    b = hosm.simulate(hosm.Eq14(), hosm.SlidingVariablePlant(1.0), tf=2.0, integrator="euler")
    np.testing.assert_array_equal(a.sigma, b.sigma)
    np.testing.assert_array_equal(a.u, b.u)
    np.testing.assert_array_equal(a.f, b.f)


def test_state_space_second_order_plant():
    """A mass with damping, x = (position, velocity), sliding variable sigma = 5 x1 + x2:
    eq. 19 drives sigma to ~0, and then x1 decays like exp(-5 t)."""
    A = np.array([[0.0, 1.0], [0.0, -0.5]])
    B = np.array([[0.0], [1.0]])
    C = np.array([[5.0, 1.0]])
    plant = hosm.StateSpacePlant(A, B, C, x0=np.array([1.0, 0.0]),
                                 disturbance=hosm.DisturbanceFamily(a=0.0, b=0.5, omega=2.0))
    assert plant.states == 2
    np.testing.assert_array_equal(plant.A, A)
    r = hosm.simulate(hosm.Eq19(), plant, tf=4.0, substeps=20, integrator="rk4")
    assert r.sigma[0] == 5.0
    assert r.metrics["max_abs_sigma"] < 1e-3
    np.testing.assert_allclose(r.f, 0.5 * np.sin(2.0 * r.t), rtol=0, atol=1e-15)


@pytest.mark.parametrize("kwargs,parameter", [
    (dict(A=np.zeros((2, 2), dtype=np.float32)), "A"),
    (dict(A=np.zeros((2, 3))), "A"),
    (dict(A=np.zeros((17, 17)), B=np.ones(17), C=np.ones(17)), "A"),
    (dict(B=np.ones(3)), "B"),
    (dict(B=np.ones((1, 2))), "B"),
    (dict(C=np.ones((2, 1))), "C"),
    (dict(C=np.ones(2, dtype=np.int64)), "C"),
    (dict(D=np.ones((1, 1))), "D"),
    (dict(D=np.zeros((2, 1))), "D"),
    (dict(x0=np.ones(3)), "x0"),
    (dict(A=np.array([[np.nan, 0.0], [0.0, 0.0]])), "A"),
])
def test_state_space_rejects_bad_arrays(kwargs, parameter):
    args = dict(A=np.zeros((2, 2)), B=np.ones(2), C=np.ones(2))
    args.update(kwargs)
    with pytest.raises(ValueError, match=f"StateSpacePlant: parameter '{parameter}'"):
        hosm.StateSpacePlant(**args)


def test_simulate_rejects_what_it_cannot_run():
    with pytest.raises(TypeError):
        hosm.simulate(lambda s: -s, hosm.SlidingVariablePlant(), tf=1.0)
    with pytest.raises(TypeError):
        hosm.simulate(hosm.Eq19(), lambda t, x, u: u, tf=1.0)
    with pytest.raises(ValueError, match="parameter 'tf'"):
        hosm.simulate(hosm.Eq19(), hosm.SlidingVariablePlant(), tf=-1.0)
    with pytest.raises(ValueError, match="parameter 'integrator'"):
        hosm.simulate(hosm.Eq19(), hosm.SlidingVariablePlant(), tf=1.0, integrator="rk45")


def max_gap_while(call):
    """The longest time the main thread could not run Python while `call` ran in another
    thread, and how long the call took."""
    done = threading.Event()
    took = []

    def worker():
        t0 = time.perf_counter()
        call()
        took.append(time.perf_counter() - t0)
        done.set()

    th = threading.Thread(target=worker)
    last = time.perf_counter()
    gap = 0.0
    th.start()
    while not done.is_set():
        now = time.perf_counter()
        gap = max(gap, now - last)
        last = now
        time.sleep(0.001)
    th.join()
    return gap, took[0]


@pytest.mark.parametrize("call", [
    # Long enough (about 0.5 s each on an idle machine) that a held GIL would show.
    lambda: hosm.paper.run("smooth", tf=120.0),
    lambda: hosm.simulate(hosm.Eq14(), hosm.SlidingVariablePlant(), tf=120.0),
    lambda: hosm.simulate_batch("smooth", {"tf": 8.0}, rows=16, threads=1),
    # 8·10⁶ samples: 0.2 s for 2·10⁶ was too short to tell once compute/commit were inlined.
    lambda: hosm.Eq14().process(np.zeros(8_000_000)),
], ids=["paper.run", "simulate", "simulate_batch", "process"])
def test_the_gil_is_released(call):
    """With the GIL held the main thread would stop for the whole call."""
    gap, took = max_gap_while(call)
    assert took > 0.2, "the call is too short to tell"
    assert gap < 0.5 * took
