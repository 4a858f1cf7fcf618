#!/usr/bin/env python3
"""Searches the back get-up's tip feedback (getup.tip_*, TipFeedback in src/motion/keyframe.h) on the
real server with CMA-ES (numpy only; the CMA class and the probe's height term of getup-cma.py).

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
import argparse, importlib.util, json, os, shutil, subprocess, sys, tempfile, time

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
NAMES = [p[0] for p in PARAMS]
DEFAULT = np.array([p[1] for p in PARAMS])
STEP = np.array([p[2] for p in PARAMS])
LOW = np.array([p[3] for p in PARAMS])
HIGH = np.array([p[4] for p in PARAMS])


def params_of(x):
    raw = DEFAULT + x * STEP
    clipped = np.clip(raw, LOW, HIGH)
    return {n: round(float(c), 4) for n, c in zip(NAMES, clipped)}, float(np.sum(((raw - clipped) / STEP) ** 2))


def run_probe(v, seed, falls, args):
    d = tempfile.mkdtemp(prefix='cand', dir=args.out)
    try:
        sets = ' '.join([f'--set getup.{k}={val}' for k, val in v.items()] + [f'--set {kv}' for kv in args.fixed])
        script = f'''set -u; cd "{ROOT}"
          read pid ap mp < <(scripts/rcssserver3d.sh start --sync --home "{d}/home")
          trap 'scripts/rcssserver3d.sh stop $pid >/dev/null 2>&1' EXIT
          timeout {int(60 + 15 * falls)} "{args.binary}" simspark getup --sync --port $ap --monitor-port $mp --from back \\
            --trials {falls} --push-jitter 5 --seed {seed} {sets} --trace --out "{d}/out" 2>"{d}/trace.txt" >/dev/null || true'''
        subprocess.run(['bash', '-c', script], check=False, capture_output=True)
        try:
            with open(os.path.join(d, 'out', 'summary.json')) as f:
                s = json.load(f)
            within, stood, n = round(s['within_4s_rate'] * s['falls']), s['stood'], s['falls']
        except (OSError, ValueError, KeyError):
            within = stood = n = 0
        terms = cma.height_terms(os.path.join(d, 'trace.txt'), falls) if os.path.exists(os.path.join(d, 'trace.txt')) else []
        return within, stood, n, terms
    finally:
        shutil.rmtree(d, ignore_errors=True)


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
    log = open(os.path.join(args.out, 'log.jsonl'), 'a')
    start, per_gen, history = time.time(), None, []
    for g in range(args.generations):
        if per_gen and (time.time() - start + per_gen) / 60 > args.max_minutes:
            break
        t0, seed = time.time(), args.seed_base + g
        xs = es.ask()
        cands = list(enumerate(xs)) + ([('mean', es.mean.copy())] if args.eval_mean else [])
        fits = []
        for k, x in cands:
            v, outside = params_of(x)
            tc = time.time()
            within, stood, n, terms = run_probe(v, seed, args.falls, args)
            height = sum(terms) / args.falls if terms else 0.0
            fit = within / args.falls + 0.2 * height - 0.02 * outside
            rec = {'gen': g, 'k': k, 'seed': seed, 'sigma': round(es.sigma, 4), 'params': v, 'x': [round(float(a), 3) for a in x],
                   'falls': n, 'stood': stood, 'within4s': within, 'height': round(height, 4), 'outside': round(outside, 3),
                   'fitness': round(fit, 4), 'wall_s': round(time.time() - tc, 1)}
            print(json.dumps(rec), file=log, flush=True)
            print(f'gen {g} {k} seed {seed}: within 4 s {within}/{n}, stood {stood}, height {height:.3f}, fitness {fit:.3f}', flush=True)
            if k != 'mean':
                fits.append(fit)
        es.tell(xs, fits)
        history.append({'gen': g, 'seed': seed, 'best': max(fits), 'median': float(np.median(fits))})
        with open(os.path.join(args.out, 'state.json'), 'w') as f:
            json.dump({'gen': es.gen, 'sigma': es.sigma, 'mean_x': es.mean.tolist(), 'mean_params': params_of(es.mean)[0],
                       'history': history, 'C_diag': np.diag(es.C).tolist()}, f, indent=1)
        per_gen = time.time() - t0
    with open(os.path.join(args.out, 'mean_params.json'), 'w') as f:
        json.dump(params_of(es.mean)[0], f, indent=1)
    return 0


if __name__ == '__main__':
    sys.exit(main())
