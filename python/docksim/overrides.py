"""Scenario overrides: Python values to the (dotted key, YAML text) pairs the engine applies to a
scenario file before checking it (engine/include/docksim/scenario.h, ScenarioOverride).

``make(path, time__max_steps=200)`` and ``make(path, overrides={"time.max_steps": 200})`` are the
same: a double underscore in a keyword stands for a dot. Values are written as JSON, which YAML
reads as the same value (numbers, true/false, strings, lists, maps).
"""

import json
from typing import Any, Mapping

import numpy as np


def _plain(value: Any) -> Any:
    if isinstance(value, np.ndarray):
        return value.tolist()
    if isinstance(value, np.generic):
        return value.item()
    if isinstance(value, (list, tuple)):
        return [_plain(v) for v in value]
    if isinstance(value, Mapping):
        return {str(k): _plain(v) for k, v in value.items()}
    return value


def to_pairs(overrides: Mapping[str, Any] | None, keywords: Mapping[str, Any]) -> list[tuple[str, str]]:
    """The overrides dict, then the keywords (``a__b=1`` is ``a.b``), as (key, YAML text) pairs."""
    items = list((overrides or {}).items()) + [(k.replace("__", "."), v) for k, v in keywords.items()]
    pairs = []
    for key, value in items:
        if not isinstance(key, str) or not key:
            raise ValueError(f"docksim: an override key must be a non-empty string (got {key!r})")
        try:
            text = json.dumps(_plain(value), allow_nan=False)
        except (TypeError, ValueError) as e:
            raise ValueError(f"docksim: override {key}: cannot write {value!r} as a YAML value ({e})") from None
        pairs.append((key, text))
    return pairs
