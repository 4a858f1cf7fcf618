import copy

import numpy as np
import pytest

import keepaway3d as k3


def play_aec(env, policy, seed=None):
    """Plays one AEC episode; the decisions (keeper, time, reward) and the rewards summed per keeper."""
    env.reset(seed=seed)
    seen, sums = [], {a: 0.0 for a in env.possible_agents}
    for agent in env.agent_iter():
        obs, reward, term, trunc, info = env.last()
        sums[agent] += reward
        if term or trunc:
            env.step(None)
            continue
        seen.append((agent, info["time_s"], reward, obs.tobytes()))
        env.step(policy(agent, obs))
    return seen, sums


def test_aec_api_contract():
    env = k3.KeepawayAECEnv(seed=3)
    assert env.possible_agents == ["keeper_0", "keeper_1", "keeper_2"]
    env.reset(seed=3)
    a = env.agent_selection
    assert a in env.agents
    obs_space, act_space = env.observation_space(a), env.action_space(a)
    assert obs_space.shape == (15,) and obs_space.dtype == np.float32
    assert act_space.n == 3
    obs, reward, term, trunc, info = env.last()
    assert obs.dtype == np.float32 and obs.shape == (15,)
    assert obs_space.contains(obs)
    assert reward == 0.0 and not term and not trunc
    assert set(env.rewards) == set(env.terminations) == set(env.truncations) == set(env.infos) == set(env.agents)
    # the end: every keeper terminates and leaves when stepped with None
    seen, _ = play_aec(env, lambda agent, obs: 0)
    assert env.agents == []
    assert len(seen) > 0


def test_aec_rewards_are_the_smdp_times_and_sum_to_the_episode_length():
    env = k3.KeepawayAECEnv(seed=5)
    rng = np.random.default_rng(0)
    seen, sums = play_aec(env, lambda agent, obs: int(rng.integers(3)), seed=5)
    outcome = env.episode.outcome()
    first = {}
    for agent, t, reward, _ in seen:
        first.setdefault(agent, t)
    for agent, total in sums.items():
        if agent in first:
            assert total == pytest.approx(outcome["end_s"] - first[agent], abs=1e-9)
        else:
            assert total == 0.0


def test_aec_seeded_reproducibility_and_next_episode():
    env1, env2 = k3.KeepawayAECEnv(), k3.KeepawayAECEnv()
    pol = lambda agent, obs: int(obs[1] * 10) % 3  # noqa: E731
    a, _ = play_aec(env1, pol, seed=11)
    b, _ = play_aec(env2, pol, seed=11)
    assert a == b
    c, _ = play_aec(env1, pol)  # episode 1 of seed 11
    assert c != a
    d, _ = play_aec(env2, pol)
    assert c == d


def test_gym_api_contract_and_reproducibility():
    env = k3.KeepawayEnv()
    assert env.observation_space.shape == (15,) and env.action_space.n == 3

    def run(seed):
        obs, info = env.reset(seed=seed)
        assert obs.dtype == np.float32 and env.observation_space.contains(obs)
        total, steps, trace = 0.0, 0, []
        while True:
            obs, reward, terminated, truncated, info = env.step(steps % 3)
            assert reward >= 0.0
            total += reward
            steps += 1
            trace.append((reward, obs.tobytes()))
            if terminated or truncated:
                return total, trace, info

    t1, tr1, info = run(2)
    t2, tr2, _ = run(2)
    assert tr1 == tr2
    o = info["outcome"]
    assert o["decisions"] == len(tr1)
    assert t1 <= o["duration_s"] + 1e-9 and t1 > 0
    with pytest.raises(ValueError, match="after the end"):
        env.step(0)


def test_an_always_hold_python_episode_equals_the_cpp_one_second_for_second():
    for seed, episode in ((1, 0), (1, 3), (7, 2)):
        ref = k3.run_episode("always-hold", episode=episode, seed=seed)
        env = k3.KeepawayAECEnv(seed=seed, episode=episode)
        env.reset()
        times, keepers, rewards = [], [], []
        for agent in env.agent_iter():
            obs, reward, term, trunc, info = env.last()
            if term or trunc:
                env.step(None)
                continue
            times.append(info["time_s"])
            keepers.append(int(agent.split("_")[1]))
            rewards.append(env.rewards[agent])
            env.step(0)
        out = env.episode.outcome()
        assert times == ref["decision_times_s"]
        assert keepers == ref["decision_keepers"]
        assert rewards == ref["decision_rewards_s"]
        for key in ("duration_s", "end_s", "cycles", "decisions", "kicks", "reason", "keeper_ball_error_m"):
            assert out[key] == ref[key], key


def test_a_copied_episode_goes_on_as_the_original():
    game = k3.Game(seed=4)
    e = k3.Episode(game, 0)
    for _ in range(3):
        e.act(0)
    c1, c2 = e.copy(), copy.deepcopy(e)
    for x in (e, c1, c2):
        n = 0
        while not x.done:
            x.act(n % 3)
            n += 1
    assert e.outcome() == c1.outcome() == c2.outcome()


def test_decide_reads_the_next_decision_as_the_properties_do():
    e = k3.Episode(k3.Game(seed=2), 1)
    d = e.pending()
    while d is not None:
        keeper, reward, obs, t, first = d
        assert (keeper, reward, t, first) == (e.keeper, e.reward_s, e.decision_time_s, e.first)
        assert np.array_equal(obs, e.observation()) and obs.dtype == np.float32
        d = e.decide(0)
    assert e.done and e.pending() is None


def test_bad_arguments_raise_value_error():
    env = k3.KeepawayAECEnv(seed=1)
    with pytest.raises(ValueError, match="before reset"):
        env.step(0)
    env.reset()
    with pytest.raises(ValueError, match="out of range"):
        env.step(3)
    with pytest.raises(ValueError, match="out of range"):
        env.step(-1)
    with pytest.raises(ValueError, match="integer"):
        env.step(0.5)
    with pytest.raises(ValueError, match="integer"):
        env.step(True)
    e = k3.Episode(k3.Game(seed=1), 0)
    with pytest.raises(ValueError, match="out of range"):
        e.act(7)
    e.hold_to_end()
    with pytest.raises(ValueError, match="ended"):
        e.act(0)
    with pytest.raises(ValueError, match="tracker"):
        k3.KeepawayEnv(tracker="no-such-tracker")
    with pytest.raises(ValueError):
        k3.Game(sets=["keepaway.keepers=0"])
    with pytest.raises(ValueError):
        k3.Game(sets=["no.such.parameter=1"])


def test_minimal_spaces():
    d = k3.Discrete(3)
    assert d.n == 3 and d.contains(2) and not d.contains(3) and not d.contains(-1) and not d.contains(1.0)
    d.seed(0)
    assert all(d.contains(d.sample()) for _ in range(50))
    b = k3.Box(0.0, np.inf, shape=(4,), dtype=np.float32)
    assert b.shape == (4,) and b.dtype == np.float32 and np.all(b.low == 0) and np.all(np.isinf(b.high))
    assert b.contains(np.ones(4, np.float32)) and not b.contains(-np.ones(4, np.float32))
    assert not b.contains(np.ones(3, np.float32))
    b.seed(1)
    assert b.contains(b.sample())
