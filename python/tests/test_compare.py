"""fdmkit.compare from Python (the `fdmkit compare` command's JSON as a dict) and its plot module."""
import math

import pytest

PNG = b"\x89PNG\r\n\x1a\n"


def _write(path, header, rows):
    path.write_text(header + "\n" + "\n".join(",".join(repr(float(x)) for x in r) for r in rows) + "\n")
    return path


def test_compare_returns_the_json_object(fm, tmp_path):
    # A constant 0.5 m offset against a 0.25 m band: out by 0.25 m at every sample.
    run = _write(tmp_path / "run.csv", "time_s,alt_msl_m,psi_deg", [(t, 100.5 + t, 359.0) for t in range(11)])
    ref = _write(tmp_path / "ref.csv", "time_s,alt_msl_m,psi_deg", [(t, 100.0 + t, 1.0) for t in range(11)])
    tol = tmp_path / "tol.toml"
    tol.write_text("[channel.alt_msl_m]\nabs = 0.25\n[channel.psi_deg]\nabs = 2.5\n")
    r = fm.compare(run, ref, tolerances=tol, series=True)
    assert r["verdict"] == "fail" and r["failed"] == 1
    ch = {c["channel"]: c for c in r["channels"]}
    assert ch["alt_msl_m"]["max_abs_diff"] == 0.5
    assert ch["alt_msl_m"]["worst_excess"] == 0.25
    assert ch["alt_msl_m"]["outside"] == 11
    assert ch["psi_deg"]["max_abs_diff"] == 2.0  # 359 against 1 deg, wrapped
    assert ch["psi_deg"]["pass"]
    assert list(ch["alt_msl_m"]["series"]["time_s"]) == list(range(11))

    w = fm.compare(run, ref, tolerances=tol, window_s=(2.0, 4.0), channels=["psi_deg"])
    assert w["pass"] and w["compared"] == 1 and w["channels"][0]["samples"] == 3


def test_compare_bad_input_raises_model_error(fm, tmp_path):
    run = _write(tmp_path / "run.csv", "time_s,alt_msl_m", [(0, 1), (1, 2)])
    with pytest.raises(fm.ModelError, match="nope.csv: cannot open"):
        fm.compare(run, tmp_path / "nope.csv")
    bad = tmp_path / "bad.csv"
    bad.write_text("time_s,alt_msl_m\n0,1\n1,inf\n")
    with pytest.raises(fm.ModelError, match=r"bad.csv:3: key 'alt_msl_m': expected a finite number"):
        fm.compare(run, bad)


def test_compare_plot_draws_every_channel(tmp_path):
    from fdmkit import compare_plot
    t = [0.1 * k for k in range(50)]
    chan = lambda name, f, ok: {  # noqa: E731
        "channel": name, "samples": 50, "pass": ok, "outside": 0 if ok else 3, "max_abs_diff": 0.1,
        "worst_excess": -0.1 if ok else 0.2, "worst_time_s": 1.0, "worst_run": f(1.0), "wrap_period": 0.0,
        "series": {"time_s": t, "run": [f(x) + 0.05 for x in t], "reference": [f(x) for x in t],
                   "band": [0.1] * 50}}
    result = {"run": "a.csv", "reference": "b.csv", "verdict": "fail",
              "channels": [chan("alt_msl_m", math.sin, True), chan("psi_deg", math.cos, False)]}
    out = tmp_path / "c.png"
    compare_plot.plot(result, str(out))
    assert out.read_bytes()[:8] == PNG
