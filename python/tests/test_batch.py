"""hosm.simulate_batch: the paper's numbers, independence of the thread count, errors."""

import numpy as np
import pytest

import hosm


def as_tuple(row):
    return tuple(float(row[n]) for n in hosm.metric_names)


def paper_tuple(m):
    e = m["max_abs_estimation_error"]
    return (m["max_abs_sigma"], m["hf_fraction"], m["mean_abs_dudot_change"],
            float("nan") if e is None else e)


def same(a, b):
    return all(x == y or (np.isnan(x) and np.isnan(y)) for x, y in zip(a, b))


@pytest.mark.parametrize("scenario", ["smooth", "super_twisting", "smooth_actuator",
                                      "first_order"])
def test_default_row_is_the_paper_run(scenario):
    out = hosm.simulate_batch(scenario, {"tf": 2.0}, rows=1)
    assert out.dtype.names == hosm.metric_names
    assert same(as_tuple(out[0]), paper_tuple(hosm.paper.run(scenario, tf=2.0).metrics))


def test_sigma0_T_and_rk4_reach_the_run():
    out = hosm.simulate_batch("super_twisting", {"tf": 2.0, "T": 2e-3, "sigma0": 0.5},
                              rows=1, substeps=20, integrator="rk4")
    p = hosm.paper.run("super_twisting", tf=2.0, T=2e-3, sigma0=0.5, substeps=20,
                       integrator="rk4")
    assert same(as_tuple(out[0]), paper_tuple(p.metrics))


def table():
    rng = np.random.default_rng(7)
    n = 9
    return {"tf": 1.0, "alpha0": rng.uniform(2, 8, n), "f_b": rng.uniform(0.5, 1.5, n),
            "f_omega": rng.uniform(0.5, 2.0, n), "noise": np.where(np.arange(n) % 3 == 0, 1e-5, 0.0),
            "seed": np.arange(n)}


def test_independent_of_the_thread_count():
    one = hosm.simulate_batch("smooth", table(), substeps=20, threads=1)
    two = hosm.simulate_batch("smooth", table(), substeps=20, threads=2)
    five = hosm.simulate_batch("smooth", table(), substeps=20, threads=5)
    assert one.tobytes() == two.tobytes() == five.tobytes()
    # each row is its own run: the same as that row alone
    t = table()
    for i in (0, 4, 8):
        alone = {k: (v[i:i + 1] if isinstance(v, np.ndarray) else v) for k, v in t.items()}
        assert as_tuple(hosm.simulate_batch("smooth", alone, substeps=20)[0]) == as_tuple(one[i])
    assert len({float(r) for r in one["max_abs_sigma"]}) == 9


def test_table_forms_agree():
    t = table()
    cols = hosm.batch_columns("smooth")
    defaults = hosm.batch_defaults("smooth")
    dense = np.empty((9, len(cols)))
    for j, c in enumerate(cols):
        dense[:, j] = t.get(c, defaults[c])
    structured = np.zeros(9, dtype=[(c, "f8") for c in t if isinstance(t[c], np.ndarray)])
    for c in structured.dtype.names:
        structured[c] = t[c]
    a = hosm.simulate_batch("smooth", t, substeps=10)
    b = hosm.simulate_batch("smooth", dense, substeps=10)
    assert a.tobytes() == b.tobytes()
    c = hosm.simulate_batch("smooth", structured, substeps=10)
    assert c.shape == (9,)  # tf: the scenario's 10 s here, a different run
    assert defaults["tf"] == 10.0 and defaults["T"] == 1e-3


def test_divergence_gives_nan_not_an_error():
    # a disturbance that the gains cannot hold: sigma leaves the finite numbers
    out = hosm.simulate_batch("first_order", {"tf": 4.0, "f_a": 50.0, "k": 1e-3}, rows=1,
                              substeps=5)
    assert np.isnan(out["max_abs_sigma"][0])


@pytest.mark.parametrize("params,match", [
    ({"alpha1": [0.05, -1.0]}, r"row 1: hosm::SmoothPI: parameter 'alpha1'"),
    ({"T": [1e-3, 0.0]}, r"row 1: hosm::RunSettings: parameter 'sample_period'"),
    ({"tf": 1e-3}, r"row 0: hosm::RunSettings: parameter 'tf'"),
    ({"seed": 1.5}, r"parameter 'seed'"),
    ({"noise": -1.0}, r"parameter 'noise'"),
    ({"f_omega": np.inf}, r"parameter 'omega'"),
    ({"rho1": 1.0}, r"unknown columns \['rho1'\]"),
    ({"alpha1": [0.1, 0.2], "alpha0": [1.0]}, r"same length"),
    ({"alpha1": np.array(["a", "b"])}, r"column 'alpha1'"),
    ({"alpha1": np.zeros((2, 2))}, r"column 'alpha1'"),
])
def test_bad_rows(params, match):
    with pytest.raises(ValueError, match=match):
        hosm.simulate_batch("smooth", params, rows=None if "seed" not in params and
                            "noise" not in params and "f_omega" not in params and
                            "tf" not in params else 1, substeps=5)


def test_bad_dense_arrays():
    w = len(hosm.batch_columns("smooth"))
    with pytest.raises(ValueError, match="parameter 'params'"):
        hosm.simulate_batch("smooth", np.zeros((3, w), dtype=np.float32))
    with pytest.raises(ValueError, match="parameter 'params'"):
        hosm.simulate_batch("smooth", np.zeros((3, w + 1)))
    with pytest.raises(ValueError, match="parameter 'params'"):
        hosm.simulate_batch("smooth", np.zeros(w))
    with pytest.raises(ValueError, match="parameter 'params'"):
        hosm._core.simulate_batch("smooth", np.zeros((w, 3)).T, 10, "euler", 1)  # not C order
    with pytest.raises(ValueError, match="parameter 'threads'"):
        hosm.simulate_batch("smooth", {"tf": 1.0}, rows=1, threads=-1)
    with pytest.raises(ValueError, match="parameter 'scenario'"):
        hosm.simulate_batch("smoothest", {"tf": 1.0}, rows=1)
