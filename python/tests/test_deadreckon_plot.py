"""The dead-reckoning error plot (`fdmkit deadreckon --plot`): a PNG from the JSON the command
writes, from the source tree without the native module."""
import json
import os
import subprocess
import sys

from conftest import ROOT

PNG = b"\x89PNG\r\n\x1a\n"


def test_deadreckon_plot_writes_a_png(tmp_path):
    series = [{"time_s": 10.0 + 0.1 * k, "model_horizontal_m": 0.01 * k, "model_vertical_m": -0.002 * k,
               "imu_horizontal_m": 0.0001 * k ** 2, "imu_vertical_m": 0.001 * k} for k in range(301)]
    data = {"t1_s": 10.0, "t2_s": 40.0, "aircraft": "test", "series": series, "at_t2": series[-1]}
    path = tmp_path / "dr.json"
    path.write_text(json.dumps(data))
    png = tmp_path / "dr.png"
    env = dict(os.environ, PYTHONPATH=str(ROOT / "python"))
    subprocess.run([sys.executable, "-m", "fdmkit.deadreckon_plot", str(path), str(png)], env=env, check=True)
    assert png.read_bytes()[:8] == PNG


def test_deadreckon_plot_usage_error():
    env = dict(os.environ, PYTHONPATH=str(ROOT / "python"))
    r = subprocess.run([sys.executable, "-m", "fdmkit.deadreckon_plot"], env=env, capture_output=True, text=True)
    assert r.returncode == 2
    assert "usage" in r.stderr
