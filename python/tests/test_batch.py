"""simulate_batch and VecEnv: the same numbers as single runs, bit for bit, whatever the threads."""
import numpy as np
import pytest

from conftest import ROOT

CRUISE = str(ROOT / "scenarios/aerosonde_cruise.toml")
BALLISTIC = str(ROOT / "scenarios/ballistic_flat.toml")


def perturbed_states(fm, scenario, n, seed=3):
    rng = np.random.default_rng(seed)
    x0 = fm.load_scenario(scenario).initial_state()
    x = np.tile(x0, (n, 1))
    x[:, 2] += rng.normal(0.0, 5.0, n)        # altitude (I is NED on a flat Earth)
    x[:, 3] += rng.normal(0.0, 1.0, n)        # speed north
    x[:, 11] += rng.normal(0.0, 0.02, n)      # pitch rate
    return x


def test_batch_is_bit_identical_to_single_runs_for_any_thread_count(fm):
    n, steps, every = 7, 240, 8
    x = perturbed_states(fm, CRUISE, n)
    sc = fm.load_scenario(CRUISE)
    controls = np.tile(np.array([sc.base_controls[c] for c in fm.control_names()]), (n, 1))
    controls[:, 3] = np.linspace(0.4, 0.9, n)  # throttle per run
    results = [fm.simulate_batch(CRUISE, x, controls, steps=steps, threads=t, record_every=every, channels="all")
               for t in (1, 2, 4)]
    r = results[0]
    assert r.data.shape == (n, steps // every + 1, len(fm.channels(CRUISE)))
    for other in results[1:]:
        assert np.array_equal(other.data, r.data)
        assert np.array_equal(other.final_states, r.final_states)
    cs = fm.ChannelSet(r.channels)
    for i in range(n):
        sim = fm.Simulation(CRUISE)
        sim.set_state(x[i])
        sim.set_control("throttle_frac", controls[i, 3])
        rows = [sim.sample(cs)]
        for _ in range(steps // every):
            sim.step(every)
            rows.append(sim.sample(cs))
        assert np.array_equal(np.array(rows), r.data[i]), f"run {i}"
        assert np.array_equal(sim.state, r.final_states[i])
    np.testing.assert_allclose(r.time_s, np.arange(steps // every + 1) * every * sc.dt_s, rtol=1e-15)


def test_batch_controls_as_a_dict_and_channel_subset(fm):
    x = perturbed_states(fm, CRUISE, 3)
    thr = np.array([0.5, 0.6, 0.7])
    a = fm.simulate_batch(CRUISE, x, {"throttle_frac": thr}, steps=50, channels=["alt_msl_m", "tas_mps"])
    assert a.channels == ["alt_msl_m", "tas_mps"]
    sc = fm.load_scenario(CRUISE)
    full = np.tile(np.array([sc.base_controls[c] for c in fm.control_names()]), (3, 1))
    full[:, 3] = thr
    b = fm.simulate_batch(CRUISE, x, full, steps=50, channels=["alt_msl_m", "tas_mps"])
    assert np.array_equal(a.data, b.data)
    assert a.channel("tas_mps").shape == (3, 51)


def test_batch_records_only_the_channels_asked_for(fm):
    # Oracle: the same runs recording every channel; a selection is those columns, bit for bit.
    n, steps, every = 4, 120, 4
    x = perturbed_states(fm, CRUISE, n)
    full = fm.simulate_batch(CRUISE, x, steps=steps, record_every=every, channels="all")
    assert full.channels == [name for name, _ in fm.channels(CRUISE)]
    default = fm.simulate_batch(CRUISE, x, steps=steps, record_every=every)
    assert default.channels == fm.batch_default_channels()
    assert {"time_s", "alt_msl_m", "theta_deg", "tas_mps", "alpha_deg", "beta_deg"} <= set(default.channels)
    for r in (default, fm.simulate_batch(CRUISE, x, steps=steps, record_every=every, channels=["q_degps", "cl", "alt_msl_m"]),
              fm.simulate_batch(CRUISE, x, steps=steps, record_every=every, channels=fm.ChannelSet(["mach"]))):
        assert r.data.shape == (n, steps // every + 1, len(r.channels))
        cols = [full.channels.index(c) for c in r.channels]
        assert np.array_equal(r.data, full.data[:, :, cols])
    # record_every_s: the same samples as record_every in steps.
    dt = fm.load_scenario(CRUISE).dt_s
    by_time = fm.simulate_batch(CRUISE, x, steps=steps, record_every_s=every * dt)
    assert np.array_equal(by_time.data, default.data)
    assert np.array_equal(by_time.time_s, default.time_s)


def test_batch_channel_and_rate_errors_come_before_any_step(fm):
    with pytest.raises(ValueError, match=r"unknown channel 'alt_msl' for aircraft .*did you mean 'alt_msl_m'\?"):
        fm.simulate_batch(CRUISE, n=2, steps=10 ** 9, channels=["time_s", "alt_msl"])  # refused at once
    with pytest.raises(ValueError, match="at least one channel"):
        fm.simulate_batch(CRUISE, n=2, steps=1, channels=[])
    dt = fm.load_scenario(CRUISE).dt_s
    with pytest.raises(ValueError, match="record_every_s.*whole number of steps"):
        fm.simulate_batch(CRUISE, n=2, steps=10 ** 9, record_every_s=1.5 * dt)
    with pytest.raises(ValueError, match="record_every or record_every_s, not both"):
        fm.simulate_batch(CRUISE, n=2, steps=1, record_every=2, record_every_s=2 * dt)
    with pytest.raises(ValueError, match=r"record_every_s.*expected a time > 0 s"):
        fm.simulate_batch(CRUISE, n=2, steps=1, record_every_s=-0.2)
    # A misspelt keyword is named with the one meant, not pybind11's whole signature.
    with pytest.raises(TypeError, match=r"unknown keyword 'chanels'; did you mean 'channels'\?"):
        fm.simulate_batch(CRUISE, n=2, steps=1, chanels=["time_s"])


def test_stopped_runs_end_with_nan_and_their_status(fm):
    # Ballistic flights of different speeds stop at the ground at different steps.
    sc = fm.load_scenario(BALLISTIC)
    x = np.tile(sc.initial_state(), (3, 1))
    x[:, 3:6] *= np.array([1.0, 0.5, 0.25])[:, None]
    r = fm.simulate_batch(sc, x, steps=2000, channels=["time_s", "alt_msl_m"])
    assert (r.status == int(fm.StepStatus.below_stop_altitude)).all()
    g = 9.80665
    for i, scale in enumerate([1.0, 0.5, 0.25]):
        flight = 2 * 50.0 * scale * np.sin(np.radians(45.0)) / g
        assert r.steps[i] == int(np.floor(flight / sc.dt_s)) + 1
        assert np.isnan(r.data[i, r.steps[i] + 1:, :]).all()
        assert np.isfinite(r.data[i, : r.steps[i] + 1, :]).all()


def test_batch_errors(fm):
    with pytest.raises(ValueError, match=r"\(N, %d\): this aircraft's state_size" % fm.load_aircraft(str(ROOT / "aircraft/aerosonde.toml")).state_size):
        fm.simulate_batch(CRUISE, np.zeros((3, 5)))
    with pytest.raises(ValueError, match="turbulence_streams"):
        fm.simulate_batch(CRUISE, n=2, turbulence_streams=[1, 2, 3], steps=1)
    with pytest.raises(ValueError, match="unknown control channel"):
        fm.simulate_batch(CRUISE, n=2, controls={"warp_frac": 1.0}, steps=1)
    with pytest.raises(ValueError, match="record_every"):
        fm.simulate_batch(CRUISE, n=2, steps=1, record_every=0)


def test_vecenv_steps_like_single_simulations(fm):
    obs_names = ["alt_msl_m", "tas_mps", "theta_deg"]
    env = fm.VecEnv(CRUISE, 4, observations=obs_names, action_controls=["elevator_rad", "throttle_frac"],
                    steps_per_action=5)
    obs, _ = env.reset(seed=1)
    assert obs.shape == (4, 3)
    actions = np.column_stack([np.full(4, np.radians(-7.1)), np.linspace(0.5, 0.8, 4)])
    for _ in range(20):
        obs, reward, terminated, truncated, info = env.step(actions)
    assert reward.shape == (4,) and not (terminated | truncated).any()
    np.testing.assert_allclose(reward, 5 * env.dt_s)
    for i in range(4):
        sim = fm.Simulation(CRUISE)
        sim.set_control("elevator_rad", actions[i, 0])
        sim.set_control("throttle_frac", actions[i, 1])
        sim.step(100)
        assert np.array_equal(sim.sample(fm.ChannelSet(obs_names)), obs[i])


def test_vecenv_terminates_resets_and_takes_a_reward_function(fm):
    def reset_fn(rng, count, x0):
        x = np.tile(x0, (count, 1))
        x[:, 3:6] *= rng.uniform(0.5, 1.0, (count, 1))
        return x

    env = fm.VecEnv(BALLISTIC, 3, observations=["alt_msl_m", "x_north_m"], action_controls=[],
                    steps_per_action=10, reset_fn=reset_fn,
                    reward_fn=lambda obs, a, term, e: obs[:, 1])
    env.reset(seed=7)
    seen_done = np.zeros(3, bool)
    for _ in range(80):
        obs, reward, terminated, truncated, info = env.step(np.zeros((3, 0)))
        done = terminated | truncated
        if done.any():
            assert (info["final_obs"][done, 0] < 0.0).all()      # below the ground when it stopped
            assert (obs[done, 0] == 0.0).all()                  # restarted on the ground
            assert terminated[done].all() and not truncated.any()
            assert np.array_equal(info["_final_obs"], done)
        seen_done |= done
    assert seen_done.all()
    with pytest.raises(ValueError, match="unknown control"):
        fm.VecEnv(BALLISTIC, 2, action_controls=["thrust_n"])


TURBULENT = str(ROOT / "scenarios/turbulence/aerosonde_dryden_moderate.toml")


def test_turbulence_streams_per_run_match_single_runs(fm):
    streams = [4, 0, 4, 9]
    steps = 200
    runs = [fm.simulate_batch(TURBULENT, n=4, steps=steps, threads=t, turbulence_streams=streams,
                              channels=["alt_msl_m", "wind_down_mps", "q_degps"]) for t in (1, 2)]
    assert np.array_equal(runs[0].data, runs[1].data)
    for i, k in enumerate(streams):
        sc = fm.load_scenario(TURBULENT)
        sc.turbulence_stream = k
        sim = fm.Simulation(sc)
        sim.step(steps)
        assert np.array_equal(sim.state, runs[0].final_states[i]), f"run {i}"
    assert np.array_equal(runs[0].data[0], runs[0].data[2])       # same stream, same gusts
    assert not np.array_equal(runs[0].data[0], runs[0].data[3])   # another stream, other gusts


def test_vecenv_reset_seed_reproduces_the_gusts(fm):
    def roll(seed):
        env = fm.VecEnv(TURBULENT, 3, action_controls=[])
        env.reset(seed=seed)
        for _ in range(50):
            obs, _, _, _, _ = env.step(np.zeros((3, 0)))
        return obs
    a = roll(1)
    assert np.array_equal(a, roll(1))
    assert not np.array_equal(a, roll(2))
    assert len(set(a[:, 0])) == 3  # each aircraft in its own gusts


def test_without_gear_or_stop_the_ground_ends_the_run(fm, tmp_path):
    # The same launch with its [stop] removed: the point mass has no gear, so the ground (0 m)
    # ends each flight at the step after t = 2 v sin(theta) / g, as the stop altitude did.
    text = open(BALLISTIC).read().replace("[stop]\nbelow_alt_msl_m = 0.0\n", "")
    text = text.replace('"../aircraft/', '"' + str(ROOT / "aircraft") + '/').replace("out/ballistic_flat.csv", str(tmp_path / "b.csv"))
    path = tmp_path / "no_stop.toml"
    path.write_text(text)
    sc = fm.load_scenario(str(path))
    r = fm.simulate_batch(sc, n=1, steps=2000, channels=["time_s", "alt_msl_m"])
    assert int(r.status[0]) == int(fm.StepStatus.ground_contact)
    flight = 2 * 50.0 * np.sin(np.radians(45.0)) / 9.80665
    assert r.steps[0] == int(np.floor(flight / sc.dt_s)) + 1
