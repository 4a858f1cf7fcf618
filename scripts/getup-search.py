#!/usr/bin/env python3
"""Searches a key-frame get-up on the real server: a (1+1) evolution strategy over a
symmetric four-frame motion (then the stand), each candidate run by
`keepaway3d simspark getup --motion` on a fresh rcssserver3d in sync mode.

  scripts/getup-search.py --from front|back --start data/getup/front_start.json \
      --iterations 150 --seed 1 [--falls 1] [--from-params FILE] [--binary build/src/apps/keepaway3d] --out DIR

The start file maps each parameter to [start, step, low, high]: f<i>_sp, _sr, _ey, _er (shoulder
pitch and roll, elbow yaw and roll), f<i>_hyp, _hr, _hp, _kn, _ap (hip yaw-pitch, hip roll,
hip pitch, knee, ankle pitch; PoseDeg's conventions, degrees), f<i>_move, f<i>_hold (s), and
stand_move (s). A candidate changes each parameter with probability 0.35 by a normal step
(the step times a scale that grows by 1.5 on success and shrinks by 0.95 otherwise).

Each evaluation is --falls falls (the probe's trials) on one fresh server: a fresh server repeats
its first fall exactly, so one fall overfits. Fitness per fall, from the monitor's torso height z
over the first get-up attempt after the push (m): 2 min(z) + mean(z) over the window from 0.2 s
before the motion's end to 0.5 s after it, plus 0.3 max(z) during it; the evaluation's fitness is
their mean plus the share of falls the probe counts as stood. --from-params FILE starts from a
best_params.json of an earlier search (the start file still gives the steps and bounds). DIR gets
best_params.json, best_motion.json (the `--motion` format) and log.txt. --balance-kp K (and
--balance-hip-kp H) balance the squat and the stand as the built-in back get-up's balance does
(getup.balance_kp, getup.balance_hip_kp). --score within4s counts only the falls stood within 4 s
in that share. --push-jitter D varies each push (simspark getup --push-jitter D --seed SEED, the
same falls for every candidate), so the falls of one evaluation differ. All choices here are ours."""
import argparse, json, os, random, subprocess, sys, tempfile

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


def motion(x, balance=None):
    """The key frames of parameters x; with balance (kp, hip_kp) the last searched frame (the squat)
    and the stand are balanced by the ankles (and hips), as the built-in back get-up's are."""
    frames = []
    for i in range(1, 10):
        p = f'f{i}_'
        if p + 'move' not in x:
            break
        arm = {'shoulder_pitch': x[p + 'sp'], 'shoulder_roll': x[p + 'sr'], 'elbow_yaw': x.get(p + 'ey', 0), 'elbow_roll': x.get(p + 'er', 0)}
        leg = {'hip_yaw_pitch': x[p + 'hyp'], 'hip_roll': x.get(p + 'hr', 0), 'hip_pitch': x[p + 'hp'], 'knee': x[p + 'kn'], 'ankle_pitch': x[p + 'ap']}
        frames.append({'pose': {'arms': arm, 'legs': leg}, 'move_s': x[p + 'move'], 'hold_s': x[p + 'hold']})
    if balance:
        frames[-1]['balance'] = True
    # the stand every get-up ends in (motion::StandPose)
    frames.append({'pose': {'arms': {'shoulder_pitch': -90, 'shoulder_roll': 8}, 'legs': {'hip_pitch': 20, 'knee': -40, 'ankle_pitch': 20}},
                   'move_s': x.get('stand_move', 0.6), 'hold_s': 0.3, 'balance': bool(balance)})
    m = {'name': 'search', 'frames': frames}
    if balance:
        m['balance'] = {'kp': balance[0], 'hip_kp': balance[1]}
    return m


def evaluate(x, args, workdir):
    d = tempfile.mkdtemp(prefix='cand', dir=workdir)
    with open(d + '/m.json', 'w') as f:
        json.dump(motion(x, args.balance), f)
    script = f'''set -e; cd "{ROOT}"; read pid ap mp < <(scripts/rcssserver3d.sh start --sync --home "{d}/home")
      "{args.binary}" simspark getup --sync --port $ap --monitor-port $mp --from {args.side} --trials {args.falls} \\
        --type {args.type} --motion "{d}/m.json" --trace --trial-timeout {args.trial_timeout} \\
        --push-jitter {args.push_jitter} --seed {args.seed} --out "{d}/out" \\
        2>"{d}/trace.txt" >/dev/null || true
      scripts/rcssserver3d.sh stop $pid'''
    subprocess.run(['bash', '-c', script], check=False, capture_output=True)
    rows = []
    with open(d + '/trace.txt') as f:
        for line in f:
            w = line.split()
            if line.startswith('t ') and len(w) >= 17:
                rows.append({'t': float(w[1]), 'phase': int(w[3]), 'z': float(w[5]), 'busy': int(w[16])})
    # one window per fall: the first get-up after each push (phase 2 begins when the push has tipped it)
    fits = []
    prev_phase = 0
    for i, r in enumerate(rows):
        if r['phase'] == 2 and prev_phase != 2:
            j = i
            while j < len(rows) and rows[j]['phase'] == 2 and rows[j]['busy'] == 0:
                j += 1
            k = j
            while k < len(rows) and rows[k]['busy'] == 1:
                k += 1
            if k - j > 20:
                end = rows[min(k, len(rows) - 1)]['t']
                zs = [q['z'] for q in rows if end - 0.2 <= q['t'] <= end + 0.5] or [0.0]
                fits.append(2 * min(zs) + sum(zs) / len(zs) + 0.3 * max(q['z'] for q in rows[j:k]))
        prev_phase = r['phase']
    fits = fits[:args.falls]
    try:
        with open(d + '/out/summary.json') as f:
            summary = json.load(f)
        stood = summary['stood']
        quick = round(summary['within_4s_rate'] * summary['falls'])
    except (OSError, ValueError, KeyError):
        stood = quick = 0
    subprocess.run(['rm', '-rf', d])
    counted = quick if args.score == 'within4s' else stood
    return sum(fits) / args.falls + counted / args.falls, counted


def main():
    ap = argparse.ArgumentParser(description=__doc__.split('\n')[0])
    ap.add_argument('--from', dest='side', choices=['front', 'back'], required=True)
    ap.add_argument('--start', required=True)
    ap.add_argument('--iterations', type=int, default=150)
    ap.add_argument('--seed', type=int, default=1)
    ap.add_argument('--type', type=int, default=0)
    ap.add_argument('--falls', type=int, default=1, help='falls per evaluation')
    ap.add_argument('--trial-timeout', type=float, default=6.0, help='s after a fall without standing: a failed fall')
    ap.add_argument('--from-params', help='best_params.json of an earlier search to start from')
    ap.add_argument('--binary', default=os.path.join(ROOT, 'build/src/apps/keepaway3d'))
    ap.add_argument('--push-jitter', type=float, default=0,
                    help='deg: the probe varies each push by this much (the same draws for every candidate)')
    ap.add_argument('--score', choices=['stood', 'within4s'], default='stood',
                    help='what the share added to the fitness counts: falls stood, or stood within 4 s')
    ap.add_argument('--balance-kp', type=float, default=0, help='the ankle balance of the squat and the stand (0: none)')
    ap.add_argument('--balance-hip-kp', type=float, default=0, help='and its hip strategy')
    ap.add_argument('--out', required=True)
    args = ap.parse_args()
    args.balance = (args.balance_kp, args.balance_hip_kp) if args.balance_kp or args.balance_hip_kp else None
    with open(args.start) as f:
        spec = json.load(f)
    os.makedirs(args.out, exist_ok=True)
    rng = random.Random(args.seed)
    x = {k: v[0] for k, v in spec.items()}
    if args.from_params:
        with open(args.from_params) as f:
            x.update(json.load(f))
    log = open(os.path.join(args.out, 'log.txt'), 'w')
    best, _ = evaluate(x, args, args.out)
    scale = 1.0
    print(f'start fitness {best:.3f}', file=log, flush=True)
    for it in range(1, args.iterations + 1):
        y = dict(x)
        for k, (_, step, lo, hi) in spec.items():
            if rng.random() < 0.35:
                y[k] = min(hi, max(lo, x[k] + rng.gauss(0, step * scale)))
        fit, stood = evaluate(y, args, args.out)
        if fit > best:
            best, x = fit, y
            scale = min(2.0, scale * 1.5)
            with open(os.path.join(args.out, 'best_params.json'), 'w') as f:
                json.dump(x, f, indent=1)
            with open(os.path.join(args.out, 'best_motion.json'), 'w') as f:
                json.dump(motion(x, args.balance), f, indent=1)
        else:
            scale = max(0.3, scale * 0.95)
        print(f'{it} fitness {fit:.3f} stood {stood} best {best:.3f} scale {scale:.2f}', file=log, flush=True)


if __name__ == '__main__':
    sys.exit(main())
