"""`pip install .`: builds the extension docksim._docksim and the docksim CLI with the project's
CMake build, then packages python/docksim with them, the shipped scenarios, assets, configs and the plot
scripts the CLI runs (docksim/data/, docksim/bin/docksim, which finds its data in ../data), so an
installed docksim needs no source tree.

The CMake build directory is build/ (the `default` preset, shared with the README's build, so a
built tree installs in seconds); DOCKSIM_BUILD_DIR picks another (configured as Release) and
DOCKSIM_BUILD_JOBS the parallel jobs (default 2). Metadata: pyproject.toml.
"""

import os
import shutil
import subprocess
import sys
from pathlib import Path

from setuptools import Extension, setup
from setuptools.command.build_ext import build_ext

ROOT = Path(__file__).resolve().parent
(ROOT / "build" / "setuptools").mkdir(parents=True, exist_ok=True)  # setuptools' own files


def debian_python() -> str:
    """The interpreter behind this one (a venv's base), so the build tree never caches a venv."""
    return os.path.realpath(getattr(sys, "_base_executable", sys.executable))


class CMakeBuild(build_ext):
    def build_extension(self, ext: Extension) -> None:
        build_dir = os.environ.get("DOCKSIM_BUILD_DIR")
        jobs = os.environ.get("DOCKSIM_BUILD_JOBS", "2")
        python = f"-DPython_EXECUTABLE={debian_python()}"
        if build_dir:
            configure = ["cmake", "-S", str(ROOT), "-B", build_dir, "-DCMAKE_BUILD_TYPE=Release", python]
        else:
            build_dir = str(ROOT / "build")
            configure = ["cmake", "--preset", "default", python]
        subprocess.check_call(configure, cwd=ROOT)
        subprocess.check_call(["cmake", "--build", build_dir, "--target", "_docksim", "docksim_cli", "-j", jobs], cwd=ROOT)

        built = Path(build_dir) / "python" / "docksim"
        extension = next(built.glob("_docksim*.so"))
        dest = Path(self.get_ext_fullpath(ext.name))
        package = dest.parent
        package.mkdir(parents=True, exist_ok=True)
        shutil.copy2(extension, dest)
        (package / "bin").mkdir(exist_ok=True)
        shutil.copy2(Path(build_dir) / "tools" / "docksim", package / "bin" / "docksim")
        for d in ["scenarios", "assets", "configs"]:
            shutil.rmtree(package / "data" / d, ignore_errors=True)
            shutil.copytree(ROOT / d, package / "data" / d)
        # The plot scripts the CLI runs (report, sweep), where it looks for them: data/tools.
        (package / "data" / "tools").mkdir(exist_ok=True)
        for script in ["plot_learning_curves.py", "plot_timeseries.py", "plot_sweep.py"]:
            shutil.copy2(ROOT / "tools" / script, package / "data" / "tools" / script)


setup(
    ext_modules=[Extension("docksim._docksim", sources=[])],
    cmdclass={"build_ext": CMakeBuild},
    options={"build": {"build_base": "build/setuptools"}, "egg_info": {"egg_base": "build/setuptools"}},
)
