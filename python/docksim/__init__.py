"""docksim: an underwater-docking simulator and deep-RL benchmark, with Gymnasium's API.

    import docksim
    env = docksim.make("paper-2d")                    # Gymnasium Env (gymnasium.Env if installed)
    envs = docksim.make_vec("paper-2d", num_envs=8)   # Gymnasium 1.x VectorEnv, C++ threads
    policy = docksim.Policy.load("assets/policies/paper-2d-ppo.npz")

Ids: ``docksim.registry`` (``docksim/Paper2D-v0``, ``docksim/Pyramid3D-v0``, one per shipped
scenario), registered with Gymnasium on import when it is importable. Works without Gymnasium
(numpy-only spaces; ``docksim.GYMNASIUM`` says which).
"""

from . import _docksim
from ._docksim import LoadError
from .agents import Baseline, Policy, TrainResult, evaluate, train
from .env import DockingEnv, make, scenario_path
from .registration import env_id, register_gymnasium, registry
from .spaces import GYMNASIUM, AutoresetMode
from .vector import DockingVecEnv, make_vec

__version__ = _docksim.VERSION

register_gymnasium()

__all__ = [
    "AutoresetMode",
    "Baseline",
    "DockingEnv",
    "DockingVecEnv",
    "GYMNASIUM",
    "LoadError",
    "Policy",
    "TrainResult",
    "env_id",
    "evaluate",
    "make",
    "make_vec",
    "registry",
    "scenario_path",
    "train",
]
