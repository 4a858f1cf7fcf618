import copy
import math

import pytest

import keepaway3d as k3

# short runs: the same code paths as the full ones, a few seconds of simulation
SHORT = {"soccer__max_time_s": 30, "standing__duration_s": 15}


def play(env, seed=None, run=0):
    env.reset(seed=seed, run=run)
    cycles = []
    while True:
        c = env.step()
        cycles.append(c)
        if c["done"]:
            return cycles


def errors(runs, trackers):
    """track's mean absolute errors per tracker: summed over each run's scored cycles (a tracker
    without an estimate at the robot's feet), the runs' sums pooled, as track sums them."""
    out = {}
    for name in trackers:
        ax = ay = 0.0
        n = 0
        for cycles in runs:
            rx = ry = 0.0
            for c in cycles:
                if not c["scored"]:
                    continue
                est = c["estimates"][name] or c["self"][:2]
                rx += abs(est[0] - c["ball"][0])
                ry += abs(est[1] - c["ball"][1])
                n += 1
            ax += rx
            ay += ry
        out[name] = (ax / n, ay / n, n)
    return out


def test_soccer_env_steps_a_cycle_at_a_time_and_is_reproducible():
    env = k3.SoccerEnv(seed=2, **SHORT)
    assert env.trackers == k3.tracker_names()
    a = play(env)
    b = play(k3.SoccerEnv(seed=2, **SHORT))
    assert a == b
    c = a[0]
    assert set(c) >= {"time_s", "has_vision", "seen", "odometry", "ball", "pose", "self", "in_view", "scored",
                      "estimates", "done", "end"}
    assert set(c["estimates"]) == set(env.trackers)
    assert len(a) == round(30 / 0.02) or a[-1]["end"] == "goal"
    assert a[-1]["end"] in ("goal", "time") and not any(x["done"] for x in a[:-1])
    assert [x["time_s"] for x in a[:3]] == pytest.approx([0.0, 0.02, 0.04])
    assert any(x["seen"] is not None for x in a) and any(x["scored"] for x in a)
    # another seed or run is another run
    assert play(env, seed=3)[0]["ball"] != c["ball"]
    assert play(env, seed=2, run=1)[0]["ball"] != c["ball"]
    with pytest.raises(ValueError):
        env.step()  # after the end


@pytest.mark.parametrize("scenario", ["soccer", "standing"])
def test_soccer_env_errors_equal_the_track_commands(scenario):
    sets = [f"{k.replace('__', '.')}={v}" for k, v in SHORT.items()]
    summary = k3.track(runs=2, seed=4, seeds=1, scenario=scenario, sets=sets)
    env = k3.SoccerEnv(scenario=scenario, seed=4, **SHORT)
    runs = [play(env, run=0), play(env, run=1)]
    for name, (mx, my, n) in errors(runs, env.trackers).items():
        t = summary["trackers"][name]
        assert t["cycles"] == n
        assert t["mae_x_m"] == mx, name
        assert t["mae_y_m"] == my, name


def test_a_copied_soccer_episode_goes_on_as_the_original():
    env = k3.SoccerEnv(scenario="standing", seed=5, **SHORT)
    env.reset()
    for _ in range(400):
        env.step()
    e = env.episode
    twin, deep = e.copy(), copy.deepcopy(e)
    rest = []
    while not e.done:
        rest.append(e.step())
    for other in (twin, deep):
        assert [other.step() for _ in rest] == rest
        assert other.done


def test_soccer_env_refuses_bad_arguments():
    with pytest.raises(ValueError):
        k3.SoccerEnv(scenario="volleyball")
    with pytest.raises(ValueError):
        k3.SoccerEnv(control="psychic")
    with pytest.raises(ValueError):
        k3.SoccerEnv(no_such__key=1)
    env = k3.SoccerEnv()
    with pytest.raises(ValueError):
        env.step()  # before reset
    with pytest.raises(ValueError):
        env.reset(run=-1)
