# SPDX-License-Identifier: GPL-3.0-or-later
"""The one error type the add-on raises for its own checks; its message names the problem for the user."""


class FitError(Exception):
    """Bad input or an unusable result, found before the scene is modified."""
