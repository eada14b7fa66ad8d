# SPDX-License-Identifier: GPL-3.0-or-later
"""The add-on's tests, inside Blender:

    blender --background --factory-startup --python tests/blender/run.py -- [pytest arguments]

The add-on is installed from the build (GRAPHCVT_BUILD_DIR, default <repo>/build) the way a user installs it;
see scene/conftest.py. Blender's own exit code would only report uncaught exceptions: pytest's is passed on."""

import sys
from pathlib import Path

import pytest

HERE = Path(__file__).resolve().parent

if __name__ == "__main__":
    arguments = sys.argv[sys.argv.index("--") + 1:] if "--" in sys.argv else []
    sys.exit(pytest.main(["-p", "no:cacheprovider", "--rootdir", str(HERE), str(HERE), *arguments]))
