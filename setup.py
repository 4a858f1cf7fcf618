"""`pip install .`: builds the _keepaway3d extension with CMake (offline: the
Debian packages of scripts/setup.sh) and installs the keepaway3d package."""
import os
import pathlib
import re
import subprocess
import sys

from setuptools import Extension, setup
from setuptools.command.build_ext import build_ext

ROOT = pathlib.Path(__file__).resolve().parent


class CMakeExtension(Extension):
    def __init__(self, name):
        super().__init__(name, sources=[])


class CMakeBuild(build_ext):
    def build_extension(self, ext):
        # its own CMake tree (build/ is scripts/build.sh's), kept between installs
        build = ROOT / "build-pip"
        build.mkdir(parents=True, exist_ok=True)
        subprocess.check_call([
            "cmake", "-S", str(ROOT), "-B", str(build), "-G", "Ninja", "-DCMAKE_BUILD_TYPE=Release",
            f"-DPython3_EXECUTABLE={sys.executable}", "-DKA_BUILD_BENCHMARKS=OFF", "-DKA_WITH_MPI=OFF",
            "-DCMAKE_UNITY_BUILD=ON", "-DCMAKE_UNITY_BUILD_BATCH_SIZE=16",
        ])
        subprocess.check_call(["cmake", "--build", str(build), "--target", "_keepaway3d", "-j",
                               str(os.cpu_count() or 1)])
        built = next((build / "python").glob("_keepaway3d*.so"))
        target = pathlib.Path(self.get_ext_fullpath(ext.name))
        target.parent.mkdir(parents=True, exist_ok=True)
        self.copy_file(str(built), str(target))


setup(
    name="keepaway3d",
    # the project's version, kept in one place (src/core/version.h)
    version=re.search(r'kVersion = "([^"]+)"', (ROOT / "src" / "core" / "version.h").read_text()).group(1),
    description="RoboCup 3D keepaway with EKF ball tracking: steppable environments and trackers",
    package_dir={"": "python"},
    packages=["keepaway3d"],
    ext_modules=[CMakeExtension("keepaway3d._keepaway3d")],
    cmdclass={"build_ext": CMakeBuild},
    install_requires=["numpy"],
    python_requires=">=3.9",
    zip_safe=False,
)
