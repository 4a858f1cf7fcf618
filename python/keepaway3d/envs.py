"""The keepaway environments, and the soccer scenario of Table I.

The keepaway ones play the embedded simulator's keepaway (C++): a step runs the
simulation to the next keeper in possession that must decide. Observations
are that keeper's own state variables (its world model's beliefs, never the
true state) as float32; actions are Discrete(keepers): 0 holds the ball, k
passes to the k-th nearest teammate.

Episode i of root seed s is the C++ episode i of seed s: the same start and
noise streams as `keepaway3d baselines --seed s`. reset(seed=s) starts a
new game with root seed s at episode 0; reset() goes on with the next
episode index.

SoccerEnv plays `keepaway3d track`'s runs (env/soccer_env.h) cycle by
cycle: the percept stream and every tracker's estimate, with the truth they
are scored against.
"""
import numpy as np

from .spaces import Box, Discrete

try:
    from . import _keepaway3d as _core
except ImportError:
    import _keepaway3d as _core

try:  # pragma: no cover - only where Gymnasium is installed
    import gymnasium as _gym
    _GymBase = _gym.Env
except ImportError:
    _GymBase = object

try:  # pragma: no cover - only where PettingZoo is installed
    from pettingzoo import AECEnv as _AECBase
except ImportError:
    _AECBase = object


def _check_action(action, n):
    if type(action) is int and 0 <= action < n:  # the common case, fast
        return action
    if isinstance(action, (bool, np.bool_)) or not isinstance(action, (int, np.integer)):
        if isinstance(action, np.ndarray) and action.shape == () and np.issubdtype(action.dtype, np.integer):
            action = int(action)
        else:
            raise ValueError(f"an action is an integer 0..{n - 1} (got {action!r})")
    if not 0 <= int(action) < n:
        raise ValueError(f"action {int(action)} is out of range: 0 (hold) to {n - 1} (pass to the nearest teammates)")
    return int(action)


class _Keepaway:
    """What both environments share: the game, the episode and the spaces."""

    def _setup(self, seed, tracker, taker_tracker, sets, episode):
        self._tracker, self._taker_tracker, self._sets = tracker, taker_tracker, list(sets)
        self._game = _core.Game(seed, tracker, taker_tracker, self._sets)
        self._next_episode = int(episode)
        n = self._game.num_state_vars
        self._obs_space = Box(0.0, np.inf, shape=(n,), dtype=np.float32)
        self._act_space = Discrete(self._game.num_actions)
        self._episode = None

    def _new_episode(self, seed):
        if seed is not None:
            self._game = _core.Game(int(seed), self._tracker, self._taker_tracker, self._sets)
            self._next_episode = 0
        self._episode = _core.Episode(self._game, self._next_episode)
        self._next_episode += 1
        return self._episode

    @property
    def game(self):
        return self._game

    @property
    def episode(self):
        """The C++ episode (copyable: episode.copy())."""
        return self._episode


class KeepawayAECEnv(_Keepaway, _AECBase):
    """One agent per keeper ("keeper_0" .. "keeper_{n-1}"), PettingZoo's AEC shape.

    agent_selection is the keeper that must decide; rewards[k] is the time
    since keeper k's previous decision (the paper's SMDP reward), and at the
    end every keeper gets the time from its last decision to the end. A
    finished keeper is stepped with None to leave `agents`.
    """

    metadata = {"name": "keepaway3d_v0", "render_modes": [], "is_parallelizable": False}

    def __init__(self, seed=1, tracker="ekf", taker_tracker="ekf", sets=(), episode=0):
        self._setup(seed, tracker, taker_tracker, sets, episode)
        self.possible_agents = [f"keeper_{k}" for k in range(self._game.keepers)]
        self.agents = []
        self._live = False  # an episode under way with a keeper to decide
        self.render_mode = None

    def observation_space(self, agent):
        return self._obs_space

    def action_space(self, agent):
        return self._act_space

    @property
    def num_agents(self):
        return len(self.agents)

    @property
    def max_num_agents(self):
        return len(self.possible_agents)

    def reset(self, seed=None, options=None):
        self._new_episode(seed)
        self.agents = list(self.possible_agents)
        self.rewards = {a: 0.0 for a in self.agents}
        self._cumulative_rewards = {a: 0.0 for a in self.agents}
        self.terminations = {a: False for a in self.agents}
        self.truncations = {a: False for a in self.agents}
        self.infos = {a: {} for a in self.agents}
        self._obs = {a: np.zeros(self._obs_space.shape, np.float32) for a in self.agents}
        self._rewarded = None
        self._sync(self._episode.pending())

    def _sync(self, d):
        """Reads the C++ episode after it moved on: `d` its pending decision, None at the end."""
        e = self._episode
        if self._rewarded is not None:  # only one keeper had a reward since the last step
            self.rewards[self._rewarded] = 0.0
        if d is not None:
            keeper, r, obs, t, first = d
            a = self.possible_agents[keeper]
            self._obs[a] = obs
            self.rewards[a] = r
            self._cumulative_rewards[a] += r
            self.infos[a] = {"time_s": t, "first": first}
            self.agent_selection = self._rewarded = a
            self._live = True
            return
        self._live = False
        self._rewarded = None
        outcome = e.outcome()
        truncated = outcome["reason"] == "time"
        for k, a in enumerate(self.possible_agents):
            r = e.terminal_reward_s[k]
            self.rewards[a] = r
            self._cumulative_rewards[a] += r
            self.terminations[a] = not truncated
            self.truncations[a] = truncated
            self.infos[a] = {"outcome": outcome, "decided": e.decided[k]}
        self.agent_selection = self.agents[0]

    def observe(self, agent):
        # each decision's observation is a new array: no copy is needed to keep it
        return self._obs[agent]

    def last(self, observe=True):
        a = self.agent_selection
        return (self.observe(a) if observe else None, self._cumulative_rewards[a], self.terminations[a],
                self.truncations[a], self.infos[a])

    def step(self, action):
        if self._live:  # a keeper decides: the fast path
            if type(action) is not int or not 0 <= action < self._act_space.n:
                action = _check_action(action, self._act_space.n)
            self._cumulative_rewards[self.agent_selection] = 0.0
            self._sync(self._episode.decide(action))
            return
        if self._episode is None:
            raise ValueError("step before reset(): reset() starts an episode")
        if not self.agents:
            raise ValueError("step after the end: every keeper has left; reset() starts the next episode")
        a = self.agent_selection
        if self.terminations[a] or self.truncations[a]:
            if action is not None:
                raise ValueError(f"step after the end: {a} has finished, step it with None (got {action!r})")
            self.agents.remove(a)
            for d in (self.rewards, self._cumulative_rewards, self.terminations, self.truncations, self.infos):
                del d[a]
            if self.agents:
                self.agent_selection = self.agents[0]
            return
        action = _check_action(action, self._act_space.n)
        self._cumulative_rewards[a] = 0.0
        self._sync(self._episode.decide(action))

    def agent_iter(self, max_iter=2 ** 63):
        i = 0
        while self.agents and i < max_iter:
            yield self.agent_selection
            i += 1

    def render(self):
        return None

    def close(self):
        pass


class KeepawayEnv(_Keepaway, _GymBase):
    """One policy for every keeper, Gymnasium's shape.

    A step's reward is the simulated time from this decision to the next
    one (by any keeper) or to the end, so an episode's rewards sum to its
    length from the first decision. terminated: the takers won or the ball
    left the region; truncated: keepaway.max_episode_s was reached. info
    holds the deciding keeper and, at the end, the episode's outcome.
    An episode that ends before any decision is skipped by reset().
    """

    metadata = {"render_modes": []}

    def __init__(self, seed=1, tracker="ekf", taker_tracker="ekf", sets=(), episode=0):
        self._setup(seed, tracker, taker_tracker, sets, episode)
        self.observation_space = self._obs_space
        self.action_space = self._act_space
        self.render_mode = None
        self._ended = True

    def reset(self, seed=None, options=None):
        if _GymBase is not object:
            super().reset(seed=seed)  # Gymnasium's own seeding of np_random
        e = self._new_episode(seed)
        while e.done:
            e = self._new_episode(None)
        self._ended = False
        self._t = e.decision_time_s
        return e.observation(), {"keeper": e.keeper, "time_s": self._t}

    def step(self, action):
        if self._episode is None:
            raise ValueError("step before reset(): reset() starts an episode")
        if self._ended:
            raise ValueError("step after the end: the episode has ended; reset() starts the next one")
        action = _check_action(action, self._act_space.n)
        e = self._episode
        d = e.decide(action)
        if d is not None:
            keeper, _, obs, t, _ = d
            reward, self._t = t - self._t, t
            return obs, reward, False, False, {"keeper": keeper, "time_s": t}
        outcome = e.outcome()
        self._ended = True
        reward = outcome["end_s"] - self._t
        truncated = outcome["reason"] == "time"
        obs = np.zeros(self._obs_space.shape, np.float32)
        return obs, reward, not truncated, truncated, {"outcome": outcome}

    def render(self):
        return None

    def close(self):
        pass


def _param_sets(params):
    """Keyword parameters as configuration overrides: "__" for "." (soccer__max_time_s: soccer.max_time_s)."""
    return [f"{key.replace('__', '.')}={value}" for key, value in params.items()]


class SoccerEnv:
    """The soccer scenario of Table I, one 20 ms cycle per step.

    One agent plays the default soccer behaviour until a goal or
    soccer.max_time_s ("soccer"), or stands and watches the balls a trainer
    rolls past it for standing.duration_s ("standing"); every tracker
    (`trackers`) sees the identical percept stream and the agent's skills
    act on `control`'s. Run r of root seed s is run r of seed s of
    `keepaway3d track --seed s`: the same start, trainer balls and noise.

    step() plays a cycle and returns what it was: time_s, cycle,
    has_vision (a camera frame came), seen (the camera's ball in the torso
    frame, or None), odometry (dx_m, dy_m, dtheta_rad), ball (the true ball,
    x, y, z) and pose (the true torso pose, x, y, theta) when the agent
    sensed, self (its own pose estimate), in_view, scored (the cycle counts
    in track's errors), estimates (tracker -> (x, y) in the field frame, or
    None without an estimate), done and end ("goal", "time" or "none").
    Parameters are configuration keys with "__" for "."
    (SoccerEnv(soccer__max_time_s=60)), or "key=value" strings in `sets`.
    """

    def __init__(self, scenario="soccer", seed=1, control="ekf", sets=(), **params):
        self._scenario, self._control = scenario, control
        self._sets = list(sets) + _param_sets(params)
        self._game = _core.SoccerGame(scenario, int(seed), control, self._sets)
        self._episode = None

    @property
    def game(self):
        return self._game

    @property
    def trackers(self):
        """The trackers' names, in the order of track's summary."""
        return list(self._game.trackers)

    @property
    def episode(self):
        """The C++ episode (copyable: episode.copy())."""
        return self._episode

    def reset(self, seed=None, run=0):
        """Starts run `run` of root seed `seed` (None: the current one), before its first cycle."""
        if seed is not None:
            self._game = _core.SoccerGame(self._scenario, int(seed), self._control, self._sets)
        self._episode = _core.SoccerEpisode(self._game, int(run))
        return {"seed": self._game.seed, "run": int(run), "time_s": 0.0}

    def step(self):
        if self._episode is None:
            raise ValueError("step before reset(): reset() starts a run")
        if self._episode.done:
            raise ValueError("step after the end: the run has ended; reset() starts another")
        return self._episode.step()

    def close(self):
        pass
