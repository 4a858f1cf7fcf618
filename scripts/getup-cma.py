#!/usr/bin/env python3
"""Searches the back get-up's squat and sit-up catch on the real server with CMA-ES (numpy only).

  scripts/getup-cma.py --out DIR [--stage late|early] [--falls 10] [--popsize 7] [--generations 30]
      [--max-minutes 60] [--sigma0 0.8] [--trial-timeout 10] [--seed 1] [--seed-base 1000] [--eval-mean]
      [--binary build/src/apps/keepaway3d]
  scripts/getup-cma.py --print-motion [--params FILE]     the motion of the defaults (or of a
                                                          params.json) in the --motion format

Needs numpy (Debian's python3-numpy: run it with that python3 if another one comes first on PATH).

The motion is the built-in GetUpBackMotion (src/motion/getup.cc) written as JSON key frames for
`keepaway3d simspark getup --motion`: 0 the jackknife (its sit-up branch to frame 5 when the
torso's estimated pitch passes -10 deg), 1 the legs thrown down, 2 the snap, 3 the squat, 4 the
stand (ends), and the catch's path 5 its snap, 6 its squat, 7 its stand. With every parameter at
its default the JSON is the built-in's frame for frame as it was before this search (its start);
`--print-motion --params data/getup/back_cma_best.json` gives the candidate the built-in now has
(rounded there to the degree and 0.01 s, docs/motion.md). The searched numbers (PARAMS below, 16):
the catch's snap (shoulder pitch, hip pitch, knee, ankle pitch, move and hold time), the catch's
squat (shoulder pitch, hip pitch, ankle pitch, move time), the main path's squat (hip pitch,
ankle pitch, move time), the rise's move time (both paths), and the ankle balance's gains
(getup.balance_kp, getup.balance_hip_kp). The jackknife, the legs thrown down and the main snap
stay as they are (ours: they are what makes the main path stand 85 % within 4 s). `--stage early`
searches those instead (EARLY below, 18 numbers, from the built-in's values), with the later
frames and the balance as the built-in now has them (BUILT_IN).

Each candidate is --falls back falls on one fresh sync rcssserver3d (`simspark getup --from back
--trials F --push-jitter 5 --seed S --trace`); S is --seed-base plus the generation, so every
candidate of a generation meets the same pushes and each generation other ones (ours: a common
seed within a generation makes the ranking a paired comparison, a new one each generation keeps the
search from fitting one set of falls). Fitness (higher is better): the share of the falls stood
within 4 s (the probe's summary.json) plus 0.2 times the mean over the falls of getup-search.py's
torso-height term (2 min z + mean z in the window from 0.2 s before the first attempt's end to
0.5 s after, plus 0.3 max z during it; about 1.0 for a stand, 0.35 for a fall), a tie-breaker
(the weight 0.2 is ours).

CMA-ES (Hansen's tutorial, 2016: weighted recombination of the best half, cumulative step-size
adaptation, rank-one and rank-mu covariance updates, the tutorial's default constants) in
normalised coordinates: parameter i is default_i + x_i * step_i (step_i from PARAMS, ours), the
search starts at x = 0 with sigma --sigma0 (0.8, ours). A sample outside a parameter's bounds is
clipped for the motion and its fitness lowered by 0.02 times its squared distance to the box
(normalised units; ours). With --eval-mean, each generation also runs the distribution's mean on
the same falls (not used by the update; a reference). The search stops after --generations or
when the next generation would pass --max-minutes. DIR gets log.jsonl (one line per candidate:
generation, index, seed, parameters, falls, stood, within 4 s, fitness, wall time), state.json
(the mean, sigma and the best-ranked means after each generation) and mean_motion.json /
mean_params.json, the final mean's motion and parameters. All choices here are ours."""
import argparse, json, math, os, shutil, subprocess, sys, tempfile, time

import numpy as np

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))

# name, default (the built-in's before this search: the start), step (normalised unit), low, high
PARAMS = [
    ('catch_snap_sp', -20.0, 10.0, -90.0, 60.0),    # deg, shoulder pitch in the catch's snap
    ('catch_snap_hp', 99.0, 6.0, 60.0, 100.0),      # deg, hip pitch
    ('catch_snap_kn', -122.0, 6.0, -130.0, -80.0),  # deg, knee
    ('catch_snap_ap', 57.0, 8.0, 20.0, 75.0),       # deg, ankle pitch
    ('catch_snap_move', 0.12, 0.04, 0.04, 0.4),     # s
    ('catch_snap_hold', 0.24, 0.06, 0.0, 0.6),      # s
    ('catch_squat_sp', -79.0, 12.0, -110.0, 60.0),  # deg
    ('catch_squat_hp', 68.0, 6.0, 40.0, 100.0),     # deg
    ('catch_squat_ap', 73.0, 5.0, 40.0, 75.0),      # deg
    ('catch_squat_move', 0.45, 0.08, 0.1, 1.0),     # s
    ('squat_hp', 68.0, 4.0, 40.0, 100.0),           # deg, the main path's squat
    ('squat_ap', 73.0, 4.0, 40.0, 75.0),            # deg
    ('squat_move', 0.45, 0.06, 0.1, 1.0),           # s
    ('stand_move', 0.65, 0.08, 0.3, 1.2),           # s, the rise (both paths)
    ('balance_kp', 0.5, 0.12, 0.0, 1.5),            # deg/deg
    ('balance_hip_kp', 0.0, 0.3, -1.0, 2.0),        # deg/deg
]
def box(params):
    """The normalised coordinates of a PARAMS-like list (name, start, step, low, high): a function
    x -> (a name -> value dict of the clipped parameters, squared distance outside the box)."""
    names = [q[0] for q in params]
    start, step = np.array([q[1] for q in params]), np.array([q[2] for q in params])
    low, high = np.array([q[3] for q in params]), np.array([q[4] for q in params])

    def params_of(x):
        raw = start + x * step
        clipped = np.clip(raw, low, high)
        return {n: round(float(c), 4) for n, c in zip(names, clipped)}, float(np.sum(((raw - clipped) / step) ** 2))
    return params_of


NAMES = [p[0] for p in PARAMS]
# --stage early: the frames the first search kept, from the built-in's values (rounded, as
# src/motion/getup.cc has them); the squats, the catch and the rise stay at the built-in's
EARLY = [
    ('jack_sp', 60.0, 10.0, -30.0, 119.0),     # deg, the jackknife's shoulder pitch (arms above the head)
    ('jack_hyp', -39.0, 8.0, -90.0, 0.0),      # deg, its hip yaw-pitch (the thighs turned out)
    ('jack_hp', 100.0, 5.0, 60.0, 100.0),      # deg, its hip pitch (the raised legs)
    ('jack_ap', 30.0, 8.0, -45.0, 52.0),       # deg, its ankle pitch
    ('jack_move', 0.52, 0.06, 0.2, 0.9),       # s
    ('jack_hold', 0.28, 0.06, 0.0, 0.6),       # s
    ('down_sp', -82.0, 10.0, -119.0, 0.0),     # deg, the legs thrown down: shoulder pitch
    ('down_hyp', -15.0, 8.0, -90.0, 0.0),      # deg
    ('down_ap', 4.0, 8.0, -45.0, 52.0),        # deg
    ('down_move', 0.12, 0.03, 0.04, 0.3),      # s
    ('down_hold', 0.16, 0.04, 0.0, 0.4),       # s
    ('snap_sp', -60.0, 10.0, -119.0, 30.0),    # deg, the main snap: shoulder pitch
    ('snap_hyp', -87.0, 5.0, -90.0, -40.0),    # deg
    ('snap_hp', 99.0, 4.0, 60.0, 100.0),       # deg
    ('snap_kn', -122.0, 4.0, -130.0, -90.0),   # deg
    ('snap_ap', 57.0, 6.0, 20.0, 75.0),        # deg
    ('snap_move', 0.12, 0.03, 0.04, 0.3),      # s
    ('snap_hold', 0.24, 0.05, 0.0, 0.5),       # s
]
# the built-in's later frames and gains (src/motion/getup.cc, docs/parameters.md), for --stage early
BUILT_IN = {'catch_snap_sp': -36.0, 'catch_snap_hp': 97.0, 'catch_snap_kn': -119.0, 'catch_snap_ap': 32.0,
            'catch_snap_move': 0.17, 'catch_snap_hold': 0.40, 'catch_squat_sp': -72.0, 'catch_squat_hp': 60.0,
            'catch_squat_ap': 75.0, 'catch_squat_move': 0.46, 'squat_hp': 64.0, 'squat_ap': 72.0, 'squat_move': 0.42,
            'stand_move': 0.67, 'balance_kp': 0.66, 'balance_hip_kp': 0.57, 'squat_sp': -79.0}
EARLY_START = {q[0]: q[1] for q in EARLY}
DEFAULT = np.array([p[1] for p in PARAMS])
params_of = box(PARAMS)


def pose(sp, sr, legs):
    return {'arms': {'shoulder_pitch': sp, 'shoulder_roll': sr}, 'legs': legs}


def motion(v):
    """The back get-up of parameters v (a name -> value dict), as GetUpBackMotion builds it."""
    e = dict(EARLY_START, **{k: x for k, x in v.items() if k in EARLY_START})
    snap_legs = {'hip_yaw_pitch': e['snap_hyp'], 'hip_pitch': e['snap_hp'], 'knee': e['snap_kn'], 'ankle_pitch': e['snap_ap']}
    catch_legs = {'hip_yaw_pitch': -87, 'hip_pitch': v['catch_snap_hp'], 'knee': v['catch_snap_kn'], 'ankle_pitch': v['catch_snap_ap']}
    stand = {'pose': pose(-90, 8, {'hip_pitch': 20, 'knee': -40, 'ankle_pitch': 20}), 'move_s': v['stand_move'], 'hold_s': 0.3, 'balance': True}
    frames = [
        {'pose': pose(e['jack_sp'], 4, {'hip_yaw_pitch': e['jack_hyp'], 'hip_pitch': e['jack_hp'], 'ankle_pitch': e['jack_ap']}),
         'move_s': e['jack_move'], 'hold_s': e['jack_hold'], 'branch_to': 5, 'branch_pitch_above_deg': -10},
        {'pose': pose(e['down_sp'], 1, {'hip_yaw_pitch': e['down_hyp'], 'ankle_pitch': e['down_ap']}), 'move_s': e['down_move'],
         'hold_s': e['down_hold']},
        {'pose': pose(e['snap_sp'], 2, snap_legs), 'move_s': e['snap_move'], 'hold_s': e['snap_hold']},
        {'pose': pose(v.get('squat_sp', -79), 7, {'hip_pitch': v['squat_hp'], 'knee': -130, 'ankle_pitch': v['squat_ap']}), 'move_s': v['squat_move'],
         'hold_s': 0.02, 'balance': True},
        dict(stand, ends=True),
        {'pose': pose(v['catch_snap_sp'], 2, catch_legs), 'move_s': v['catch_snap_move'], 'hold_s': v['catch_snap_hold']},
        {'pose': pose(v['catch_squat_sp'], 7, {'hip_pitch': v['catch_squat_hp'], 'knee': -130, 'ankle_pitch': v['catch_squat_ap']}),
         'move_s': v['catch_squat_move'], 'hold_s': 0.02, 'balance': True},
        dict(stand),
    ]
    return {'name': 'getup_back_cma', 'frames': frames,
            'balance': {'kp': v['balance_kp'], 'kd_s': 0.0, 'max_deg': 25.0, 'hip_kp': v['balance_hip_kp']}}


def height_terms(trace_path, falls):
    """getup-search.py's per-fall torso-height term of each first get-up after a push."""
    rows = []
    with open(trace_path) as f:
        for line in f:
            w = line.split()
            if line.startswith('t ') and len(w) >= 17:
                rows.append((float(w[1]), int(w[3]), float(w[5]), int(w[16])))
    fits, prev_phase = [], 0
    for i, (t, phase, z, busy) in enumerate(rows):
        if phase == 2 and prev_phase != 2:
            j = i
            while j < len(rows) and rows[j][1] == 2 and rows[j][3] == 0:
                j += 1
            k = j
            while k < len(rows) and rows[k][3] == 1:
                k += 1
            if k - j > 20:
                end = rows[min(k, len(rows) - 1)][0]
                zs = [q[2] for q in rows if end - 0.2 <= q[0] <= end + 0.5] or [0.0]
                fits.append(2 * min(zs) + sum(zs) / len(zs) + 0.3 * max(q[2] for q in rows[j:k]))
        prev_phase = phase
    return fits[:falls]


def run_probe(motion_json, seed, falls, args, keep_trace=None, sets=()):
    """One fresh sync server, `falls` jittered back falls of the motion `motion_json` (None: the
    built-in back get-up), each `--set key=value` of `sets` given; (within 4 s, stood, falls, height
    terms)."""
    d = tempfile.mkdtemp(prefix='cand', dir=args.out)
    try:
        extra = ' '.join(f'--set {kv}' for kv in sets)
        if motion_json is not None:
            mfile = os.path.join(d, 'm.json')
            with open(mfile, 'w') as f:
                json.dump(motion_json, f)
            extra += f' --motion "{mfile}"'
        script = f'''set -u; cd "{ROOT}"
          read pid ap mp < <(scripts/rcssserver3d.sh start --sync --home "{d}/home")
          trap 'scripts/rcssserver3d.sh stop $pid >/dev/null 2>&1' EXIT
          timeout {int(60 + 15 * falls)} "{args.binary}" simspark getup --sync --port $ap --monitor-port $mp --from back \\
            --trials {falls} --push-jitter 5 --seed {seed} --trial-timeout {args.trial_timeout} {extra} --trace --out "{d}/out" 2>"{d}/trace.txt" >/dev/null || true'''
        subprocess.run(['bash', '-c', script], check=False, capture_output=True)
        try:
            with open(os.path.join(d, 'out', 'summary.json')) as f:
                s = json.load(f)
            within, stood, n = round(s['within_4s_rate'] * s['falls']), s['stood'], s['falls']
        except (OSError, ValueError, KeyError):
            within = stood = n = 0
        terms = height_terms(os.path.join(d, 'trace.txt'), falls) if os.path.exists(os.path.join(d, 'trace.txt')) else []
        if keep_trace:
            shutil.copy(os.path.join(d, 'trace.txt'), keep_trace)
        return within, stood, n, terms
    finally:
        shutil.rmtree(d, ignore_errors=True)


class CMA:
    """CMA-ES with the default constants of Hansen's tutorial (arXiv:1604.00772, table 1)."""

    def __init__(self, n, sigma0, popsize, rng):
        self.n, self.sigma, self.lam, self.rng = n, sigma0, popsize, rng
        self.mu = popsize // 2
        w = np.log(self.mu + 0.5) - np.log(np.arange(1, self.mu + 1))
        self.w = w / w.sum()
        self.mueff = 1 / np.sum(self.w ** 2)
        self.cc = (4 + self.mueff / n) / (n + 4 + 2 * self.mueff / n)
        self.cs = (self.mueff + 2) / (n + self.mueff + 5)
        self.c1 = 2 / ((n + 1.3) ** 2 + self.mueff)
        self.cmu = min(1 - self.c1, 2 * (self.mueff - 2 + 1 / self.mueff) / ((n + 2) ** 2 + self.mueff))
        self.damps = 1 + 2 * max(0, math.sqrt((self.mueff - 1) / (n + 1)) - 1) + self.cs
        self.chin = math.sqrt(n) * (1 - 1 / (4 * n) + 1 / (21 * n * n))
        self.mean = np.zeros(n)
        self.C = np.eye(n)
        self.pc = np.zeros(n)
        self.ps = np.zeros(n)
        self.gen = 0

    def ask(self):
        vals, B = np.linalg.eigh(self.C)
        D = np.sqrt(np.maximum(vals, 1e-20))
        self.B, self.D = B, D
        z = self.rng.standard_normal((self.lam, self.n))
        y = z @ np.diag(D) @ B.T
        return self.mean + self.sigma * y

    def tell(self, xs, fits):
        """xs: the samples; fits: their fitness (higher is better)."""
        order = np.argsort(-np.asarray(fits))
        y = (np.asarray(xs)[order[:self.mu]] - self.mean) / self.sigma
        yw = self.w @ y
        old = self.mean
        self.mean = old + self.sigma * yw
        inv_sqrt = self.B @ np.diag(1 / self.D) @ self.B.T
        self.ps = (1 - self.cs) * self.ps + math.sqrt(self.cs * (2 - self.cs) * self.mueff) * (inv_sqrt @ yw)
        self.gen += 1
        hsig = np.linalg.norm(self.ps) / math.sqrt(1 - (1 - self.cs) ** (2 * self.gen)) / self.chin < 1.4 + 2 / (self.n + 1)
        self.pc = (1 - self.cc) * self.pc + hsig * math.sqrt(self.cc * (2 - self.cc) * self.mueff) * yw
        rank_mu = (y.T * self.w) @ y
        self.C = ((1 - self.c1 - self.cmu) * self.C + self.c1 * (np.outer(self.pc, self.pc) + (1 - hsig) * self.cc * (2 - self.cc) * self.C)
                  + self.cmu * rank_mu)
        self.C = (self.C + self.C.T) / 2
        self.sigma *= math.exp((self.cs / self.damps) * (np.linalg.norm(self.ps) / self.chin - 1))


def search(es, params_of, probe, args):
    """The CMA-ES loop: each generation's candidates (and with --eval-mean the mean) probed on the
    same falls (push seed --seed-base plus the generation), their fitness told to `es`; one line a
    candidate in log.jsonl, the state after each generation in state.json; it stops after
    --generations or when the next generation would pass --max-minutes. `probe(v, seed)` gives
    (within 4 s, stood, falls, height terms) for the parameters v."""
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
            within, stood, n, terms = probe(v, seed)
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
    log.close()


def main():
    ap = argparse.ArgumentParser(description=__doc__.split('\n')[0])
    ap.add_argument('--out')
    ap.add_argument('--falls', type=int, default=10)
    ap.add_argument('--popsize', type=int, default=7)
    ap.add_argument('--generations', type=int, default=30)
    ap.add_argument('--max-minutes', type=float, default=60)
    ap.add_argument('--sigma0', type=float, default=0.8)
    ap.add_argument('--trial-timeout', type=float, default=10, help='s, simspark getup --trial-timeout (a failed trial ends this long after its fall)')
    ap.add_argument('--seed', type=int, default=1, help="the search's own random numbers")
    ap.add_argument('--seed-base', type=int, default=1000, help="the probe's push seed is this plus the generation")
    ap.add_argument('--eval-mean', action='store_true', help="also run the distribution's mean each generation")
    ap.add_argument('--binary', default=os.path.join(ROOT, 'build/src/apps/keepaway3d'))
    ap.add_argument('--print-motion', action='store_true')
    ap.add_argument('--stage', choices=['late', 'early'], default='late',
                    help="late: the squats, the catch, the rise and the balance (PARAMS); early: the jackknife, the legs thrown down "
                         "and the main snap (EARLY), the rest as the built-in now has it")
    ap.add_argument('--params', help='a params.json (name -> value) for --print-motion; missing names keep their defaults')
    args = ap.parse_args()
    global PARAMS, DEFAULT, NAMES, params_of
    base = {}
    if args.stage == 'early':
        PARAMS, base = EARLY, dict(BUILT_IN)
        DEFAULT, NAMES, params_of = np.array([q[1] for q in PARAMS]), [q[0] for q in PARAMS], box(PARAMS)
    if args.print_motion:
        v = dict(base, **dict(zip(NAMES, DEFAULT.tolist())))
        if args.params:
            with open(args.params) as f:
                v.update(json.load(f))
        json.dump(motion(v), sys.stdout, indent=1)
        print()
        return 0
    if not args.out:
        ap.error('--out is needed')
    args.out = os.path.abspath(args.out)
    os.makedirs(args.out, exist_ok=True)
    es = CMA(len(PARAMS), args.sigma0, args.popsize, np.random.default_rng(args.seed))
    search(es, params_of, lambda v, seed: run_probe(motion(dict(base, **v)), seed, args.falls, args), args)
    v = dict(base, **params_of(es.mean)[0])
    with open(os.path.join(args.out, 'mean_params.json'), 'w') as f:
        json.dump(v, f, indent=1)
    with open(os.path.join(args.out, 'mean_motion.json'), 'w') as f:
        json.dump(motion(v), f, indent=1)
    return 0


if __name__ == '__main__':
    sys.exit(main())
