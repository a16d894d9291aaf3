"""Where docksim's files are: the shipped scenarios and assets, and the docksim CLI.

An installed package (``pip install .``) carries them in ``docksim/data/`` and
``docksim/bin/docksim``; a package used from the build tree (``PYTHONPATH=build/python``) uses
the source tree and the CLI it was built with. ``DOCKSIM_CLI`` overrides the CLI's path.
"""

import os
from pathlib import Path

from . import _docksim

_PACKAGE = Path(__file__).resolve().parent


def data_dir() -> Path:
    """The directory holding ``scenarios/`` and ``assets/``."""
    installed = _PACKAGE / "data"
    if (installed / "scenarios").is_dir():
        return installed
    return Path(_docksim.SOURCE_DIR)


def scenario_dir() -> Path:
    """The shipped scenario files."""
    return data_dir() / "scenarios"


def cli_path() -> str:
    """The ``docksim`` executable that train() and evaluate() run."""
    override = os.environ.get("DOCKSIM_CLI")
    if override:
        return override
    installed = _PACKAGE / "bin" / "docksim"
    if installed.is_file():
        return str(installed)
    return _docksim.CLI_PATH
