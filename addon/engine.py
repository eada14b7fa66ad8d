# SPDX-License-Identifier: GPL-3.0-or-later
"""The native engine `graphcvt`, which the build copies into this package with the libgraphcvt.so it needs
(tools/build_addon.py; the module's RPATH is $ORIGIN). A module on sys.path (e.g. PYTHONPATH=build/python) is the
fallback for running from a source checkout."""

import importlib
import os

from .core.errors import FitError

_module = None


def load():
    """@return the graphcvt module
    @throws FitError naming where the module was looked for, and why it did not load"""
    global _module
    if _module is None:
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
