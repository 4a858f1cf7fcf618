"""The ball trackers (naive, ekf, ...) from Python.

A tracker lives in the agent's torso frame: predict(odometry) every 20 ms
cycle with the torso's motion (dx_m, dy_m, dtheta_rad) in the previous torso
frame, then update(measurement) with a camera's ball position (x_m, y_m) in
the current torso frame when there is one, exactly as the agent's world
model drives it.
"""
import io

import numpy as np

try:
    from . import _keepaway3d as _core
except ImportError:
    import _keepaway3d as _core

Tracker = _core.Tracker


_SECTIONS = {"ekf": "ekf", "rolling-kf": "rolling"}


def _sets(name, params):
    """make_tracker's keyword parameters as configuration overrides: a
    parameter of the tracker's own section (ekf: ekf.<p>), or any tracking
    parameter with "__" for "." (divergence__max_speed_mps: divergence.max_speed_mps)."""
    out = []
    for key, value in params.items():
        key = key.replace("__", ".")
        section = _SECTIONS.get(name)
        full = key if "." in key or section is None else f"{section}.{key}"
        out.append(f"{full}={value}")
    return out


def make_tracker(name, **params):
    """A fresh tracker; `params` override its parameters (see `keepaway3d params`).
    An unknown tracker or parameter raises ValueError."""
    known = _core.tracker_names()
    if name not in known:
        raise ValueError(f"unknown tracker '{name}': one of {', '.join(known)}")
    return _core.Tracker(name, _sets(name, params))


def read_track_log(path_or_text):
    """A `track --log` CSV as a dict of numpy columns (empty fields are NaN)."""
    text = path_or_text
    if "\n" not in path_or_text:
        with open(path_or_text) as f:
            text = f.read()
    header = text.split("\n", 1)[0].split(",")
    data = np.genfromtxt(io.StringIO(text), delimiter=",", skip_header=1, dtype=np.float64, filling_values=np.nan)
    data = np.atleast_2d(data)
    return {h: data[:, i] for i, h in enumerate(header)}


def run_tracker(tracker, odometry, measurements, heard=None, self_poses=None):
    """Runs `tracker` over numpy arrays, one row per cycle: odometry (n, 3);
    measurements (n, 2), NaN where the camera saw no ball; heard (n, 5) of a
    teammate's ball (x, y, vx, vy, age_s), NaN where none, with the agent's
    self_poses (n, 3) (also the frame of the returned estimates). Returns the
    estimates (n, 2): the torso frame, or the field frame with self_poses;
    NaN before the first measurement."""
    odometry = np.asarray(odometry, dtype=np.float64)
    measurements = np.asarray(measurements, dtype=np.float64)
    n = len(odometry)
    if odometry.shape != (n, 3) or measurements.shape != (n, 2):
        raise ValueError("run_tracker needs odometry (n, 3) and measurements (n, 2)")
    if heard is not None and self_poses is None:
        raise ValueError("run_tracker: heard balls need the self poses")
    out = np.full((n, 2), np.nan)
    for i in range(n):
        tracker.predict(tuple(odometry[i]))
        if not np.isnan(measurements[i, 0]):
            tracker.update((measurements[i, 0], measurements[i, 1]))
        elif heard is not None and not np.isnan(heard[i, 0]):
            h = heard[i]
            tracker.update_heard((h[0], h[1]), (h[2], h[3]), h[4], tuple(self_poses[i]))
        if self_poses is not None:
            e = tracker.estimate_global(tuple(self_poses[i]))
            if e is not None:
                out[i] = e
        else:
            e = tracker.estimate()
            if e is not None:
                out[i] = e["pos"]
    return out
