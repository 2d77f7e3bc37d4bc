"""The recorded run returned by hosm.paper.run and hosm.simulate."""


class Trace:
    """One value per sample t_k = k*T (NumPy float64 arrays of equal length K).

    t, sigma, u (the held command), u_dot (the forward differences (u[k+1] - u[k]) / T, NaN at
    the last sample), u_act (the actuator output), f (the true disturbance f(sigma_k, t_k)),
    f_hat and f_hat_smooth (the observer's and the filter's estimates, eqs. 15-16; NaN for laws
    without them). ``metrics`` is a dict with the columns of paper_figures' metrics.csv
    (max_abs_estimation_error None without the observer), or None where undefined.
    """

    fields = ("t", "sigma", "u", "u_dot", "u_act", "f", "f_hat", "f_hat_smooth")

    def __init__(self, data):
        for name in self.fields:
            setattr(self, name, data[name])
        self.metrics = data["metrics"]

    def __len__(self):
        return len(self.t)

    def __repr__(self):
        return f"Trace(K={len(self)}, metrics={self.metrics!r})"
