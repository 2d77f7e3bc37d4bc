"""hosm.sweep: serial = LocalCluster, resume after interruption, files, command line."""

import os
import subprocess
import sys

import numpy as np
import pytest

import hosm
from hosm import sweep as hs

AXES = {"alpha1": [0.02, 0.05, 0.1], "alpha0": [2.0, 5.0, 8.0]}
FIXED = {"tf": 0.5}


def equal(a, b):
    assert list(a) == list(b)
    for k in a:
        np.testing.assert_array_equal(a[k], b[k], err_msg=k)


def test_grid_and_monte_carlo_tables():
    g = hs.grid("smooth", AXES, FIXED)
    assert len(g["alpha1"]) == 9 and list(g["alpha1"][:3]) == [0.02] * 3
    assert list(g["alpha0"][:3]) == [2.0, 5.0, 8.0]
    mc1 = hs.monte_carlo("smooth", 5, 42, {"f_b": (0.5, 1.5)}, FIXED)
    mc2 = hs.monte_carlo("smooth", 5, 42, {"f_b": (0.5, 1.5)}, FIXED)
    equal(mc1, mc2)
    assert ((mc1["f_b"] >= 0.5) & (mc1["f_b"] < 1.5)).all()
    assert list(mc1["seed"]) == [0, 1, 2, 3, 4]
    with pytest.raises(ValueError, match="unknown columns"):
        hs.grid("smooth", {"rho0": [1.0]})


def test_local_cluster_equals_serial_and_simulate_batch(tmp_path):
    params = hs.grid("smooth", AXES, FIXED)
    serial = hs.sweep("smooth", params, chunk_size=2, scheduler="serial", substeps=10,
                      progress=False)
    local = hs.sweep("smooth", params, tmp_path / "local", chunk_size=4, scheduler="local",
                     workers=2, substeps=10, progress=False, heatmap=("alpha1", "alpha0"))
    equal(serial, local)
    direct = hosm.simulate_batch("smooth", params, substeps=10)
    for name in hosm.metric_names:
        np.testing.assert_array_equal(serial[name], direct[name])
    np.testing.assert_array_equal(serial["run"], np.arange(9))
    equal(hs.read_result(str(tmp_path / "local" / "result.parquet")), local)
    for m in ("max_abs_sigma", "hf_fraction"):
        png = tmp_path / "local" / f"heatmap_{m}.png"
        assert png.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"


def test_resume_after_interruption(tmp_path, monkeypatch):
    params = hs.monte_carlo("super_twisting", 10, 3, {"f_b": (0.5, 1.5), "rho0": (1.2, 2.0)},
                            FIXED)
    out = str(tmp_path / "mc")
    assert hs.sweep("super_twisting", params, out, chunk_size=3, scheduler="serial",
                    substeps=10, progress=False, max_chunks=2, fmt="csv") is None
    chunks = sorted(os.listdir(os.path.join(out, "chunks")))
    assert chunks == ["chunk-000000.csv", "chunk-000001.csv"]
    written = {c: os.path.getmtime(os.path.join(out, "chunks", c)) for c in chunks}

    ran = []
    real = hs._run_chunk

    def counting(scenario, table, *args):
        ran.append(table.shape[0])
        return real(scenario, table, *args)

    monkeypatch.setattr(hs, "_run_chunk", counting)
    resumed = hs.sweep("super_twisting", params, out, chunk_size=3, scheduler="serial",
                       substeps=10, progress=False, fmt="csv")
    assert ran == [3, 1]  # only chunks 2 and 3 (of 3, 3, 3, 1 rows) were run again
    for c, t in written.items():
        assert os.path.getmtime(os.path.join(out, "chunks", c)) == t
    monkeypatch.setattr(hs, "_run_chunk", real)
    fresh = hs.sweep("super_twisting", params, chunk_size=5, scheduler="serial", substeps=10,
                     progress=False)
    equal(resumed, fresh)
    equal(hs.read_result(os.path.join(out, "result.csv")), {k: v.astype(float) for k, v in fresh.items()})
    # another sweep into the same directory is refused
    with pytest.raises(ValueError, match="another sweep"):
        hs.sweep("super_twisting", params, out, chunk_size=4, scheduler="serial", substeps=10,
                 progress=False, fmt="csv")


def test_bad_row_is_reported_before_anything_runs(tmp_path):
    params = hs.grid("smooth", {"alpha1": [0.05, -0.05]}, FIXED)
    with pytest.raises(ValueError, match="row 1: hosm::SmoothPI: parameter 'alpha1'"):
        hs.sweep("smooth", params, tmp_path / "bad", scheduler="serial", progress=False)
    assert not (tmp_path / "bad").exists()


def test_command_line(tmp_path):
    out = tmp_path / "cli"
    cmd = [sys.executable, "-m", "hosm.sweep", "--scenario", "smooth",
           "--grid", "alpha1=0.02:0.1:2", "--grid", "alpha0=2:8:2", "--set", "tf=0.5",
           "--substeps", "10", "--chunk-size", "2", "--scheduler", "local", "--workers", "2",
           "--band", "1e-3", "--out", str(out)]
    r = subprocess.run(cmd, capture_output=True, text=True, timeout=300)
    assert r.returncode == 0, r.stderr
    assert "4 runs of smooth" in r.stdout and "coverage:" in r.stdout
    assert "hosm.sweep" in r.stderr  # the progress bar
    assert (out / "result.parquet").exists() and (out / "heatmap_hf_fraction.png").exists()
    res = hs.read_result(str(out / "result.parquet"))
    expected = hosm.simulate_batch("smooth", hs.grid("smooth", {"alpha1": [0.02, 0.1],
                                                                "alpha0": [2.0, 8.0]}, FIXED),
                                   substeps=10)
    np.testing.assert_array_equal(res["max_abs_sigma"], expected["max_abs_sigma"])
    bad = subprocess.run([sys.executable, "-m", "hosm.sweep", "--grid", "alpha1=-1:1:2",
                          "--out", str(tmp_path / "x"), "--scheduler", "serial"],
                         capture_output=True, text=True, timeout=120)
    assert bad.returncode == 2 and "parameter 'alpha1'" in bad.stderr
