"""`pip install .` offline, with Debian's packages only: a venv with --system-site-packages (numpy,
setuptools, wheel from Debian) and pip's --no-build-isolation (nothing to download). setup.py
reuses the CMake build in build/, so this takes seconds after the normal build. The installed
package carries the extension, the CLI, the scenarios and the assets: it runs from anywhere."""

import os
import subprocess
import sys
import textwrap


def test_pip_install_offline_into_a_venv(root, tmp_path):
    venv = tmp_path / "venv"
    subprocess.run([sys.executable, "-m", "venv", "--system-site-packages", str(venv)], check=True)
    python = venv / "bin" / "python"
    env = {k: v for k, v in os.environ.items() if k != "PYTHONPATH"}
    env["PIP_NO_INDEX"] = "1"  # offline: pip may not look anything up
    proc = subprocess.run(
        [str(python), "-m", "pip", "install", "--no-build-isolation", "-q", str(root)],
        cwd=tmp_path, env=env, capture_output=True, text=True,
    )
    assert proc.returncode == 0, proc.stdout + proc.stderr
    check = textwrap.dedent(
        """
        import docksim, docksim._paths as p, numpy as np
        assert "site-packages" in docksim.__file__, docksim.__file__
        assert str(p.data_dir()).startswith(docksim.__path__[0]), p.data_dir()
        assert p.cli_path().startswith(docksim.__path__[0]), p.cli_path()
        env = docksim.make("docksim/Paper2D-v0")
        obs, info = env.reset(seed=0)
        obs, r, te, tr, info = env.step(np.zeros(3))
        policy = docksim.Policy.load(p.data_dir() / "assets" / "policies" / "paper-2d-ppo.npz")
        print("ok", obs.shape, len(docksim.registry), policy.algorithm)
        """
    )
    proc = subprocess.run([str(python), "-c", check], cwd=tmp_path, env=env, capture_output=True, text=True)
    assert proc.returncode == 0, proc.stderr
    assert proc.stdout.split()[0] == "ok" and "(9,)" in proc.stdout and proc.stdout.split()[-1] == "ppo"
    # The packaged CLI runs its default scenario from the package's data, not the source tree.
    site = subprocess.run([str(python), "-c", "import docksim; print(docksim.__path__[0])"], env=env,
                          capture_output=True, text=True, check=True).stdout.strip()
    proc = subprocess.run([os.path.join(site, "bin", "docksim"), "run", "--episodes", "1", "--out", "run"],
                          cwd=tmp_path, env=env, capture_output=True, text=True)
    assert proc.returncode == 0, proc.stderr
    summary = (tmp_path / "run" / "summary.json").read_text()
    assert f'"scenario": "{site}/data/scenarios/paper-2d.yaml"' in summary, summary[:300]
