# SPDX-License-Identifier: GPL-3.0-or-later
"""The native engine `graphcvt`, which the build copies into this package with the libgraphcvt.so it needs
(tools/build_addon.py; the module's RPATH is $ORIGIN). A module on sys.path (e.g. PYTHONPATH=build/python) is the
fallback for running from a source checkout."""

import importlib
import os

from .core.errors import FitError

_module = None

# OpenMP's threads spin while they wait for work by default. Inside Blender, with its own threads and the user's
# other work on the cores, a waiting thread then takes a core that a working one needs: the bundled human's fit took
# 0.87-1.16 s on two threads with one core busy, against 0.62 s on one; told to sleep while they wait, two threads
# take 0.62-0.66 s then, and 0.40 s against 0.39 s on a quiet machine (docs/performance.md). Read by libgomp when it
# loads, so set before the module is first imported; a value the user set is kept.
WAIT_POLICY = "PASSIVE"


def load():
    """@return the graphcvt module
    @throws FitError naming where the module was looked for, and why it did not load"""
    global _module
    if _module is None:
        os.environ.setdefault("OMP_WAIT_POLICY", WAIT_POLICY)
        errors = []
        for name, package in ((".graphcvt", __package__), ("graphcvt", None)):
            try:
                _module = importlib.import_module(name, package)
                break
            except ImportError as error:
                errors.append(str(error))
        else:
            here = os.path.dirname(os.path.abspath(__file__))
            raise FitError(f"cannot load the native module graphcvt ({'; '.join(errors)}): build the project and "
                           f"install the add-on made by tools/build_addon.py, which puts the module in {here}")
    return _module


def fit_bones(**arguments):
    return load().fit_bones(**arguments)
