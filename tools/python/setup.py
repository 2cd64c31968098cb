"""Builds the extension module `dexrot` with CMake (pip install ./tools/python).

The module is the CMake target dexrot_python of the repository
(tools/python/CMakeLists.txt): this build_ext configures the repository two
levels up into build/pip (Release, no tests, the Python of this build), builds
that one target and copies the module where setuptools packs it. Environment:

  DEXROT_CMAKE_BUILD_DIR  an already configured build tree to build the target
                          in instead (ctest python_pip_install passes
                          build/release, so nothing is compiled twice)
  DEXROT_BUILD_JOBS       parallel compile jobs (default 2)
"""
import glob
import os
import shutil
import subprocess
import sys
import sysconfig
from pathlib import Path

from setuptools import Extension, setup
from setuptools.command.build_ext import build_ext

HERE = Path(__file__).resolve().parent
ROOT = HERE.parent.parent


class CMakeExtension(Extension):
    def __init__(self, name):
        super().__init__(name, sources=[])


class CMakeBuild(build_ext):
    def build_extension(self, ext):
        if not (ROOT / "CMakeLists.txt").is_file() or not (ROOT / "core").is_dir():
            sys.exit("dexrot: setup.py builds from the repository; run pip install ./tools/python from its root")
        build = Path(os.environ.get("DEXROT_CMAKE_BUILD_DIR") or ROOT / "build" / "pip")
        if not (build / "CMakeCache.txt").is_file():
            generator = ["-G", "Ninja"] if shutil.which("ninja") else []
            subprocess.check_call(["cmake", "-S", str(ROOT), "-B", str(build), *generator,
                                   "-DCMAKE_BUILD_TYPE=Release", "-DDEXROT_BUILD_TESTS=OFF",
                                   "-DDEXROT_BUILD_PYTHON=ON", "-DPython3_EXECUTABLE=" + sys.executable])
        jobs = os.environ.get("DEXROT_BUILD_JOBS", "2")
        subprocess.check_call(["cmake", "--build", str(build), "--target", "dexrot_python", "-j", jobs])
        suffix = sysconfig.get_config_var("EXT_SUFFIX")
        built = glob.glob(str(build / "tools" / "python" / ("dexrot" + suffix)))
        if not built:
            sys.exit("dexrot: no module dexrot%s in %s/tools/python (was it built for another Python? "
                     "pybind11-dev and python3-dev are needed)" % (suffix, build))
        dest = Path(self.get_ext_fullpath(ext.name))
        dest.parent.mkdir(parents=True, exist_ok=True)
        shutil.copyfile(built[0], dest)


setup(ext_modules=[CMakeExtension("dexrot")], cmdclass={"build_ext": CMakeBuild})
