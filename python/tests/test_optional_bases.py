"""Where Gymnasium and PettingZoo are installed (not on Debian 12, where these tests run), the
environments subclass their Env and AECEnv and use Gymnasium's spaces. Stand-in packages with the
same names take their place here, in a fresh interpreter, so that path is taken and exercised."""
import os
import pathlib
import subprocess
import sys
import textwrap

HERE = pathlib.Path(__file__).resolve().parent

GYMNASIUM = '''
from . import spaces


class Env:
    reset_seeds = []

    def reset(self, *, seed=None, options=None):
        Env.reset_seeds.append(seed)
'''

SPACES = '''
import numpy as np


class Discrete:
    def __init__(self, n, seed=None, start=0):
        self.n, self.shape, self.dtype = int(n), (), np.dtype(np.int64)

    def contains(self, x):
        return 0 <= int(x) < self.n


class Box:
    def __init__(self, low, high, shape=None, dtype=np.float32, seed=None):
        self.low, self.high, self.shape, self.dtype = low, high, tuple(shape), np.dtype(dtype)

    def contains(self, x):
        return x.shape == self.shape
'''

PETTINGZOO = '''
class AECEnv:
    pass
'''

CHECK = '''
import gymnasium, pettingzoo
import keepaway3d as k3
from keepaway3d import spaces

assert spaces.HAVE_GYMNASIUM
assert issubclass(k3.KeepawayEnv, gymnasium.Env)
assert issubclass(k3.KeepawayAECEnv, pettingzoo.AECEnv)
env = k3.KeepawayEnv(seed=4)
assert isinstance(env.action_space, gymnasium.spaces.Discrete)
assert isinstance(env.observation_space, gymnasium.spaces.Box)
obs, info = env.reset(seed=4)
assert gymnasium.Env.reset_seeds == [4], gymnasium.Env.reset_seeds
assert env.observation_space.contains(obs)
steps, done = 0, False
while not done:
    obs, reward, term, trunc, info = env.step(0)
    done, steps = term or trunc, steps + 1
assert steps > 0 and reward >= 0
aec = k3.KeepawayAECEnv(seed=4)
aec.reset(seed=4)
assert isinstance(aec.action_space(aec.agent_selection), gymnasium.spaces.Discrete)
for agent in aec.agent_iter():
    o, r, term, trunc, info = aec.last()
    aec.step(None if term or trunc else 0)
print("ok", steps)
'''


def test_the_gymnasium_and_pettingzoo_bases_are_used_where_importable(tmp_path):
    (tmp_path / "gymnasium").mkdir()
    (tmp_path / "gymnasium" / "__init__.py").write_text(textwrap.dedent(GYMNASIUM))
    (tmp_path / "gymnasium" / "spaces.py").write_text(textwrap.dedent(SPACES))
    (tmp_path / "pettingzoo").mkdir()
    (tmp_path / "pettingzoo" / "__init__.py").write_text(textwrap.dedent(PETTINGZOO))
    # the interpreter of this test, the stand-ins first, then what conftest.py put on the path
    path = [str(tmp_path)] + [p for p in sys.path if p]
    env = dict(os.environ, PYTHONPATH=os.pathsep.join(path))
    r = subprocess.run([sys.executable, "-c", CHECK], env=env, capture_output=True, text=True, cwd=HERE, timeout=120)
    assert r.returncode == 0, r.stderr
    assert r.stdout.startswith("ok ")
