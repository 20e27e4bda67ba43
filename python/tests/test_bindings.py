"""The bindings against the command line (same code, same numbers) and their own contracts."""
import copy
import json

import numpy as np
import pytest

from conftest import ROOT, read_csv, run_cli

CRUISE = str(ROOT / "scenarios/aerosonde_cruise.toml")
NESC1 = str(ROOT / "scenarios/nesc/atmos_01.toml")
BALLISTIC = str(ROOT / "scenarios/ballistic_flat.toml")


@pytest.mark.parametrize("scenario,duration", [(CRUISE, 6.0), (NESC1, 3.0)])
def test_record_gives_the_numbers_of_fdmkit_run(fm, cli, tmp_path, scenario, duration):
    csv = tmp_path / "run.csv"
    run_cli(cli, "run", scenario, "--out", csv, "--duration-s", duration)
    expected = read_csv(csv)
    rec = fm.Simulation(scenario).record(until_s=duration)
    assert list(rec) == list(expected)
    for name, col in expected.items():
        # The CSV holds 12 significant digits.
        np.testing.assert_allclose(rec[name], col, rtol=1e-11, atol=0, err_msg=name)


def test_run_scenario_matches_the_command(fm, cli, tmp_path):
    a, b = tmp_path / "cli.csv", tmp_path / "py.csv"
    out = json.loads(run_cli(cli, "run", CRUISE, "--out", a, "--duration-s", 2, "--json").stdout)
    got = fm.run_scenario(CRUISE, out=str(b), duration_s=2.0)
    assert a.read_text() == b.read_text()
    assert set(got) == set(out)
    for k in out:
        if k not in ("wall_time_s", "csv", "sidecar"):
            assert got[k] == out[k], k


def test_outputs_name_every_channel_with_its_unit(fm):
    sim = fm.Simulation(CRUISE)
    names = [n for n, _ in fm.channels(CRUISE)]
    assert list(sim.outputs()) == names
    # Every aircraft's channels, then the Aerosonde's one electric engine (no gear, no tanks).
    common = [n for n, _ in fm.channels()]
    assert [n for n in names if n not in common] == ["engine_0_thrust_n", "engine_0_rpm", "engine_0_fuel_flow_kgps",
                                                     "engine_0_prop_efficiency", "engine_0_failure", "engine_0_fire"]
    out = sim.outputs(["alt_msl_m", "tas_mps"])
    assert out["alt_msl_m"] == pytest.approx(300.0)
    assert out["tas_mps"] == pytest.approx(25.0)
    cs = fm.ChannelSet(["alt_msl_m", "tas_mps"])
    np.testing.assert_array_equal(sim.sample(cs), [out["alt_msl_m"], out["tas_mps"]])


def test_state_array_and_named_fields_agree(fm):
    sim = fm.Simulation(CRUISE)
    sim.step(10)
    x, d = sim.state, sim.state_dict
    # The Aerosonde's layout: the rigid body (13), no sub-states (its electric motor has none), then
    # the discrete values: 6 turbulence, 7 latches of its one engine, 14 malfunction slots.
    assert x.shape == (sim.aircraft.state_size,) == (13 + 6 + 7 + 14,)
    assert sim.aircraft.continuous_state_size == 13
    assert sim.state_names[13:21] == ["turb_u_mps", "turb_v_mps", "turb_w_mps", "turb_p_radps", "turb_q_radps",
                                      "turb_r_radps", "engine_0_failure", "engine_0_held_throttle_frac"]
    assert sim.state_names[21:26] == ["engine_0_thrust_loss_frac", "engine_0_surge_loss_frac",
                                      "engine_0_surge_recovery_s", "engine_0_fire", "engine_0_propeller_fault"]
    assert sim.state_names[26:28] == ["airframe_delta_cd", "hydraulic_rate_loss_frac"]
    for i, name in enumerate(sim.state_names[13:], start=13):
        assert d[name] == x[i]
    np.testing.assert_array_equal(d["r_I_m"], x[0:3])
    np.testing.assert_array_equal(d["v_IB_I_mps"], x[3:6])
    np.testing.assert_array_equal(d["q_IB"], x[6:10])
    np.testing.assert_array_equal(d["w_IB_B_radps"], x[10:13])
    assert d["time_s"] == pytest.approx(10 * sim.dt_s)
    assert np.linalg.norm(d["q_IB"]) == pytest.approx(1.0, abs=1e-14)


def test_step_run_and_reset_are_one_timeline(fm):
    a, b = fm.Simulation(CRUISE), fm.Simulation(CRUISE)
    for _ in range(200):
        a.step()
    b.run(200 * b.dt_s)
    assert a.steps == b.steps == 200
    np.testing.assert_array_equal(a.state, b.state)
    x200 = a.state
    a.reset()
    assert a.time_s == 0.0
    a.step(200)
    np.testing.assert_array_equal(a.state, x200)


def test_save_and_restore_resume_bit_for_bit(fm):
    sim = fm.Simulation(CRUISE)
    sim.step(150)
    saved = sim.save_state()
    sim.step(300)
    after = sim.state
    sim.restore_state(saved)
    assert sim.steps == 150 and saved.time_s == pytest.approx(150 * sim.dt_s)
    np.testing.assert_array_equal(sim.state, saved.state)
    sim.step(300)
    np.testing.assert_array_equal(sim.state, after)
    assert np.frombuffer(saved.state_bytes, dtype=np.float64).shape == (sim.aircraft.state_size,)
    with pytest.raises(ValueError, match="another Simulation"):
        fm.Simulation(CRUISE).restore_state(saved)


def test_controls_by_handle_match_the_scenario_file(fm):
    d = fm.read_toml(CRUISE)
    del d["trim"]  # untrimmed, so that [controls] is what the flight uses
    d["initial"]["tas_mps"] = 25.0
    d["controls"] = {"throttle_frac": 0.68}
    d9 = copy.deepcopy(d)
    d9["controls"]["throttle_frac"] = 0.9
    from_file = fm.Simulation(fm.load_scenario(d9, base_dir=str(ROOT / "scenarios")))
    sim = fm.Simulation(fm.load_scenario(d, base_dir=str(ROOT / "scenarios")))
    h = sim.control_handle("throttle_frac")
    assert h.name == "throttle_frac"
    sim.set_control(h, 0.9)
    assert sim.control("throttle_frac") == 0.9
    sim.step(400)
    from_file.step(400)
    np.testing.assert_array_equal(sim.state, from_file.state)
    sim.reset()
    assert sim.control(h) == pytest.approx(0.68)


def test_dicts_compile_like_files(fm):
    d = fm.read_toml(CRUISE)
    a = fm.Simulation(CRUISE)
    b = fm.Simulation(fm.load_scenario(d, base_dir=str(ROOT / "scenarios")))
    a.step(100)
    b.step(100)
    np.testing.assert_array_equal(a.state, b.state)
    # The aircraft inline, as a dict: the same model, so the same numbers.
    d["aircraft"] = fm.read_toml(ROOT / "aircraft/aerosonde.toml")
    c = fm.Simulation(fm.load_scenario(d))
    c.step(100)
    np.testing.assert_array_equal(a.state, c.state)


def test_aircraft_properties_are_si(fm):
    ac = fm.load_aircraft(str(ROOT / "aircraft/nesc_sphere.toml"))
    assert ac.mass_kg == pytest.approx(14.59390294)  # 1 slug
    assert ac.inertia_kgm2[0, 0] == pytest.approx(3.6 * 1.3558179483314)  # slug ft^2
    assert ac.control_limits["throttle_frac"] == (0.0, 1.0)


def test_model_errors_are_value_errors_with_the_cli_message(fm, cli, tmp_path):
    text = (ROOT / "aircraft/point_mass.toml").read_text().replace("mass_kg = 1.0", "mass_kg = -2.0")
    (tmp_path / "bad.toml").write_text(text)
    scen = (ROOT / "scenarios/ballistic_flat.toml").read_text().replace("../aircraft/point_mass.toml", "bad.toml")
    (tmp_path / "s.toml").write_text(scen)
    r = run_cli(cli, "run", tmp_path / "s.toml", check=False)
    assert r.returncode == 2
    with pytest.raises(ValueError) as e:
        fm.load_scenario(str(tmp_path / "s.toml"))
    assert isinstance(e.value, fm.ModelError)
    assert r.stderr.strip() == f"fdmkit: error: {e.value}"
    assert "bad.toml" in str(e.value) and "mass.mass_kg" in str(e.value)
    assert e.value.key == "mass.mass_kg" and e.value.file.endswith("bad.toml")


def test_dict_errors_name_the_key(fm):
    d = fm.read_toml(BALLISTIC)
    d["initial"]["ground_speed_knots"] = 3.0
    with pytest.raises(ValueError, match="initial.ground_speed_knots"):
        fm.load_scenario(d, base_dir=str(ROOT / "scenarios"), file="my dict")
    with pytest.raises(ValueError, match="unsupported Python type 'set'"):
        fm.load_scenario({"initial": {"x": {1, 2}}})
    with pytest.raises(ValueError, match="unknown control channel"):
        fm.Simulation(BALLISTIC).control_handle("elevator_deg_per_s")
    with pytest.raises(ValueError, match=str(fm.Simulation(BALLISTIC).aircraft.state_size)):
        fm.Simulation(BALLISTIC).set_state(np.zeros(3))
    with pytest.raises(ValueError, match="unknown column 'nope'"):
        fm.ChannelSet(["nope"])


def test_run_errors_are_runtime_errors(fm, tmp_path):
    with pytest.raises(RuntimeError, match="cannot write the output file"):
        fm.run_scenario(BALLISTIC, out=str(tmp_path))  # a directory, not a file


def test_run_refuses_a_negative_time_as_the_command_does(fm):
    # `fdmkit run --duration-s -5` is refused; so is sim.run(-5.0), instead of returning ok.
    sim = fm.Simulation(CRUISE)
    for bad in (-5.0, float("nan"), float("inf")):
        with pytest.raises(ValueError, match="until_s"):
            sim.run(bad)
    assert sim.time_s == 0.0


def test_set_control_past_the_limits_holds_the_surface_at_its_stop(fm):
    # aircraft/aerosonde.toml: elevator_limits_deg = [-30.0, 30.0]. 200 deg from Python keeps the
    # elevator at +30 deg (the scenario's 2 deg doublet on top changes nothing) and counts every step.
    limit = np.radians(30.0)
    sim = fm.Simulation(CRUISE)
    sim.set_control("elevator_rad", np.radians(200.0))
    rec = sim.record(["elevator_pos_rad"], rate_hz=0, until_s=2.0)
    pos = rec["elevator_pos_rad"]
    assert np.all(np.abs(pos) <= limit + 1e-12), np.degrees(pos.max())
    np.testing.assert_allclose(pos[1:], limit, rtol=0, atol=1e-12)
    assert abs(sim.saturated_s["elevator_rad"] - 2.0) <= sim.dt_s + 1e-12
    assert "aileron_rad" not in sim.saturated_s
