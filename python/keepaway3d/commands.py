"""The commands as functions: each returns its summary.json as a dict and,
given `out`, writes the command's outputs there. `sets` are the command
line's --set overrides ("key=value"); bad input raises ValueError."""
try:
    from . import _keepaway3d as _core
except ImportError:
    import _keepaway3d as _core


def baselines(episodes=500, seed=1, threads=1, behaviors=(), trackers=(), sets=(), out=""):
    """`keepaway3d baselines`: Table II."""
    return _core.baselines(episodes, seed, threads, list(behaviors), list(trackers), list(sets), out)


def learn(hours=10.0, seeds=2, seed=1, threads=1, trackers=(), baseline_episodes=100, sets=(), out=""):
    """`keepaway3d learn`: Figure 5."""
    return _core.learn(hours, seeds, seed, threads, list(trackers), baseline_episodes, list(sets), out)


def track(runs=15, seed=1, seeds=5, threads=1, scenario="soccer", sets=(), out="", log=""):
    """`keepaway3d track`: Table I; `log` writes the per-cycle CSV (with `out`)."""
    return _core.track(runs, seed, seeds, threads, scenario, list(sets), out, log)
