"""Builds glissade._glissade with CMake for `pip install .` (metadata: pyproject.toml).

Environment:
  GLISSADE_CMAKE_BUILD_DIR  a build tree already configured with -DGLISSADE_BUILD_PYTHON=ON: only
                            the package's target is built there (what `make test` does)
  GLISSADE_CMAKE_ARGS       more configure arguments for a fresh build tree, e.g.
                            "-DGLISSADE_WITH_MUJOCO=OFF -DGLISSADE_WITH_REPORT=OFF" for the core only
"""
import glob
import os
import shlex
import shutil
import subprocess
import sys

from setuptools import Extension, setup
from setuptools.command.build_ext import build_ext


class CMakeExtension(Extension):
    def __init__(self, name):
        super().__init__(name, sources=[])


class CMakeBuild(build_ext):
    def build_extension(self, ext):
        source = os.path.dirname(os.path.abspath(__file__))
        build = os.environ.get("GLISSADE_CMAKE_BUILD_DIR")
        if not build:
            build = os.path.join(os.path.abspath(self.build_temp), "cmake")
            arguments = ["-DCMAKE_BUILD_TYPE=Release", "-DGLISSADE_BUILD_PYTHON=ON", "-DGLISSADE_BUILD_TESTS=OFF",
                         "-DGLISSADE_BUILD_BENCH=OFF", "-DGLISSADE_BUILD_CLI=OFF", "-DPython3_EXECUTABLE=" + sys.executable]
            arguments += shlex.split(os.environ.get("GLISSADE_CMAKE_ARGS", ""))
            subprocess.run(["cmake", "-S", source, "-B", build] + arguments, check=True)
        jobs = str(os.cpu_count() or 1)
        subprocess.run(["cmake", "--build", build, "--target", "glissade_python_package", "-j", jobs], check=True)
        built = glob.glob(os.path.join(build, "python", "glissade", "_glissade*.so"))
        if len(built) != 1:
            raise RuntimeError("the CMake build made no single glissade module in " + build)
        target = self.get_ext_fullpath(ext.name)
        os.makedirs(os.path.dirname(target), exist_ok=True)
        shutil.copyfile(built[0], target)
        # The type stubs the build generated from the module (python/tools/stubgen.py).
        shutil.copyfile(os.path.join(os.path.dirname(built[0]), "_glissade.pyi"),
                        os.path.join(os.path.dirname(target), "_glissade.pyi"))


# Metadata scratch goes under build/ (ignored), not into the source tree.
os.makedirs(os.path.join(os.path.dirname(os.path.abspath(__file__)), "build"), exist_ok=True)
setup(ext_modules=[CMakeExtension("glissade._glissade")], cmdclass={"build_ext": CMakeBuild},
      options={"egg_info": {"egg_base": "build"}})
