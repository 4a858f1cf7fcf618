#!/usr/bin/env python3
"""Searches the back get-up's tip feedback (getup.tip_*, TipFeedback in src/motion/keyframe.h) on the
real server with CMA-ES (numpy only; getup-cma.py's CMA class, its parameter box, its probe and its
search loop).

  scripts/getup-tip-cma.py --out DIR [--falls 30] [--popsize 8] [--generations 12] [--max-minutes 30]
      [--seed 1] [--seed-base 4000] [--eval-mean] [--binary build/src/apps/keepaway3d]

The motion is the built-in back get-up; each candidate sets the searched numbers (PARAMS below,
7: the feedback's lead, its two thresholds and the hips' and the rise clock's gains on either
side) with `--set getup.<name>=<value>` on `keepaway3d simspark getup --from back --trials F
--push-jitter 5 --seed S --trace`, one fresh sync rcssserver3d a candidate; S is --seed-base plus
the generation (the same falls within a generation, new ones each; as getup-cma.py), and every
candidate also gets the --fixed settings (by default getup.tip_squat=true: the feedback in the
squats as well as the rise). The search starts at x = 0: the feedback off (every gain 0), the
lead 0.1 s, the thresholds -5 and 55 deg.
Fitness, the bounds' penalty, the CMA-ES and the output files (log.jsonl, state.json,
mean_params.json) are getup-cma.py's; all choices here are ours."""
import argparse, importlib.util, json, os, sys

import numpy as np

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
_spec = importlib.util.spec_from_file_location('getup_cma', os.path.join(ROOT, 'scripts', 'getup-cma.py'))
cma = importlib.util.module_from_spec(_spec)
_spec.loader.exec_module(cma)

# name (getup.<name>), start, step (normalised unit), low, high; ours
PARAMS = [
    ('tip_lead_s', 0.1, 0.05, 0.0, 0.3),               # s
    ('tip_back_deg', -5.0, 6.0, -30.0, 25.0),          # deg
    ('tip_back_hip_kp', 0.0, 0.7, -3.0, 3.0),          # deg/deg
    ('tip_back_slow_per_deg', 0.0, 0.03, -0.2, 0.2),   # 1/deg
    ('tip_fwd_deg', 55.0, 8.0, 5.0, 80.0),             # deg
    ('tip_fwd_hip_kp', 0.0, 0.7, -3.0, 3.0),           # deg/deg
    ('tip_fwd_fast_per_deg', 0.0, 0.03, -0.2, 0.2),    # 1/deg
]
params_of = cma.box(PARAMS)


def main():
    ap = argparse.ArgumentParser(description=__doc__.split('\n')[0])
    ap.add_argument('--out', required=True)
    ap.add_argument('--falls', type=int, default=30)
    ap.add_argument('--popsize', type=int, default=8)
    ap.add_argument('--generations', type=int, default=12)
    ap.add_argument('--max-minutes', type=float, default=30)
    ap.add_argument('--sigma0', type=float, default=0.8)
    ap.add_argument('--seed', type=int, default=1)
    ap.add_argument('--seed-base', type=int, default=4000)
    ap.add_argument('--eval-mean', action='store_true')
    ap.add_argument('--fixed', nargs='*', default=['getup.tip_squat=true'], help='key=value settings every candidate gets')
    ap.add_argument('--binary', default=os.path.join(ROOT, 'build/src/apps/keepaway3d'))
    args = ap.parse_args()
    args.out = os.path.abspath(args.out)
    os.makedirs(args.out, exist_ok=True)
    es = cma.CMA(len(PARAMS), args.sigma0, args.popsize, np.random.default_rng(args.seed))
    def probe(v, seed):  # the built-in get-up with the candidate's settings
        return cma.run_probe(None, seed, args.falls, args, sets=[f'getup.{k}={x}' for k, x in v.items()] + args.fixed)
    cma.search(es, params_of, probe, args)
    with open(os.path.join(args.out, 'mean_params.json'), 'w') as f:
        json.dump(params_of(es.mean)[0], f, indent=1)
    return 0


if __name__ == '__main__':
    sys.exit(main())
