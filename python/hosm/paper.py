"""The paper's Section VII from Python: the scenarios of experiments/include/hosm/paper/scenarios.hpp.

>>> import hosm
>>> r = hosm.paper.run("smooth", tf=1.0)
>>> len(r.t), r.metrics["scenario"]
(1000, 'smooth')
"""

from . import _core
from ._trace import Trace

#: The scenarios: the paper's four and the first-order contrast of the accuracy-order sweep.
scenarios = tuple(_core.scenario_names)
#: The four of the paper's figures, in order.
paper_scenarios = ("smooth", "smooth_actuator", "super_twisting", "super_twisting_actuator")


def run(scenario, T=1e-3, substeps=100, tf=None, sigma0=1.0, integrator="euler"):
    """Run a scenario as paper_figures does (hosm::paper::run_scenario and measure).

    ``tf`` None is the paper's run length of the scenario (10 s for smooth, 20 s for the
    others). Returns a :class:`hosm.Trace` with the arrays t, sigma, u, u_dot, u_act, f, f_hat,
    f_hat_smooth and ``.metrics``, the row of metrics.csv as a dict. Bad settings raise
    ValueError naming the parameter. Runs in C++ with the GIL released.
    """
    return Trace(_core.paper_run(scenario, float(T), int(substeps),
                                 None if tf is None else float(tf), float(sigma0), integrator))


def tf_of(scenario):
    """The paper's run length of ``scenario`` [s]."""
    return _core.scenario_tf(scenario)
