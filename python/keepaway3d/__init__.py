"""keepaway3d for Python: the paper's keepaway task as environments, the
ball trackers, and the experiments as functions.

- ``KeepawayAECEnv``: one agent per keeper in PettingZoo's AEC shape.
- ``KeepawayEnv``: one policy for every keeper in Gymnasium's shape.
- ``SoccerEnv``: Table I's soccer (or standing) scenario, one cycle per step: the percepts and every tracker's estimate.
- ``make_tracker(name, **params)``: a ball tracker driven by odometry and measurements.
- ``track``, ``baselines``, ``learn``: the commands, returning their summary.json as a dict.
"""
try:  # installed by pip: the extension sits inside the package
    from . import _keepaway3d as _core
except ImportError:  # a build tree: the extension is on sys.path (PYTHONPATH=build/python)
    import _keepaway3d as _core

from .spaces import Box, Discrete
from .envs import KeepawayAECEnv, KeepawayEnv, SoccerEnv
from .trackers import Tracker, make_tracker, run_tracker, read_track_log
from .commands import baselines, learn, track

Game = _core.Game
Episode = _core.Episode
SoccerGame = _core.SoccerGame
SoccerEpisode = _core.SoccerEpisode
run_episode = _core.run_episode
tracker_names = _core.tracker_names

__all__ = [
    "Box", "Discrete", "KeepawayAECEnv", "KeepawayEnv", "SoccerEnv", "SoccerGame", "SoccerEpisode", "Tracker",
    "make_tracker", "run_tracker", "read_track_log", "baselines", "learn", "track", "Game", "Episode", "run_episode", "tracker_names",
]
