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


@pytest.mark.parametrize("users, expected", [(None, "PASSIVE"), ("ACTIVE", "ACTIVE")])
def test_openmps_threads_are_told_to_sleep_while_they_wait_unless_the_user_said(monkeypatch, users, expected):
    """Set before the module first loads (libgomp reads it then): spinning, a waiting thread took a core a working
    one needed, and two threads fitted slower than one beside other work (docs/performance.md)."""
    if users is None:
        monkeypatch.delenv("OMP_WAIT_POLICY", raising=False)
    else:
        monkeypatch.setenv("OMP_WAIT_POLICY", users)
    monkeypatch.setattr(sys, "path", [p for p in sys.path if not list(Path(p or ".").glob("graphcvt*.so"))])
    monkeypatch.delitem(sys.modules, "graphcvt", raising=False)
    monkeypatch.setattr(engine, "_module", None)
    with pytest.raises(errors.FitError):
        engine.load()
    assert engine.os.environ["OMP_WAIT_POLICY"] == expected
