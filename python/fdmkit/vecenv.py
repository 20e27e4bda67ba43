"""A vectorised reset/step environment over many aircraft, for reinforcement-learning loops.

No Gym dependency: observations, rewards and flags are NumPy arrays.

    env = fdmkit.VecEnv("scenarios/aerosonde_cruise.toml", n=64)
    obs = env.reset(seed=0)                      # (64, k)
    for _ in range(1000):
        actions = policy(obs)                    # (64, m) in the units of env.action_controls
        obs, reward, done, info = env.step(actions)
"""
import numpy as np

DEFAULT_OBSERVATIONS = ("alt_msl_m", "tas_mps", "alpha_deg", "beta_deg", "phi_deg", "theta_deg",
                        "psi_deg", "p_degps", "q_degps", "r_degps", "climb_rate_mps")
DEFAULT_ACTIONS = ("elevator_rad", "aileron_rad", "rudder_rad", "throttle_frac")


def survival_reward(obs, actions, terminated, env):
    """The default reward: the simulated time survived in this step (steps_per_action * dt_s),
    0 for a run that hit the ground or went non-finite during the step. Pass reward_fn for a
    real task; it is called as reward_fn(obs, actions, terminated, env) -> (N,) array, with obs
    the observations after the step (before any automatic reset)."""
    return np.where(terminated, 0.0, env.steps_per_action * env.dt_s)


class VecEnv:
    """N copies of one scenario stepped together in C++ (fdmkit.SimulationBatch).

    scenario: Scenario, path or dict. n: number of aircraft.
    observations: output channel names forming obs (N, k) (default DEFAULT_OBSERVATIONS).
    action_controls: control names set by actions (N, m) (default DEFAULT_ACTIONS); actions are
        clipped to the aircraft's control limits and replace the base controls (the scenario's
        input schedule, if any, still adds to them).
    reward_fn: reward_fn(obs, actions, terminated, env) -> (N,); default survival_reward.
    steps_per_action: integration steps per env.step (action repeat).
    max_time_s: episode length (default the scenario's duration): a run reaching it is truncated.
    reset_fn: reset_fn(rng, count, x0) -> (count, Aircraft.state_size) initial states, with rng a numpy Generator
        seeded by reset(seed) and x0 the scenario's initial state; default: every run at x0.
        With turbulence in the scenario, every episode also flies on a turbulence stream drawn
        from the same generator, so reset(seed) reproduces the gusts too.
    auto_reset: done runs restart at once; their last observation is in info["terminal_obs"].
    threads: C++ threads (0 = all cores).

    step() returns obs (N, k), reward (N,), done (N,) and info with the arrays terminated
    (ground or non-finite state), truncated (time limit), status (StepStatus codes), time_s and
    terminal_obs (N, k) (meaningful where done).
    """

    def __init__(self, scenario, n, observations=DEFAULT_OBSERVATIONS, action_controls=DEFAULT_ACTIONS,
                 reward_fn=None, steps_per_action=1, max_time_s=None, reset_fn=None, auto_reset=True,
                 threads=0):
        from . import native
        fm = native()
        self.scenario = fm.load_scenario(scenario) if not isinstance(scenario, fm.Scenario) else scenario
        self.n = int(n)
        self._batch = fm.SimulationBatch(self.scenario, self.n, threads)
        self._obs = fm.ChannelSet(list(observations))
        self.observations = self._obs.names
        self.action_controls = list(action_controls)
        unknown = [c for c in self.action_controls if c not in fm.control_names()]
        if unknown:
            raise ValueError(f"action_controls: unknown control {unknown}; expected names from "
                             f"{', '.join(fm.control_names())}")
        limits = self.scenario.aircraft.control_limits
        self.action_low = np.array([limits[c][0] for c in self.action_controls])
        self.action_high = np.array([limits[c][1] for c in self.action_controls])
        self.reward_fn = reward_fn or survival_reward
        self.steps_per_action = int(steps_per_action)
        if self.steps_per_action < 1:
            raise ValueError("steps_per_action: expected an integer >= 1")
        self.dt_s = self.scenario.dt_s
        self.max_time_s = self.scenario.duration_s if max_time_s is None else float(max_time_s)
        self.reset_fn = reset_fn
        self.auto_reset = auto_reset
        self._x0 = self.scenario.initial_state()
        self.rng = np.random.default_rng()

    @property
    def observation_shape(self):
        return (self.n, len(self.observations))

    @property
    def action_shape(self):
        return (self.n, len(self.action_controls))

    def _restart(self, indices):
        if self.scenario.has_turbulence:  # fresh gusts for every episode (restarts the runs)
            self._batch.set_turbulence_streams(indices, self.rng.integers(0, 2 ** 62, len(indices)).tolist())
        if self.reset_fn is None:
            self._batch.reset(indices)
            return
        states = np.asarray(self.reset_fn(self.rng, len(indices), self._x0.copy()), dtype=float)
        self._batch.set_states(indices, states.reshape(len(indices), -1))

    def reset(self, seed=None):
        """Every run back to its start; returns obs (N, k). seed seeds reset_fn's generator."""
        self.rng = np.random.default_rng(seed)
        self._restart(np.arange(self.n))
        return self._batch.sample(self._obs)

    def step(self, actions):
        """Applies actions (N, m), advances steps_per_action steps; returns obs, reward, done, info."""
        a = np.asarray(actions, dtype=float).reshape(self.action_shape)
        a = np.clip(a, self.action_low, self.action_high)
        self._batch.set_controls(self.action_controls, a)
        self._batch.step(self.steps_per_action)
        obs = self._batch.sample(self._obs)
        status = self._batch.status
        time_s = self._batch.time_s
        terminated = status != 0
        truncated = ~terminated & (time_s >= self.max_time_s - 1e-9 * self.dt_s)
        reward = np.asarray(self.reward_fn(obs, a, terminated, self), dtype=float).reshape(self.n)
        done = terminated | truncated
        info = {"terminated": terminated, "truncated": truncated, "status": status, "time_s": time_s,
                "terminal_obs": obs.copy()}
        if self.auto_reset and done.any():
            idx = np.flatnonzero(done)
            self._restart(idx)
            obs[idx] = self._batch.sample(self._obs)[idx]
        return obs, reward, done, info
