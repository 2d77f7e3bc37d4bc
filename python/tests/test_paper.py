"""hosm.paper.run gives the numbers of the C++ example paper_figures.

paper_figures prints metrics.csv with %.9g and the traces with %.10g; the Python values,
printed the same way, must give the same text in every cell (both sides print correctly
rounded decimal, so equal doubles give equal text and the test fails on any difference the
printing can show). The values are the same doubles by construction: both call
hosm::paper::run_scenario and measure from experiments/include/hosm/paper/scenarios.hpp.
"""

import csv
import math

import numpy as np
import pytest

import hosm

METRIC_COLUMNS = ["scenario", "T", "substeps", "integrator", "tf", "max_abs_sigma",
                  "hf_fraction", "mean_abs_dudot_change", "max_abs_estimation_error"]


def metrics_row(m):
    """A metrics dict printed as paper_figures prints a metrics.csv row."""
    def g9(x):
        return "" if x is None else "%.9g" % x
    return [m["scenario"], g9(m["T"]), "%d" % m["substeps"], m["integrator"], g9(m["tf"]),
            g9(m["max_abs_sigma"]), g9(m["hf_fraction"]), g9(m["mean_abs_dudot_change"]),
            g9(m["max_abs_estimation_error"])]


def read_csv(path):
    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    return rows[0], rows[1:]


def check_trace(r, path):
    header, rows = read_csv(path)
    assert header == list(hosm.Trace.fields)
    assert len(rows) == len(r)
    for j, name in enumerate(header):
        values = getattr(r, name)
        text = ["" if math.isnan(v) else "%.10g" % v for v in values.tolist()]
        column = [row[j] for row in rows]
        assert text == column, f"column {name} differs from {path}"


@pytest.mark.parametrize("args,kwargs", [
    (("--tf", "3"), dict(tf=3.0)),
    (("--tf", "2", "--T", "2e-3", "--substeps", "20", "--sigma0", "0.5", "--integrator", "rk4"),
     dict(tf=2.0, T=2e-3, substeps=20, sigma0=0.5, integrator="rk4")),
])
def test_matches_paper_figures(run_paper_figures, args, kwargs):
    out = run_paper_figures(*args)
    header, rows = read_csv(out / "metrics.csv")
    assert header == METRIC_COLUMNS
    assert [row[0] for row in rows] == list(hosm.paper.paper_scenarios)
    for row in rows:
        r = hosm.paper.run(row[0], **kwargs)
        assert metrics_row(r.metrics) == row
        check_trace(r, out / f"trace_{row[0]}.csv")


def test_paper_settings_metrics(run_paper_figures):
    """The paper's own settings (tf 10 s / 20 s): metrics.csv row for row."""
    out = run_paper_figures()
    _, rows = read_csv(out / "metrics.csv")
    for row in rows:
        assert metrics_row(hosm.paper.run(row[0]).metrics) == row


def test_trace_shape_and_meaning():
    r = hosm.paper.run("smooth", tf=1.0)
    assert len(r) == 1000
    for name in hosm.Trace.fields:
        a = getattr(r, name)
        assert isinstance(a, np.ndarray) and a.dtype == np.float64 and a.shape == (1000,)
    np.testing.assert_array_equal(r.t, np.arange(1000) * 1e-3)
    assert r.sigma[0] == 1.0
    # u_dot: forward differences, NaN at the end.
    np.testing.assert_array_equal(r.u_dot[:-1], (r.u[1:] - r.u[:-1]) / 1e-3)
    assert math.isnan(r.u_dot[-1])
    # f = e^sigma - 1 + sin t
    np.testing.assert_allclose(r.f, np.expm1(r.sigma) + np.sin(r.t), rtol=0, atol=1e-15)
    assert set(r.metrics) == set(METRIC_COLUMNS)
    st = hosm.paper.run("super_twisting", tf=1.0)
    assert st.metrics["max_abs_estimation_error"] is None
    assert np.isnan(st.f_hat).all() and np.isnan(st.f_hat_smooth).all()


def test_default_tf_is_the_papers():
    assert hosm.paper.tf_of("smooth") == 10.0
    assert hosm.paper.tf_of("super_twisting") == 20.0


@pytest.mark.parametrize("kwargs,parameter", [
    (dict(T=-1.0), "sample_period"),
    (dict(T=float("nan")), "sample_period"),
    (dict(substeps=0), "substeps"),
    (dict(tf=1e-3), "tf"),
    (dict(tf=1e5), "tf"),
    (dict(sigma0=float("inf")), "sigma0"),
    (dict(integrator="midpoint"), "integrator"),
])
def test_bad_settings_raise_value_error(kwargs, parameter):
    with pytest.raises(ValueError, match=f"parameter '{parameter}'"):
        hosm.paper.run("smooth", **kwargs)


def test_unknown_scenario():
    with pytest.raises(ValueError, match="parameter 'scenario'"):
        hosm.paper.run("twisting")
