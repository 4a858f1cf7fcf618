"""Learns keepaway in pure Python through the AEC environment: one linear
SMDP Sarsa(0) learner per keeper (the paper: each keeper learns on its own),
epsilon-greedy, on the keeper's own 15 state variables with a radial-basis
expansion of each variable. Prints and writes (--csv) the learning curve: the
moving average of episode length against simulated hours, beside the random
and always-hold levels of the same episodes.

  PYTHONPATH=python:build/python python3 python/examples/learn_keepaway.py --hours 3
"""
import argparse
import csv
import sys

import numpy as np

import keepaway3d as k3


class LinearSarsa:
    """Q(s, a) = w_a . phi(s); SMDP Sarsa(0) with no discount (the reward is time kept)."""

    def __init__(self, n_vars, n_actions, rng, alpha=0.05, epsilon=0.05, centres=5, width_m=2.0):
        self.c = np.linspace(0.0, 8.0, centres)  # metres; the angles (radians, 0..pi) fall in the low centres
        self.width = width_m
        self.n_features = 1 + n_vars * centres
        self.w = np.zeros((n_actions, self.n_features))
        self.alpha = alpha / (1 + n_vars)  # step size per active feature mass
        self.epsilon = epsilon
        self.rng = rng
        self.prev = None  # (phi, action) of the keeper's last decision

    def features(self, obs):
        x = np.asarray(obs, np.float64)[:, None]
        rbf = np.exp(-((x - self.c[None, :]) / self.width) ** 2).ravel()
        return np.concatenate(([1.0], rbf))

    def act(self, phi, greedy=False):
        if not greedy and self.rng.random() < self.epsilon:
            return int(self.rng.integers(self.w.shape[0]))
        q = self.w @ phi
        return int(self.rng.choice(np.flatnonzero(q == q.max())))

    def step(self, reward, obs, learn=True, greedy=False):
        phi = self.features(obs)
        a = self.act(phi, greedy)
        if learn and self.prev is not None:
            p_phi, p_a = self.prev
            delta = reward + self.w[a] @ phi - self.w[p_a] @ p_phi
            self.w[p_a] += self.alpha * delta * p_phi
        self.prev = (phi, a)
        return a

    def end(self, reward, learn=True):
        if learn and self.prev is not None:
            p_phi, p_a = self.prev
            self.w[p_a] += self.alpha * (reward - self.w[p_a] @ p_phi) * p_phi
        self.prev = None


def play(env, choose, end=None):
    """One episode; `choose(agent, reward, obs)` gives the actions, `end(agent, reward)` the terminal rewards."""
    env.reset()
    for agent in env.agent_iter():
        obs, reward, term, trunc, _ = env.last()
        if term or trunc:
            if end:
                end(agent, reward)
            env.step(None)
        else:
            env.step(choose(agent, reward, obs))
    return env.episode.outcome()


def level(seed, episodes, behavior):
    env = k3.KeepawayAECEnv(seed=seed)
    rng = np.random.default_rng(seed)
    pick = (lambda a, r, o: int(rng.integers(3))) if behavior == "random" else (lambda a, r, o: 0)
    return float(np.mean([play(env, pick)["duration_s"] for _ in range(episodes)]))


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--hours", type=float, default=3.0, help="simulated hours of training")
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--window", type=int, default=200, help="moving-average window, episodes")
    ap.add_argument("--levels", type=int, default=300, help="episodes for the random and always-hold levels")
    ap.add_argument("--csv", default="", help="write the curve here (hours, moving average s)")
    args = ap.parse_args(argv)

    env = k3.KeepawayAECEnv(seed=args.seed)
    rng = np.random.default_rng(args.seed)
    learners = {a: LinearSarsa(env.game.num_state_vars, env.game.num_actions, rng) for a in env.possible_agents}
    sim_s, lengths, curve = 0.0, [], []
    while sim_s < args.hours * 3600:
        o = play(env, lambda a, r, obs: learners[a].step(r, obs), lambda a, r: learners[a].end(r))
        sim_s += o["duration_s"]
        lengths.append(o["duration_s"])
        if len(lengths) % 50 == 0:
            curve.append((sim_s / 3600, float(np.mean(lengths[-args.window:]))))
            print(f"{curve[-1][0]:6.2f} h  {len(lengths):6d} episodes  moving average {curve[-1][1]:6.2f} s",
                  flush=True)
    random_s = level(10_000 + args.seed, args.levels, "random")
    hold_s = level(10_000 + args.seed, args.levels, "always-hold")
    final = float(np.mean(lengths[-args.window:]))
    print(f"learned {final:.2f} s  random {random_s:.2f} s  always-hold {hold_s:.2f} s")
    if args.csv:
        with open(args.csv, "w", newline="") as f:
            w = csv.writer(f)
            w.writerow(["hours", "moving_average_s", "random_s", "always_hold_s"])
            for h, m in curve:
                w.writerow([f"{h:.4f}", f"{m:.4f}", f"{random_s:.4f}", f"{hold_s:.4f}"])
    return 0 if final > random_s else 1


if __name__ == "__main__":
    sys.exit(main())
