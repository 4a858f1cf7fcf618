#!/usr/bin/env python3
"""Statistics of the real robot's self-localisation from `keepaway3d simspark track --scenario soccer
--trace` (one line a cycle on stderr: the agent's pose belief beside the monitor's pose, the motion,
the odometry), as docs/calibration.md reports them.

  scripts/trace-stats.py selfloc TRACE...    the belief's error along and across the true heading,
                                             split by what the robot does (walking, a skill, lying)
  scripts/trace-stats.py speed TRACE...      the belief's lead along the heading, by the true speed
  scripts/trace-stats.py odometry TRACE...   the true motion against the odometry's over windows of
                                             walking (--window cycles, 50 by default)
  scripts/trace-stats.py skills TRACE...     where a kick (a skill begun upright, ended without a
                                             fall) leaves the torso, its largest lateral offset, and
                                             its turn's tail
  scripts/trace-stats.py sway TRACE...       the torso's position about its own 0.5 s mean
  scripts/trace-stats.py lag TRACE...        how many cycles the true motion follows the odometry by: the
                                             correlation of the torso's true forward speed changes with
                                             the odometry's, shifted (--window cycles of smoothing)
  scripts/trace-stats.py parts TRACE...      the naive ball estimate's error in the field split into the
                                             belief's position, its heading and the robot's own frame
                                             (the ball in view)
  scripts/trace-stats.py falls TRACE...      what each fall began in (a kick, a get-up, walking), when in the
                                             kick, and the walking falls per second of play
  scripts/trace-stats.py camera TRACE...     the believed camera's forward axis against the monitor's head
                                             (frames with the ball seen, down and not), and where a lying
                                             torso lies from where it last stood upright (--upright-deg
                                             of tilt, 10 by default): along and across its up axis, its
                                             height, and the belief's error at that moment
  scripts/trace-stats.py getup TRACE...      where a get-up stands the body: the monitor's torso when the
                                             walk resumes against its place at the last cycle under
                                             --upright-deg of tilt (and against the stand before a kick),
                                             along and across that heading; the belief's error then; the
                                             time from the fallen flag to walking, back and side falls;
                                             the back get-up's phases by 0.125 s (the torso's pitch, the
                                             estimate's, its height and place); and the ball percepts'
                                             miss while fallen
  scripts/trace-stats.py down TRACE...       the robot down (the percept's fallen on): its time down, back
                                             and front, the torso's tilt, height and heading there, the
                                             get-up's busy end, the ball a toppled kick leaves, the ball in
                                             view and the naive estimate's jumps between frames

Only the cycles of play count (stage 2: the run placed, the game on). A TRACE may also be an
embedded `keepaway3d track --log FILE` (its columns fallen and busy tell what the body does), so
both worlds are measured alike."""
import argparse
import collections
import math
import statistics as st
import sys


def log_rows(path, f):
    """The cycles of an embedded `track --log` file (its scored and unscored cycles alike), as rows()."""
    import csv
    out = []
    for c in csv.DictReader(f):
        fallen = int(c['fallen'])
        r = {'t': float(c['time_s']), 'run': (path, int(c['run'])), 'motion': 2 if fallen else int(c['busy']),
             'fallen': fallen, 'self': (float(c['self_x']), float(c['self_y']), float(c['self_theta'])),
             'true': (float(c['agent_x']), float(c['agent_y']), float(c['agent_theta'])),
             'odo': (float(c['odo_dx']), float(c['odo_dy']), float(c['odo_dtheta']))}
        if c['est_naive_x']:
            r['ball'] = (float(c['ball_x']), float(c['ball_y']))
            r['view'] = int(c['in_view'])
            r['est'] = (float(c['est_naive_x']), float(c['est_naive_y']))
        out.append(r)
    return out


# The fields of a `simspark track --trace` line, in order, and how many numbers follow each name.
TRACE_FIELDS = [('t', 1), ('run', 1), ('stage', 1), ('walk', 3), ('kick', 1), ('motion', 1), ('fallen', 1),
                ('est_roll', 1), ('est_pitch', 1), ('z', 1), ('up', 3), ('self', 3), ('true', 3), ('odo', 3),
                ('ball', 2), ('view', 1), ('est', 2), ('head', 3), ('cam', 3), ('neck', 1), ('hyaw', 1),
                ('lm', 3), ('hfwd', 3), ('hup', 3), ('pitch', 1), ('pd', 1), ('eyaw', 1)]


def trace_fields(line):
    """A trace line's fields by name (name -> its numbers), as far as the line has them in order."""
    w, i, out = line.split(), 0, {}
    for name, n in TRACE_FIELDS:
        if i + n >= len(w) or w[i] != name:
            break
        try:
            out[name] = [float(x) for x in w[i + 1:i + 1 + n]]
        except ValueError:
            break
        i += 1 + n
    return out


def rows(paths):
    """The trace's cycles of play, in order, each a dict; a path whose first line is a `track --log`
    header is read as the embedded robot's log."""
    out = []
    for path in paths:
        with open(path) as f:
            if f.readline().startswith('run,cycle,'):
                f.seek(0)
                out += log_rows(path, f)
                continue
            f.seek(0)
            for line in f:
                if not line.startswith('t '):
                    continue
                v = trace_fields(line)
                if len(v.get('self', ())) < 3 or len(v.get('true', ())) < 3 or v.get('stage', [0])[0] != 2:
                    continue
                r = {'t': v['t'][0], 'run': (path, int(v['run'][0])), 'motion': int(v['motion'][0]), 'fallen': int(v['fallen'][0]),
                     'self': tuple(v['self']), 'true': tuple(v['true'])}
                if len(v.get('up', ())) == 3:
                    r['est_pitch'] = v['est_pitch'][0]
                    r['est_roll'] = v['est_roll'][0]
                    r['z'] = v['z'][0]
                    r['up'] = tuple(v['up'])
                if len(v.get('odo', ())) == 3:
                    r['odo'] = tuple(v['odo'])
                # the believed camera's parts and the monitor's head (0.6.4 on; eyaw 0.6.5 on)
                if len(v.get('hfwd', ())) == 3 and 'pd' in v:
                    r['neck'] = (v['neck'][0], v['pitch'][0])
                    r['hfwd'] = tuple(v['hfwd'])
                    r['pd'] = v['pd'][0]
                    r['eyaw'] = v['eyaw'][0] if 'eyaw' in v else 0.0
                if len(v.get('ball', ())) == 2 and len(v.get('est', ())) == 2:
                    r['ball'] = tuple(v['ball'])
                    r['view'] = int(v['view'][0])
                    r['est'] = tuple(v['est'])
                out.append(r)
    return out


def wrap(a):
    return (a + math.pi) % (2 * math.pi) - math.pi


def activity(r, names=('walking or standing', 'a kick or a get-up', 'lying')):
    """What the body does in a cycle, as episodes.by_activity splits it."""
    return names[2] if r['fallen'] else (names[1] if r['motion'] else names[0])


def walking_spans(rs, min_len):
    """The runs of consecutive walking cycles with odometry, within one run, of at least min_len."""
    spans, cur = [], []
    for r in rs + [None]:
        ok = r is not None and not r['fallen'] and not r['motion'] and 'odo' in r
        if not ok or (cur and cur[-1]['run'] != r['run']):
            if len(cur) >= min_len:
                spans.append(cur)
            cur = []
        if ok:
            cur.append(r)
    return spans


def in_heading(origin, p):
    """Point p (x, y) from origin (x, y, heading), along and across that heading."""
    h = origin[2]
    dx, dy = p[0] - origin[0], p[1] - origin[1]
    return dx * math.cos(h) + dy * math.sin(h), -dx * math.sin(h) + dy * math.cos(h)


def along_across(r):
    """The belief's position error in the true heading's frame."""
    return in_heading(r['true'], r['self'])


def tilt_deg(r):
    """The monitor's torso tilt from upright (deg)."""
    return math.degrees(math.acos(max(-1.0, min(1.0, r['up'][2]))))


def selfloc(rs, _):
    sums = collections.defaultdict(lambda: [0, 0.0, 0.0, 0.0])
    for r in rs:
        kind = activity(r)
        a, c = along_across(r)
        s = sums[kind]
        s[0] += 1
        s[1] += abs(a)
        s[2] += abs(c)
        s[3] += abs(wrap(r['self'][2] - r['true'][2]))
    total = sum(s[0] for s in sums.values())
    print('cycles | share | along (m) | across (m) | heading (rad)')
    for kind, (n, a, c, h) in sums.items():
        print(f'{kind} | {n / total:.2f} | {a / n:.3f} | {c / n:.3f} | {h / n:.3f}')


def speed(rs, _):
    sums = collections.defaultdict(lambda: [0, 0.0])
    for i in range(10, len(rs)):
        r, p = rs[i], rs[i - 10]
        if p['run'] != r['run'] or r['fallen'] or r['motion']:
            continue
        v = math.hypot(r['true'][0] - p['true'][0], r['true'][1] - p['true'][1]) / max(1e-9, r['t'] - p['t'])
        kind = 'still (< 0.05 m/s)' if v < 0.05 else 'slow (< 0.25 m/s)' if v < 0.25 else 'fast'
        sums[kind][0] += 1
        sums[kind][1] += along_across(r)[0]
    for kind, (n, a) in sorted(sums.items()):
        print(f'{kind}: {n} cycles, the belief ahead by {a / n:+.3f} m')


def odometry(rs, args):
    w = args.window
    out, i = [], 0
    while i + w < len(rs):
        seg = rs[i:i + w + 1]
        if any(r['run'] != seg[0]['run'] or r['motion'] or r['fallen'] or 'odo' not in r for r in seg):
            i += 5
            continue
        x = y = th = 0.0
        for r in seg[1:]:  # a cycle's odometry moves the body from the cycle before
            ox, oy, ot = r['odo']
            x += math.cos(th) * ox - math.sin(th) * oy
            y += math.sin(th) * ox + math.cos(th) * oy
            th += ot
        a, b = seg[0]['true'], seg[-1]['true']
        c, s = math.cos(a[2]), math.sin(a[2])
        dx, dy = b[0] - a[0], b[1] - a[1]
        out.append((x, y, th, c * dx + s * dy, -s * dx + c * dy, wrap(b[2] - a[2])))
        i += w
    forward = [o for o in out if o[0] > 0.2]
    if not forward:
        print('no window of walking')
        return
    print(f'{len(out)} windows of {w} cycles, {len(forward)} forward over 0.2 m')
    print(f'true over planned forward distance: {sum(o[3] for o in forward) / sum(o[0] for o in forward):.3f}')
    print(f'sideways, true less planned: sd {st.pstdev([o[4] - o[1] for o in forward]):.3f} m')
    print(f'turn, true less planned: mean {st.mean([o[5] - o[2] for o in out]):+.3f} sd {st.pstdev([o[5] - o[2] for o in out]):.3f} rad')


def lag(rs, args):
    """How many cycles the torso's true forward speed follows the odometry's: both smoothed over
    --window cycles, their changes over the same span correlated with the odometry shifted by L
    cycles; the L of the highest correlation is the body's lag behind its odometry."""
    w = args.window
    num, den_t, den_o = collections.Counter(), collections.Counter(), collections.Counter()
    shifts = range(-5, 16)
    for sp in walking_spans(rs, 4 * w):
        fwd = []  # the true forward distance of each cycle, in the heading of its start
        for p, r in zip(sp, sp[1:]):
            c, s_ = math.cos(p['true'][2]), math.sin(p['true'][2])
            fwd.append(c * (r['true'][0] - p['true'][0]) + s_ * (r['true'][1] - p['true'][1]))
        odo = [r['odo'][0] for r in sp[1:]]

        def smoothed_change(x):
            m = [sum(x[i:i + w]) / w for i in range(len(x) - w + 1)]
            return [m[i + w] - m[i] for i in range(len(m) - w)]
        dt, do = smoothed_change(fwd), smoothed_change(odo)
        for L in shifts:
            for i in range(max(0, L), min(len(dt), len(do) + L)):
                num[L] += dt[i] * do[i - L]
                den_t[L] += dt[i] ** 2
                den_o[L] += do[i - L] ** 2
    if not num:
        print('no span of walking long enough')
        return
    print(f'shift (cycles) | correlation of the speed changes over {w} cycles')
    for L in shifts:
        print(f'{L:+d} | {num[L] / math.sqrt(max(1e-18, den_t[L] * den_o[L])):.4f}')


def parts(rs, _):
    """The naive ball estimate's field-frame error split into three parts: where the belief puts the
    robot, how it turns it (the heading's error times the ball's offset), and the ball in the robot's
    own frame (turned by the true heading); mean absolute x and y of each, by what the body does, over
    the cycles with the ball in view (the trace's estimate is the belief's position when there is none)."""
    sums = collections.defaultdict(lambda: [0] + [0.0] * 8)
    for r in rs:
        if 'est' not in r or not r['view']:
            continue
        kind = activity(r)
        (sx, sy, sth), (tx, ty, tth) = r['self'], r['true']
        ex, ey = r['est']
        bx, by = r['ball']
        # the estimate in the believed robot frame
        c, s_ = math.cos(sth), math.sin(sth)
        lx, ly = c * (ex - sx) + s_ * (ey - sy), -s_ * (ex - sx) + c * (ey - sy)
        ct, st_ = math.cos(tth), math.sin(tth)
        pos = (sx - tx, sy - ty)
        turn = ((c - ct) * lx - (s_ - st_) * ly, (s_ - st_) * lx + (c - ct) * ly)
        # the ego part: the true frame's placement of the estimate against the true ball
        ego = (tx + ct * lx - st_ * ly - bx, ty + st_ * lx + ct * ly - by)
        tot = (ex - bx, ey - by)
        v = sums[kind]
        v[0] += 1
        for k, part in enumerate((tot, pos, turn, ego)):
            v[1 + 2 * k] += abs(part[0])
            v[2 + 2 * k] += abs(part[1])
    print("cycles | n | total x / y | the belief's position x / y | its heading x / y | the robot's frame x / y (m)")
    for kind, v in sums.items():
        n = v[0]
        print(f'{kind} | {n} | ' + ' | '.join(f'{v[1 + 2 * k] / n:.3f} / {v[2 + 2 * k] / n:.3f}' for k in range(4)))


def skills(rs, _):
    found, i = [], 1
    while i < len(rs):
        if rs[i]['motion'] and not rs[i - 1]['motion'] and not rs[i]['fallen']:
            a, j, fell, mid = rs[i - 1], i, False, []
            while j < len(rs) and rs[j]['motion'] and rs[j]['run'] == a['run']:
                fell |= bool(rs[j]['fallen'])
                mid.append(rs[j])
                j += 1
            if j < len(rs) and not fell and rs[j]['run'] == a['run']:
                (ax, ay, ath), (bx, by, bth) = a['true'], rs[j]['true']
                c, s = math.cos(ath), math.sin(ath)
                lateral = max((-(m['true'][0] - ax) * s + (m['true'][1] - ay) * c for m in mid), key=abs)
                found.append((c * (bx - ax) + s * (by - ay), -s * (bx - ax) + c * (by - ay), wrap(bth - ath), lateral, (j - i) * 0.02))
            i = j
        else:
            i += 1
    print(f'{len(found)} skills begun upright and ended without a fall')
    if not found:
        return
    names = ['forward shift (m)', 'lateral shift (m)', 'turn (rad)', 'largest lateral offset during it (m)', 'duration (s)']
    for k, name in enumerate(names):
        v = [f[k] for f in found]
        print(f'{name}: mean {st.mean(v):+.3f}, sd {st.pstdev(v):.3f}, median of the size {st.median([abs(x) for x in v]):.3f}')
    # the turn's tail (robot.kick_turn_sd_rad, kick_big_turn_probability, kick_big_turn_sd_rad)
    turns = [f[2] for f in found]
    small = [t for t in turns if abs(t) <= 0.1]
    big = [t for t in turns if abs(t) > 0.1]
    rms = lambda v: math.sqrt(sum(x * x for x in v) / len(v)) if v else float('nan')
    print(f'turns of at most 0.1 rad: {len(small)}, rms {rms(small):.3f} rad; larger: {len(big)} '
          f'({len(big) / len(turns):.3f}), rms {rms(big):.3f} rad, mean {st.mean(big) if big else float("nan"):+.3f} rad')


def falls(rs, _):
    """What each fall began in (a kick, a get-up, walking), and when in the kick."""
    kicks, began, into, kind = 0, collections.Counter(), [], None
    walking_s = 0.0
    for prev, r in zip(rs, rs[1:]):
        if r['run'] != prev['run']:
            kind = None
            continue
        state = activity(r, ('walking', 'skill', 'lying'))
        before = activity(prev, ('walking', 'skill', 'lying'))
        if state == 'walking':
            walking_s += 0.02
        if state == 'skill' and before != 'skill':
            kind = ('get-up', r['t']) if before == 'lying' else ('kick', r['t'])
            kicks += kind[0] == 'kick'
        if state == 'lying' and before != 'lying':
            what = 'walking' if before == 'walking' else (kind[0] if kind else 'skill')
            began[what] += 1
            if what == 'kick':
                into.append(r['t'] - kind[1])
    play_s = 0.02 * len(rs)
    print(f'{kicks} kicks; falls that began in a kick {began["kick"]} ({began["kick"] / max(1, kicks):.3f} of the kicks), '
          f'in a get-up {began["get-up"]}, while walking {began["walking"]}')
    print(f'{play_s:.0f} s of play, {walking_s:.0f} s walking or standing: {began["walking"] / max(play_s, 1e-9):.4f} walking falls per s of play')
    if into:
        q = sorted(into)
        print(f'a kick that falls, the time into the kick: median {st.median(q):.2f} s, quartiles {q[len(q) // 4]:.2f} and {q[3 * len(q) // 4]:.2f} s')


def down_spells(rs):
    """The spells of consecutive down cycles (fallen on) within a run, each with the cycles before it
    in its run (its run's cycles up to the spell) and after it."""
    spells, cur, start = [], None, 0
    for i, r in enumerate(rs):
        if i == 0 or r['run'] != rs[i - 1]['run']:
            start, cur = i, None
        if r['fallen']:
            if cur is None:
                cur = {'first': i, 'run_start': start, 'rows': []}
                spells.append(cur)
            cur['rows'].append(r)
        else:
            cur = None
    return spells


def mean_sd(v):
    return (st.mean(v), st.pstdev(v)) if v else (float('nan'), float('nan'))


def pct(v, q):
    """The q-quantile of v, the value at rank q (n - 1) of the sorted values."""
    v = sorted(v)
    return v[int(q * (len(v) - 1))] if v else float('nan')


def getup(rs, args):
    """Where the get-ups stand the body, how long they take, and the back get-up's phases."""
    if 'up' not in rs[0]:
        print('trace-stats: getup needs the torso estimate and the monitor\'s up axis (0.6.4 traces on)', file=sys.stderr)
        return 2
    # one fall: from the fallen flag rising to the walk resuming (motion 0, not fallen)
    falls_, cur, upright, stand = [], None, None, None
    for i, r in enumerate(rs):
        if i == 0 or r['run'] != rs[i - 1]['run']:
            cur, upright, stand = None, None, None
        if cur is None:
            if not r['fallen']:
                if tilt_deg(r) < args.upright_deg:
                    upright = r
                    if r['motion'] == 0:
                        stand = r
                continue
            if upright is None or stand is None:
                continue
            # on the side: rolled far with the pitch near level (near +-90 deg of pitch the roll is
            # not defined); on the back: pitched back otherwise
            side = abs(r['est_pitch']) < 45 and abs(r['est_roll']) >= 50
            cur = {'upright': upright, 'stand': stand, 'rows': [], 'back': r['est_pitch'] < 0 and not side,
                   'side': side, 'cleared': None, 'retried': False}
        cur['rows'].append(r)
        t = r['t'] - cur['rows'][0]['t']
        if not r['fallen'] and cur['cleared'] is None:
            cur['cleared'] = t
        if r['fallen'] and cur['cleared'] is not None:
            cur['retried'] = True
        if not r['fallen'] and r['motion'] == 0:
            cur['end'], cur['walk_s'] = r, t
            falls_.append(cur)
            cur, upright, stand = None, None, None

    def line(name, v):
        if v:
            print(f'  {name}: n {len(v)}, median {st.median(v):+.3f}, mean {st.mean(v):+.3f}, sd {st.pstdev(v):.3f}, '
                  f'10 % {pct(v, 0.1):+.3f}, 90 % {pct(v, 0.9):+.3f}')

    print(f'{len(falls_)} falls timed to the walk resuming')
    back_along = [in_heading(f['upright']['true'], f['end']['true'])[0] for f in falls_ if f['back']]
    across = [in_heading(f['upright']['true'], f['end']['true'])[1] for f in falls_]
    stand_across = [in_heading(f['stand']['true'], f['end']['true'])[1] for f in falls_]
    print('the torso when the walk resumes (m), against its place at the last upright cycle:')
    line('along, back falls', back_along)
    line('across, every fall', across)
    line('across, against the stand before the motion', stand_across)
    line('the belief\'s error then (m)', [math.hypot(f['end']['self'][0] - f['end']['true'][0], f['end']['self'][1] - f['end']['true'][1]) for f in falls_])
    for name, sel in (('back', lambda f: f['back']), ('side', lambda f: f['side'])):
        v = [f['walk_s'] for f in falls_ if sel(f)]
        if v:
            print(f'walking again after a {name} fall: n {len(v)}, median {st.median(v):.2f} s, within 4 s {sum(x <= 4 for x in v) / len(v):.0%}')
    # the phases of the back falls stood at the first attempt, by 0.125 s from the fallen flag
    plain = [f for f in falls_ if f['back'] and not f['retried']]
    if plain:
        print(f'the back get-up by 0.125 s ({len(plain)} falls without a retry; fallen flag cleared at median '
              f'{st.median(f["cleared"] for f in plain):.2f} s, walking at {st.median(f["walk_s"] for f in plain):.2f} s):')
        print('  t (s)  pitch (deg)  est pitch (deg)  height (m)  along (m)')
        bins = collections.defaultdict(list)
        for f in plain:
            t0 = f['rows'][0]['t']
            for r in f['rows']:
                # the monitor's pitch, signed as the estimate's (forward positive): the up axis's lean
                # along the heading the robot stood with
                h = f['upright']['true'][2]
                lean = r['up'][0] * math.cos(h) + r['up'][1] * math.sin(h)
                pitch = math.degrees(math.atan2(lean, r['up'][2]))
                bins[int((r['t'] - t0) / 0.125)].append((pitch, r['est_pitch'], r['z'], in_heading(f['upright']['true'], r['true'])[0]))
        for k in sorted(bins):
            b = bins[k]
            if len(b) < len(plain) // 2:
                break
            print(f'  {k * 0.125 + 0.0625:5.3f}  {st.median(x[0] for x in b):10.1f}  {st.median(x[1] for x in b):15.1f}  '
                  f'{st.median(x[2] for x in b):10.3f}  {st.median(x[3] for x in b):+9.3f}')
    miss = [math.hypot(r['est'][0] - r['ball'][0], r['est'][1] - r['ball'][1]) for r in rs
            if r['fallen'] and r.get('pd', -1) >= 0 and 'est' in r]
    walk = [math.hypot(r['est'][0] - r['ball'][0], r['est'][1] - r['ball'][1]) for r in rs
            if not r['fallen'] and r['motion'] == 0 and r.get('pd', -1) >= 0 and 'est' in r]
    if miss:
        print(f'a ball percept\'s miss, placed with the belief: fallen median {st.median(miss):.3f} m (n {len(miss)}), '
              f'walking {st.median(walk):.3f} m; a Rayleigh per-axis sd of {st.median(miss) / math.sqrt(2 * math.log(2)):.3f} m')


def down(rs, _):
    """The robot down, as docs/calibration.md (0.6.4) reports it."""
    spells = [sp for sp in down_spells(rs) if len(sp['rows']) > 20]
    cycles = sum(len(sp['rows']) for sp in spells)
    print(f'{len(spells)} falls, {cycles} cycles down of {len(rs)} ({cycles / len(rs):.3f})')
    # back or front: the estimate's pitch ten cycles into the spell (a live trace only)
    kinds = collections.defaultdict(list)
    for sp in spells:
        r = sp['rows'][min(10, len(sp['rows']) - 1)]
        kinds['all' if 'est_pitch' not in r else 'back' if r['est_pitch'] < 0 else 'front'].append(sp)
    for kind, sps in sorted(kinds.items()):
        d = mean_sd([0.02 * len(sp['rows']) for sp in sps])
        line = f'{kind}: {len(sps)} falls, down {d[0]:.2f} s (sd {d[1]:.2f})'
        if 'up' in sps[0]['rows'][0]:
            tilt, height, turn = [], [], []
            for sp in sps:
                n = len(sp['rows'])
                first = sp['rows'][:max(1, int(0.7 * n))]
                tilt.append(st.mean(tilt_deg(r) for r in first))
                height.append(st.mean(r['z'] for r in first))
                # the lying torso's heading (its up axis points back on the back, ahead on the front)
                sgn = -1 if kind == 'back' else 1
                turns = [wrap(math.atan2(sgn * r['up'][1], sgn * r['up'][0]) - r['self'][2])
                         for r in sp['rows'][:max(1, int(0.6 * n))] if math.hypot(r['up'][0], r['up'][1]) > 0.5]
                if turns:
                    turn.append(math.degrees(st.median(turns)))
            t, h = mean_sd(tilt), mean_sd(height)
            rms = math.sqrt(st.mean(x * x for x in turn)) if turn else float('nan')
            line += (f'; over the first 70 %: tilt {t[0]:.1f} deg (sd {t[1]:.1f} over falls), torso height {h[0]:.3f} m '
                     f'(sd {h[1]:.3f}); heading against the belief (first 60 %): rms {rms:.1f} deg over {len(turn)} falls')
        print(line)
    # the get-up's busy end: a skill running on after the fallen flag cleared
    tails = []
    for sp in spells:
        i, n = sp['first'] + len(sp['rows']), 0
        while i < len(rs) and rs[i]['run'] == sp['rows'][0]['run'] and not rs[i]['fallen'] and rs[i]['motion']:
            n, i = n + 1, i + 1
        if n:
            tails.append(0.02 * n)
    if tails:
        m = mean_sd(tails)
        print(f"the get-up busy after the fall's flag cleared: {m[0]:.2f} s (sd {m[1]:.2f}), {len(tails)} falls")
    # a fall in a kick: how far the ball went from the kick's start to the flag
    travel = []
    for sp in spells:
        i = sp['first'] - 1
        if i < sp['run_start'] or not rs[i]['motion'] or 'ball' not in sp['rows'][0]:
            continue
        while i > sp['run_start'] and rs[i - 1]['motion'] and not rs[i - 1]['fallen']:
            i -= 1
        if 'ball' in rs[i]:
            b0, b1 = rs[i]['ball'], sp['rows'][0]['ball']
            travel.append(math.hypot(b1[0] - b0[0], b1[1] - b0[1]))
    if travel:
        print(f'falls in a kick: {len(travel)}, the ball moved under 2 cm in {sum(t < 0.02 for t in travel)}, '
              f'median {st.median(travel):.2f} m')
    # the ball while down: in view, its distance, the naive estimate's jumps between frames
    seen = [r for sp in spells for r in sp['rows'] if 'view' in r]
    if seen:
        dist = st.median(math.hypot(r['ball'][0] - r['true'][0], r['ball'][1] - r['true'][1]) for r in seen)
        jumps = []
        for sp in spells:
            prev = None
            for r in sp['rows']:
                if not r.get('view'):
                    prev = None
                    continue
                if prev is not None and r['est'] != prev:
                    jumps.append(math.hypot(r['est'][0] - prev[0], r['est'][1] - prev[1]))
                prev = r['est']
        line = f"ball in view {sum(r['view'] for r in seen) / len(seen):.2f} of the cycles down, its distance from the torso median {dist:.2f} m"
        if jumps:
            line += (f'; the naive estimate between frames in view: median {st.median(jumps):.3f} m, mean {st.mean(jumps):.3f}, '
                     f'90th percentile {pct(jumps, 0.9):.3f} ({len(jumps)} frames)')
        print(line)


def rot(roll, pitch, yaw):
    """Rz(yaw) Ry(pitch) Rx(roll) as rows, the torso in the walking frame (sim/io/camera.cc)."""
    sr, cr, sp, cp, sy, cy = math.sin(roll), math.cos(roll), math.sin(pitch), math.cos(pitch), math.sin(yaw), math.cos(yaw)
    return ((cy * cp, cy * sp * sr - sy * cr, cy * sp * cr + sy * sr),
            (sy * cp, sy * sp * sr + cy * cr, sy * sp * cr - cy * sr),
            (-sp, cp * sr, cp * cr))


def believed_camera_forward(r):
    """The believed camera's forward axis in the field: the belief's heading, the torso estimate's
    roll, pitch and yaw (eyaw), then the neck's yaw and pitch, as the agent composes it."""
    t = rot(math.radians(r['est_roll']), math.radians(r['est_pitch']), r['self'][2] + r['eyaw'])
    ny, npitch = r['neck']
    h = (math.cos(ny) * math.cos(-npitch), math.sin(ny) * math.cos(-npitch), -math.sin(-npitch))
    return tuple(sum(t[i][k] * h[k] for k in range(3)) for i in range(3))


def camera(rs, args):
    """The believed camera and the lying torso, as docs/calibration.md (0.6.5) reports them."""
    seen = [r for r in rs if 'hfwd' in r and r['pd'] >= 0]
    if not seen:
        print('trace-stats: camera needs a live trace with hfwd and pd (0.6.4 on)', file=sys.stderr)
        return 2
    for name, down in (('walking, kicking', 0), ('down', 1)):
        ang, az, el = [], [], []
        for r in seen:
            if r['fallen'] != down:
                continue
            f, h = believed_camera_forward(r), r['hfwd']
            dot = sum(a * b for a, b in zip(f, h)) / math.sqrt(sum(a * a for a in f) * sum(b * b for b in h))
            ang.append(math.degrees(math.acos(max(-1.0, min(1.0, dot)))))
            az.append(math.degrees(wrap(math.atan2(f[1], f[0]) - math.atan2(h[1], h[0]))))
            el.append(math.degrees(math.asin(max(-1.0, min(1.0, f[2]))) - math.asin(max(-1.0, min(1.0, h[2])))))
        if ang:
            rms = lambda v: math.sqrt(st.mean(x * x for x in v))
            print(f'{name}: the believed camera axis against the head, {len(ang)} frames with the ball seen: median '
                  f'{st.median(ang):.1f} deg, 90th percentile {pct(ang, 0.9):.1f}; azimuth rms {rms(az):.1f}, elevation rms {rms(el):.1f}')
    # the lying torso against where it last stood upright
    cos_up = math.cos(math.radians(args.upright_deg))
    place = collections.defaultdict(lambda: [[], [], []])  # (fall, now) -> along, across, height
    falls = collections.Counter()
    belief_xy, belief_th = [], []
    last, kind = None, None
    for i, r in enumerate(rs):
        if i and r['run'] != rs[i - 1]['run']:
            last, kind = None, None
        if 'up' not in r:
            continue
        if not r['fallen']:
            # a fall lasts until the torso is upright again (a get-up that falls again is the same fall)
            if r['up'][2] >= cos_up:
                last, kind = r, None
            continue
        if last is None:
            continue
        if kind is None:
            kind = 'back' if r['est_pitch'] < 0 else 'front'
            falls[kind] += 1
            belief_xy.append(math.hypot(last['self'][0] - last['true'][0], last['self'][1] - last['true'][1]))
            belief_th.append(abs(math.degrees(wrap(last['self'][2] + last.get('eyaw', 0.0) - last['true'][2]))))
        ux, uy = r['up'][0], r['up'][1]
        n = math.hypot(ux, uy)
        if n < 0.5:
            continue
        dx, dy = r['true'][0] - last['true'][0], r['true'][1] - last['true'][1]
        p = place[(kind, 'back' if r['est_pitch'] < 0 else 'front')]
        p[0].append((dx * ux + dy * uy) / n)
        p[1].append((-dx * uy + dy * ux) / n)
        p[2].append(r['z'])
    print(f'the lying torso against the last cycle tilted under {args.upright_deg:g} deg: {falls["back"]} back falls, {falls["front"]} front')
    for (fall, now), (al, ac, z) in sorted(place.items()):
        a, c = mean_sd(al), mean_sd(ac)
        print(f'  a {fall} fall, the estimate now {"on its back" if now == "back" else "pitched forward"}: {len(al)} cycles, '
              f'along the up axis {a[0]:.3f} m (sd {a[1]:.3f}), across {c[0]:.3f} (sd {c[1]:.3f}), height {st.mean(z):.3f} m')
    if belief_xy:
        print(f'the belief at that cycle: {st.median(belief_xy):.3f} m off (median), heading with the torso yaw {st.median(belief_th):.1f} deg')


def sway(rs, _):
    h, along, across, n = 12, 0.0, 0.0, 0  # a 0.5 s window
    for i in range(h, len(rs) - h):
        seg = rs[i - h:i + h + 1]
        if any(r['run'] != rs[i]['run'] or r['motion'] or r['fallen'] for r in seg):
            continue
        mx = sum(r['true'][0] for r in seg) / len(seg)
        my = sum(r['true'][1] for r in seg) / len(seg)
        x, y, th = rs[i]['true']
        along += abs((x - mx) * math.cos(th) + (y - my) * math.sin(th))
        across += abs(-(x - mx) * math.sin(th) + (y - my) * math.cos(th))
        n += 1
    if n:
        print(f'the torso about its 0.5 s mean: along {along / n:.4f} m, across {across / n:.4f} m ({n} cycles)')


def main():
    ap = argparse.ArgumentParser(description=__doc__.split('\n')[0])
    ap.add_argument('what', choices=['selfloc', 'speed', 'odometry', 'lag', 'parts', 'skills', 'sway', 'falls', 'down', 'camera', 'getup'])
    ap.add_argument('traces', nargs='+')
    ap.add_argument('--window', type=int, default=50, help='odometry: cycles per window; lag: cycles of smoothing (docs/calibration.md: 25)')
    ap.add_argument('--upright-deg', type=float, default=10.0, help='camera, getup: the tilt under which the torso counts as upright (deg)')
    args = ap.parse_args()
    try:
        rs = rows(args.traces)
    except OSError as e:
        print(f'trace-stats: {e}', file=sys.stderr)
        return 2
    if not rs:
        print('trace-stats: no cycles of play in the traces (simspark track --scenario soccer --trace)', file=sys.stderr)
        return 2
    # a statistic returns 2 when the traces lack what it needs
    return {'selfloc': selfloc, 'speed': speed, 'odometry': odometry, 'lag': lag, 'parts': parts, 'skills': skills, 'sway': sway,
            'falls': falls, 'down': down, 'camera': camera, 'getup': getup}[args.what](rs, args) or 0


if __name__ == '__main__':
    sys.exit(main())
