import os
import sys

# a build tree: the package from python/, the extension from build/python (or KA_PYTHON_BUILD)
_here = os.path.dirname(os.path.abspath(__file__))
_root = os.path.dirname(os.path.dirname(_here))
for p in (os.environ.get("KA_PYTHON_BUILD", os.path.join(_root, "build", "python")), os.path.join(_root, "python")):
    if p not in sys.path:
        sys.path.insert(0, p)
