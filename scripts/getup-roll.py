#!/usr/bin/env python3
"""The roll from the back onto the front (getup.back_roll_over, RollToFrontMotion) on the real server.

  scripts/getup-roll.py --builtin --out DIR [--seeds 101-115] [--falls 20] [--set KEY=VALUE ...]
      the built-in get-up (--set getup.back_roll_over=true for the roll-over): per seed a fresh sync
      server and --falls jittered back falls; the falls stood and stood within 4 s, per seed and in
      all; each seed's trace kept (DIR/trace_S.txt) and summed up as --analyse does
  scripts/getup-roll.py --analyse TRACE...
      per trace, the attempts that start on the back (first attempts and retries): the roll's side, whether it lay face down 1.5-2 s
      after the start, the highest torso and when it was up
  scripts/getup-roll.py --search --out DIR [--minutes 15] [--seed 1] [--start FILE] [--time-weight 4]
      the (1+1) evolution strategy that found RollToFrontMotion's frames
  scripts/getup-roll.py --roll FILE --out DIR [--falls 5] [--seed 101] [--no-front]
      key frames of a roll (a JSON list of frames in the --motion format) followed by the front
      get-up as GetUpFrontMotion builds it (--no-front: the roll alone, held), on jittered back falls
All take [--binary build/src/apps/keepaway3d].

Each run is one fresh sync rcssserver3d (getup-cma.py's run_probe: `simspark getup --from back
--trials F --push-jitter 5 --seed S --trace`; --search: one fall of seed 101, the probe's first,
which a fresh server repeats exactly). An attempt starts when the recovery starts running; those
counted start on the back (ACC x above 0 at the start: the first attempts, and retries after a
get-up that fell back; a retry from face down runs the front get-up alone). Face down: the mean ACC x
from 1.5 to 2 s below -7 m/s^2. Up: the monitor's torso at or above 0.25 m for 0.5 s (the probe's
test), its first time given from the attempt's start (the probe times from the fall, about 0.6 s
earlier).

The search: three asymmetric key frames (per frame both arms' shoulder pitch and roll, elbow yaw and
roll; the shared hip yaw-pitch; both legs' hip roll, hip pitch and knee; move and hold time), the
roll over the left side (the left side goes down first; the built-in mirrors it for the right).
Each candidate changes each number with probability 0.3 by a normal step (its step times a scale
that grows by 1.5 on success, shrinks by 0.95 otherwise, within 0.3-3). Fitness (lower is better):
over 0.2 s windows of the first 1.7 s, the lowest mean of ACC x + |ACC z| (m/s^2: -9.8 face down,
about 0 on a side, +9.8 on the back, high sitting up) plus --time-weight per s the window ends
after 0.7 s. DIR gets log.txt (one line per candidate: fitness, best, scale, ACC x per 0.1 s),
best.json (the numbers) and best_roll.json (the frames). All choices here are ours."""
import argparse, importlib.util, json, os, random, shutil, subprocess, sys, tempfile, time

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


def load_cma():
    spec = importlib.util.spec_from_file_location('getup_cma', os.path.join(ROOT, 'scripts', 'getup-cma.py'))
    m = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(m)
    return m


def front_frames():
    """The front get-up's frames, as GetUpFrontMotion builds them (time_scale 1)."""
    def sym(sp, sr, legs):
        return {'arms': {'shoulder_pitch': sp, 'shoulder_roll': sr}, 'legs': legs}
    return [
        {'pose': sym(-61, 9, {'hip_pitch': -25, 'ankle_pitch': -15}), 'move_s': 0.58, 'hold_s': 0.35},
        {'pose': sym(-29, 26, {'hip_yaw_pitch': -14, 'hip_pitch': 92, 'knee': -89, 'ankle_pitch': 75}), 'move_s': 0.04, 'hold_s': 0.31},
        {'pose': sym(9, 7, {'hip_yaw_pitch': -42, 'hip_pitch': 100, 'knee': -109, 'ankle_pitch': 42}), 'move_s': 0.82, 'hold_s': 0.09},
        {'pose': sym(-60, 2, {'hip_yaw_pitch': -5, 'hip_pitch': 68, 'knee': -129, 'ankle_pitch': 75}), 'move_s': 0.50, 'hold_s': 0.22},
        {'pose': sym(-90, 8, {'hip_pitch': 20, 'knee': -40, 'ankle_pitch': 20}), 'move_s': 0.6, 'hold_s': 0.3},
    ]


def attempts(path):
    """Each attempt of a --trace file: rows (s since its start, z, acc x, acc y, tilt, acc z)."""
    out, cur, prev_rec, last = [], None, 0, None
    with open(path) as f:
        for line in f:
            w = line.split()
            if line.startswith('t ') and len(w) >= 17:
                last = (float(w[1]), float(w[5]), float(w[10]), float(w[11]), int(w[16]), float(w[12]))
                if last[4] == 1 and prev_rec == 0:
                    cur = {'t0': last[0], 'rows': []}
                    out.append(cur)
                prev_rec = last[4]
            elif line.startswith('  parts tilt') and last is not None and cur is not None and (last[4] == 1 or last[0] - cur['t0'] <= 8):
                cur['rows'].append((last[0] - cur['t0'], last[1], last[2], last[3], float(w[2]), last[5]))
    return [a for a in out if a['rows']]


def windows(rows, step, until):
    """The rows in consecutive windows of `step` s up to `until` s (the non-empty ones)."""
    out = [[r for r in rows if k * step <= r[0] < (k + 1) * step] for k in range(int(round(until / step)))]
    return [w for w in out if w]


def mean(xs):
    return sum(xs) / len(xs) if xs else float('nan')


def first_attempt_stats(a):
    """(side 'L'/'R', face down 1.5-2 s, highest torso z, first time up or None) of an attempt."""
    rows = a['rows']
    side = 'L' if sum(r[3] for r in rows if 0.2 <= r[0] <= 0.8) < 0 else 'R'
    face_down = mean([r[2] for r in rows if 1.5 <= r[0] <= 2.0]) < -7
    up = next((r[0] for i, r in enumerate(rows) if r[1] >= 0.25 and all(q[1] >= 0.25 for q in rows[i:i + 25]) and len(rows) > i + 24), None)
    return side, face_down, max(r[1] for r in rows), up


def analyse(paths, quiet=False):
    n = face = up = up4 = 0
    for p in paths:
        for a in attempts(p):
            if a['rows'][0][2] < 0:
                continue  # started face down: a later attempt
            side, fd, maxz, t_up = first_attempt_stats(a)
            n, face, up = n + 1, face + fd, up + (t_up is not None)
            up4 += t_up is not None and t_up + 0.6 <= 4.0
            if not quiet:
                print(f'{os.path.basename(p)} t0 {a["t0"]:7.2f}  side {side}  face down {"yes" if fd else "no "}  max z {maxz:.2f}  '
                      f'up at {"-" if t_up is None else f"{t_up:.2f} s"}')
    print(f'{n} attempts starting on the back (first attempts and retries): face down 1.5-2 s after the start {face}, '
          f'up {up} (within about 3.4 s of the start {up4})')


def run_builtin(args):
    seeds = (list(range(int(args.seeds.split('-')[0]), int(args.seeds.split('-')[1]) + 1)) if '-' in args.seeds
             else [int(x) for x in args.seeds.split(',')])
    cma, tot, traces = load_cma(), [0, 0, 0], []
    for seed in seeds:
        trace = os.path.join(args.out, f'trace_{seed}.txt')
        within, stood, falls, _ = cma.run_probe(None, seed, args.falls, args, keep_trace=trace, sets=args.set)
        tot = [tot[0] + falls, tot[1] + stood, tot[2] + within]
        traces.append(trace)
        print(f'seed {seed}: {falls} falls, stood {stood}, within 4 s {within}', flush=True)
    print(f'all: {tot[0]} falls, stood {tot[1]}, within 4 s {tot[2]} ({100 * tot[2] / max(1, tot[0]):.0f} %)')
    analyse(traces, quiet=True)


# the search's numbers: name -> (start, step, low, high); the start is our hand-made roll
def search_params():
    P = {}
    for f, (move, hold) in enumerate([(0.2, 0.05), (0.12, 0.3), (0.2, 0.3)]):
        p = f'f{f}_'
        for k, v in [('lsp', (120, 25, -120, 120)), ('lsr', (0, 15, 0, 95)), ('ley', (0, 30, -120, 120)), ('ler', (0, 20, 0, 90)),
                     ('rsp', (-90 if f == 0 else -120, 25, -120, 120)), ('rsr', (10, 15, 0, 95)), ('rey', (-90, 30, -120, 120)),
                     ('rer', (0 if f == 0 else 90, 20, 0, 90)), ('hyp', (0, 15, -90, 0)),
                     ('lhr', (-25, 10, -25, 45)), ('lhp', (0, 20, -25, 100)), ('lkn', (0, 20, -130, 0)),
                     ('rhr', (10, 10, -25, 45)), ('rhp', (0 if f == 0 else -25, 20, -25, 100)), ('rkn', (0, 20, -130, 0)),
                     ('move', (move, 0.05, 0.04, 0.5)), ('hold', (hold, 0.1, 0.0, 0.6))]:
            P[p + k] = v
    return P


def search_frames(x):
    out = []
    for f in range(3):
        p = f'f{f}_'
        arm = lambda s: {'shoulder_pitch': x[p + s + 'sp'], 'shoulder_roll': x[p + s + 'sr'], 'elbow_yaw': x[p + s + 'ey'],
                         'elbow_roll': x[p + s + 'er']}
        leg = lambda s: {'hip_yaw_pitch': x[p + 'hyp'], 'hip_roll': x[p + s + 'hr'], 'hip_pitch': x[p + s + 'hp'], 'knee': x[p + s + 'kn']}
        out.append({'pose': {'left_arm': arm('l'), 'right_arm': arm('r'), 'left_leg': leg('l'), 'right_leg': leg('r')},
                    'move_s': x[p + 'move'], 'hold_s': x[p + 'hold']})
    return out


def roll_fitness(frames, args):
    motion = {'name': 'roll', 'frames': frames + [dict(frames[-1], move_s=0.1, hold_s=1.5)]}
    d = tempfile.mkdtemp(prefix='roll', dir=args.out)
    try:
        trace = os.path.join(d, 'trace.txt')
        load_cma().run_probe(motion, 101, 1, args, keep_trace=trace)
        a = attempts(trace)
        if not a:
            return 99.0, []
        ws = windows(a[0]['rows'], 0.1, 2.5)
        v = [mean([r[2] for r in w]) + mean([abs(r[5]) for r in w]) for w in ws]
        fit = min((v[i] + v[i + 1]) / 2 + args.time_weight * max(0.0, (i + 2) * 0.1 - 0.7) for i in range(min(len(v) - 1, 16)))
        return fit, [mean([r[2] for r in w]) for w in ws]
    finally:
        shutil.rmtree(d, ignore_errors=True)


def run_search(args):
    P, rng = search_params(), random.Random(args.seed)
    x = {k: v[0] for k, v in P.items()}
    if args.start:
        with open(args.start) as f:
            x.update(json.load(f))
    best, _ = roll_fitness(search_frames(x), args)
    scale, t0, it = 1.0, time.time(), 0
    with open(os.path.join(args.out, 'log.txt'), 'a') as log:
        print('start', round(best, 2), file=log, flush=True)
        while time.time() - t0 < args.minutes * 60:
            it += 1
            y = dict(x)
            for k, (_, step, lo, hi) in P.items():
                if rng.random() < 0.3:
                    y[k] = min(hi, max(lo, y[k] + rng.gauss(0, step * scale)))
            fit, accx = roll_fitness(search_frames(y), args)
            if fit < best:
                best, x, scale = fit, y, min(3.0, scale * 1.5)
                with open(os.path.join(args.out, 'best.json'), 'w') as f:
                    json.dump(x, f, indent=0)
                with open(os.path.join(args.out, 'best_roll.json'), 'w') as f:
                    json.dump(search_frames(x), f, indent=1)
            else:
                scale = max(0.3, scale * 0.95)
            print(it, round(fit, 2), round(best, 2), round(scale, 2), ' '.join(f'{a:+.0f}' for a in accx), file=log, flush=True)


def main():
    ap = argparse.ArgumentParser(description=__doc__.split('\n')[0])
    ap.add_argument('--out')
    ap.add_argument('--binary', default=os.path.join(ROOT, 'build/src/apps/keepaway3d'))
    ap.add_argument('--builtin', action='store_true')
    ap.add_argument('--seeds', default='101-115', help='A-B or a comma list (--builtin)')
    ap.add_argument('--set', action='append', default=[], help='KEY=VALUE for the probe (--builtin; repeatable)')
    ap.add_argument('--falls', type=int, default=20)
    ap.add_argument('--analyse', nargs='+')
    ap.add_argument('--search', action='store_true')
    ap.add_argument('--minutes', type=float, default=15)
    ap.add_argument('--start', help="a best.json of an earlier search to start from (--search)")
    ap.add_argument('--time-weight', type=float, default=4.0, help='m/s^2 per s the window ends after 0.7 s (--search)')
    ap.add_argument('--seed', type=int, default=None, help="--search: its own random numbers (1); --roll: the push seed (101)")
    ap.add_argument('--roll')
    ap.add_argument('--no-front', action='store_true')
    args = ap.parse_args()
    if args.analyse:
        analyse(args.analyse)
        return 0
    if not args.out:
        ap.error('--out is needed')
    args.out = os.path.abspath(args.out)
    os.makedirs(args.out, exist_ok=True)
    if args.builtin:
        run_builtin(args)
    elif args.search:
        args.seed = 1 if args.seed is None else args.seed
        run_search(args)
    elif args.roll:
        with open(args.roll) as f:
            roll = json.load(f)
        frames = roll + ([dict(roll[-1], move_s=0.1, hold_s=2.0)] if args.no_front else front_frames())
        seed = 101 if args.seed is None else args.seed
        trace = os.path.join(args.out, f'trace_{seed}.txt')
        within, stood, falls, _ = load_cma().run_probe({'name': 'roll_then_front', 'frames': frames}, seed, args.falls, args, keep_trace=trace)
        print(f'seed {seed}: {falls} falls, stood {stood}, within 4 s {within}')
        analyse([trace])
    else:
        ap.error('one of --builtin, --analyse, --search, --roll')
    return 0


if __name__ == '__main__':
    sys.exit(main())
