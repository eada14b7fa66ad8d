# SPDX-License-Identifier: GPL-3.0-or-later
"""Plain Python (`/usr/bin/python3 -m pytest tests/blender`) collects core/ only: scene/ needs Blender (run.py)."""

import importlib.util

collect_ignore = [] if importlib.util.find_spec("bpy") else ["scene"]
