"""The Python step's cost: an always-hold loop over the same episodes, all in
C++ (Episode.hold_to_end), through the raw binding (Episode.act per decision)
and through the AEC environment; prints the decisions per second, the
overhead per decision over C++ and the simulated seconds per wall second.

  PYTHONPATH=python:build/python python3 python/examples/bench_step.py --episodes 200
"""
import argparse
import time

import keepaway3d as k3


def cpp(game, episodes):
    n = 0
    for i in range(episodes):
        e = k3.Episode(game, i)
        e.hold_to_end()
        n += e.outcome()["decisions"]
    return n


def raw(game, episodes):
    n = 0
    for i in range(episodes):
        e = k3.Episode(game, i)
        while not e.done:
            e.observation()
            e.act(0)
        n += e.outcome()["decisions"]
    return n


def aec(game, episodes):
    env = k3.KeepawayAECEnv(seed=game.seed)
    n = 0
    for _ in range(episodes):
        env.reset()
        for agent in env.agent_iter():
            obs, reward, term, trunc, info = env.last()
            env.step(None if term or trunc else 0)
        n += env.episode.outcome()["decisions"]
    return n


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--episodes", type=int, default=200)
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--repeats", type=int, default=3)
    args = ap.parse_args()
    game = k3.Game(seed=args.seed)
    sim_s = sum(k3.run_episode("always-hold", episode=i, seed=args.seed)["duration_s"] for i in range(args.episodes))
    # CPU time of this process (a shared machine's other jobs change the wall time, not this),
    # the best of --repeats rounds, the three ways interleaved
    rows = {}
    for _ in range(args.repeats):
        for name, fn in (("C++", cpp), ("Python Episode.act", raw), ("Python AEC env", aec)):
            t0 = time.process_time()
            n = fn(game, args.episodes)
            t = time.process_time() - t0
            if name not in rows or t < rows[name][0]:
                rows[name] = (t, n)
    base_t, base_n = rows["C++"]
    print(f"{args.episodes} always-hold episodes, {sim_s:.0f} simulated s, {base_n} decisions; "
          f"CPU seconds, best of {args.repeats}")
    for name, (t, n) in rows.items():
        assert n == base_n
        over = (t - base_t) / n * 1e6
        print(f"{name:20s} {t:7.2f} s  {n / t:9.0f} decisions/s  {sim_s / t:8.1f} sim s per s"
              f"  {100 * base_t / t:5.1f} % of C++  overhead {over:6.2f} us/decision")


if __name__ == "__main__":
    main()
