# SPDX-License-Identifier: GPL-3.0-or-later
import sys
from pathlib import Path

import pytest

from addon_source import module

engine = module("engine")
errors = module("core.errors")


def test_a_missing_module_is_a_clear_error(monkeypatch):
    """The source tree's addon/ holds no compiled module: with none on sys.path either, loading names both."""
    monkeypatch.setattr(sys, "path", [p for p in sys.path if not list(Path(p or ".").glob("graphcvt*.so"))])
    monkeypatch.delitem(sys.modules, "graphcvt", raising=False)
    monkeypatch.setattr(engine, "_module", None)
    with pytest.raises(errors.FitError, match="cannot load the native module graphcvt .*tools/build_addon.py"):
        engine.load()
