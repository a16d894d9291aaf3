"""Environment ids, one per shipped scenario: scenarios/paper-2d.yaml is ``docksim/Paper2D-v0``,
pyramid-3d.yaml ``docksim/Pyramid3D-v0``, cross-current-gm-2d.yaml ``docksim/CrossCurrentGm2D-v0``.
``registry`` maps every id to its file; with Gymnasium importable, each id is also registered
with ``gymnasium.register`` (entry point docksim.make, vector entry point docksim.make_vec), so
``gymnasium.make("docksim/Paper2D-v0")`` and ``gymnasium.make_vec(..., num_envs=8)`` work.
"""

import re
from pathlib import Path

from ._paths import scenario_dir
from .spaces import GYMNASIUM


def env_id(scenario_file: str | Path) -> str:
    """The id of a scenario file: its name in CamelCase, "2d"/"3d" as "2D"/"3D", version 0."""
    parts = Path(scenario_file).stem.split("-")
    name = "".join(p.upper() if re.fullmatch(r"\d+d", p) else p.capitalize() for p in parts)
    return f"docksim/{name}-v0"


registry: dict[str, Path] = {env_id(f): f for f in sorted(scenario_dir().glob("*.yaml"))}


def register_gymnasium() -> list[str]:
    """Registers every id with Gymnasium (if importable); returns the ids registered now."""
    if not GYMNASIUM:
        return []
    import gymnasium

    done = []
    for eid, path in registry.items():
        if eid in gymnasium.registry:
            continue
        gymnasium.register(
            id=eid,
            entry_point="docksim.env:make",
            vector_entry_point="docksim.vector:make_vec",
            kwargs={"scenario": str(path)},
            nondeterministic=False,
        )
        done.append(eid)
    return done
