import os
import tempfile

import numpy as np
import pytest

import keepaway3d as k3


@pytest.fixture(scope="module")
def log_text():
    with tempfile.TemporaryDirectory() as d:
        log = os.path.join(d, "track.csv")
        summary = k3.track(runs=2, seeds=1, seed=3, out=d, log=log)
        assert isinstance(summary, dict) and summary
        with open(log) as f:
            return f.read()


def test_the_tracker_bindings_equal_the_cpp_trackers_on_a_log(log_text):
    """The log's est_* columns are the live C++ trackers' estimates; the same
    inputs (the log prints every number exactly) through the bindings give them bit for bit."""
    cols = k3.read_track_log(log_text)
    runs = np.unique(cols["run"])
    assert len(runs) == 2
    for run in runs:
        m = cols["run"] == run
        odo = np.stack([cols["odo_dx"][m], cols["odo_dy"][m], cols["odo_dtheta"][m]], axis=1)
        seen = cols["seen"][m] != 0
        meas = np.where(seen[:, None], np.stack([cols["meas_x"][m], cols["meas_y"][m]], axis=1), np.nan)
        heard_rows = (cols["heard"][m] != 0) & ~seen
        heard = np.where(heard_rows[:, None], np.stack([cols[c][m] for c in
                                                        ("heard_x", "heard_y", "heard_vx", "heard_vy", "heard_age_s")],
                                                       axis=1), np.nan)
        poses = np.stack([cols["self_x"][m], cols["self_y"][m], cols["self_theta"][m]], axis=1)
        for name in ("naive", "ekf"):
            est = k3.run_tracker(k3.make_tracker(name), odo, meas, heard, poses)
            live = np.stack([cols[f"est_{name}_x"][m], cols[f"est_{name}_y"][m]], axis=1)
            assert np.count_nonzero(~np.isnan(live[:, 0])) > 100
            np.testing.assert_array_equal(est, live)
        # a tracker with other parameters is another tracker
        other = k3.run_tracker(k3.make_tracker("ekf", measurement_noise=0.01), odo, meas, heard, poses)
        assert not np.array_equal(other, np.stack([cols["est_ekf_x"][m], cols["est_ekf_y"][m]], axis=1), equal_nan=True)


def test_tracker_api_and_parameters():
    t = k3.make_tracker("ekf")
    assert t.name == "ekf"
    assert t.estimate() is None
    t.predict((0.0, 0.0, 0.0))
    t.update((1.0, 0.5))
    e = t.estimate()
    assert e["pos"] == pytest.approx((1.0, 0.5), abs=0.2)
    for _ in range(10):
        t.predict((0.01, 0.0, 0.0))
    assert t.estimate()["pos"][0] < 1.0  # walking forward brings the ball nearer in the torso frame
    assert k3.make_tracker("ekf", divergence__max_speed_mps=50).name == "ekf"
    with pytest.raises(ValueError, match="unknown tracker"):
        k3.make_tracker("kalman-of-the-future")
    with pytest.raises(ValueError):
        k3.make_tracker("ekf", no_such_parameter=1)
