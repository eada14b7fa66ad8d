# SPDX-License-Identifier: GPL-3.0-or-later
"""One engine run, in the calling thread or a worker thread, with progress and cancellation.

The engine releases the GIL while it fits and takes it back to call progress(round, iteration, energy) after each
L-BFGS iteration; returning False there cancels. The worker touches no Blender data: it only calls fit."""

import math
import threading

from .options import MAX_ITERATIONS, MAX_ROUNDS


class FitJob:
    def __init__(self, fit, arguments):
        """@param fit graphcvt.fit_bones (or anything with its signature)
        @param arguments its keyword arguments, progress excluded"""
        self._fit = fit
        self._arguments = dict(arguments)
        self._cancel = threading.Event()
        self._done = threading.Event()
        self._thread = None
        self.result = None
        self.error = None
        self.round = 0
        self.iteration = 0
        self.energy = math.nan

    def _progress(self, round_, iteration, energy):
        # round_ counts from 0; iteration counts over all rounds
        self.round, self.iteration, self.energy = round_, iteration, energy
        return not self._cancel.is_set()

    def run(self):
        """Fit in the calling thread; the outcome lands in result or error."""
        try:
            self.result = self._fit(**self._arguments, progress=self._progress)
        except Exception as error:  # reported by the caller, in the main thread
            self.error = error
        finally:
            self._done.set()

    def start(self):
        self._thread = threading.Thread(target=self.run, name="cvt-armature-fit", daemon=True)
        self._thread.start()

    def wait(self, timeout=None):
        """@return True once the fit has ended"""
        return self._done.wait(timeout)

    def cancel(self):
        self._cancel.set()

    @property
    def fraction(self):
        """Share of the largest possible number of iterations done so far, in [0, 1]."""
        most = (self._arguments.get("max_rounds", MAX_ROUNDS) *
                self._arguments.get("max_iterations", MAX_ITERATIONS))
        return min(1.0, self.iteration / max(1, most))

    @property
    def done(self):
        return self._done.is_set()

    @property
    def cancelled(self):
        return self._cancel.is_set() or bool(self.result and self.result.get("cancelled"))
