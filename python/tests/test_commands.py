import os
import tempfile

import pytest

import keepaway3d as k3


def test_baselines_returns_its_summary_and_matches_the_episodes():
    s = k3.baselines(episodes=3, seed=2, behaviors=["always-hold"], trackers=["ekf"])
    cell = s["table2"]["always-hold"]["ekf"]
    durations = [k3.run_episode("always-hold", episode=i, seed=2)["duration_s"] for i in range(3)]
    assert cell["n"] == 3
    assert cell["mean_s"] == pytest.approx(sum(durations) / 3, abs=1e-9)
    with tempfile.TemporaryDirectory() as d:
        again = k3.baselines(episodes=3, seed=2, behaviors=["always-hold"], trackers=["ekf"], out=d)
        assert os.path.exists(os.path.join(d, "summary.json"))
    assert again["table2"] == s["table2"]


def test_learn_returns_its_summary():
    s = k3.learn(hours=0.01, seeds=1, seed=3, trackers=["ekf"], baseline_episodes=0)
    assert isinstance(s, dict) and s["sim_seconds"] >= 36


def test_commands_refuse_bad_arguments():
    with pytest.raises(ValueError, match="episodes"):
        k3.baselines(episodes=0)
    with pytest.raises(ValueError):
        k3.baselines(episodes=1, behaviors=["no-such-behaviour"])
    with pytest.raises(ValueError):
        k3.track(runs=1, seeds=1, sets=["no.such.key=1"])
