"""hosm.simulate_batch: many independent closed loops of a paper scenario on C++ threads."""

import numbers

import numpy as np

from . import _core

#: The measures of a run, the metrics.csv columns (NaN where undefined or the run diverged).
metric_names = tuple(_core.batch_metric_names)


def batch_columns(scenario):
    """The parameter names of ``scenario``'s batch rows, in the table's column order."""
    return tuple(_core.batch_columns(scenario))


def batch_defaults(scenario):
    """``{name: default}``: the paper's values (a row of defaults is the paper's scenario)."""
    return dict(zip(_core.batch_columns(scenario), _core.batch_defaults(scenario)))


def _table(scenario, params, rows):
    columns = batch_columns(scenario)
    defaults = batch_defaults(scenario)
    if isinstance(params, np.ndarray) and params.dtype.names is None:
        if params.dtype != np.float64 or params.ndim != 2 or params.shape[1] != len(columns):
            raise ValueError(
                f"simulate_batch: parameter 'params' must be a float64 array of shape "
                f"(B, {len(columns)}) with the columns {columns}, got {params.dtype} "
                f"{params.shape}")
        return np.ascontiguousarray(params)
    if isinstance(params, np.ndarray):  # structured array
        params = {name: params[name] for name in params.dtype.names}
    if not isinstance(params, dict):
        raise ValueError("simulate_batch: parameter 'params' must be a dict of columns, a "
                         "structured array or a (B, P) float64 array")
    unknown = sorted(set(params) - set(columns))
    if unknown:
        raise ValueError(f"simulate_batch: parameter 'params' has unknown columns {unknown} for "
                         f"scenario '{scenario}' (columns: {columns})")
    lengths = set()
    arrays = {}
    for name, value in params.items():
        if isinstance(value, numbers.Real):
            arrays[name] = float(value)
            continue
        a = np.asarray(value)
        if a.ndim != 1 or a.dtype.kind not in "fiu":
            raise ValueError(f"simulate_batch: column '{name}' must be a number or a 1-D numeric "
                             f"array, got dtype {a.dtype} shape {a.shape}")
        arrays[name] = a.astype(np.float64)
        lengths.add(a.shape[0])
    if rows is not None:
        lengths.add(int(rows))
    if len(lengths) != 1:
        raise ValueError(f"simulate_batch: the columns must all have the same length B (or give "
                         f"rows=B with scalars), got lengths {sorted(lengths)}")
    b = lengths.pop()
    table = np.empty((b, len(columns)), dtype=np.float64)
    for j, name in enumerate(columns):
        table[:, j] = arrays.get(name, defaults[name])
    return table


def simulate_batch(scenario, params, *, rows=None, substeps=100, integrator="euler", threads=0):
    """Run B independent closed loops of a paper scenario, one per row of ``params``.

    ``params`` is a dict ``{column: number or 1-D array of length B}`` (missing columns take the
    paper's values, see :func:`batch_defaults`), a structured array with those fields, or a
    float64 array of shape (B, P) in :func:`batch_columns` order. The columns: T, tf, sigma0,
    the disturbance f = f_a (e^sigma - 1) + f_b sin(f_omega t + f_phase) + f_offset, the
    measurement noise amplitude ``noise`` (uniform, from a generator seeded by ``seed``), and
    the law's gains. ``threads`` C++ threads (0: all cores) share the rows; the result does not
    depend on their number. Returns a structured array of B rows with the fields of
    :data:`metric_names`. A bad row raises ValueError "row i: <the C++ ConfigStatus message>".
    """
    table = _table(scenario, params, rows)
    if not isinstance(threads, numbers.Integral) or threads < 0:
        raise ValueError(f"simulate_batch: parameter 'threads' must be an integer >= 0, got {threads!r}")
    if not isinstance(substeps, numbers.Integral) or substeps < 1:
        raise ValueError(f"simulate_batch: parameter 'substeps' must be an integer >= 1, got {substeps!r}")
    out = _core.simulate_batch(scenario, table, int(substeps), integrator, int(threads))
    dtype = np.dtype([(name, np.float64) for name in metric_names])
    return np.ascontiguousarray(out).view(dtype).reshape(out.shape[0])
