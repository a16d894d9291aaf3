"""Where docksim's files are: the shipped scenarios and assets, and the docksim CLI.

An installed package (``pip install .``) carries them in ``docksim/data/`` and
``docksim/bin/docksim``; one installed by ``cmake --install build --prefix P`` (in
``P/lib/python3/dist-packages/docksim``) uses ``P/share/docksim`` and ``P/bin/docksim``; a package
used from the build tree (``PYTHONPATH=build/python``) uses the source tree and the CLI it was
built with. ``DOCKSIM_CLI`` overrides the CLI's path.
"""

import os
from pathlib import Path

from . import _docksim

_PACKAGE = Path(__file__).resolve().parent
_PREFIX = _PACKAGE.parents[3] if len(_PACKAGE.parents) > 3 else _PACKAGE  # P of P/lib/python3/dist-packages


def data_dir() -> Path:
    """The directory holding ``scenarios/`` and ``assets/``."""
    installed = _PACKAGE / "data"
    if (installed / "scenarios").is_dir():
        return installed
    prefix_data = _PREFIX / "share" / "docksim"
    if _PACKAGE.parent.name == "dist-packages" and (prefix_data / "scenarios").is_dir():
        return prefix_data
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
    prefix_cli = _PREFIX / "bin" / "docksim"
    if _PACKAGE.parent.name == "dist-packages" and prefix_cli.is_file():
        return str(prefix_cli)
    return _docksim.CLI_PATH
