# SPDX-License-Identifier: GPL-3.0-or-later
"""The add-on's core/ without Blender: the package is loaded from the source tree under a name of its own, so that
it never stands in for the installed add-on when these tests run inside Blender too."""

import importlib
import importlib.util
import sys
from pathlib import Path

ADDON = Path(__file__).resolve().parents[3] / "addon"
NAME = "cvt_armature_fit_source"


def module(name):
    """@param name a module of the add-on, e.g. "core.soup" """
    if NAME not in sys.modules:
        spec = importlib.util.spec_from_file_location(NAME, ADDON / "__init__.py",
                                                      submodule_search_locations=[str(ADDON)])
        package = importlib.util.module_from_spec(spec)
        sys.modules[NAME] = package
        spec.loader.exec_module(package)
    return importlib.import_module(f"{NAME}.{name}")
