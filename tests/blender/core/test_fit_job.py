# SPDX-License-Identifier: GPL-3.0-or-later
"""FitJob with a stand-in fit function that behaves like graphcvt.fit_bones' progress protocol."""
import threading

from addon_source import module

fit_job = module("core.fit_job")


def iterating_fit(release):
    """Calls progress after each 'iteration' until it returns False or 50 iterations are done."""
    def fit(*, V, progress, **_):
        for iteration in range(1, 51):
            if not progress(iteration // 10, iteration, 1.0 / iteration):
                return {"cancelled": True, "iterations": iteration}
            release.wait(1.0)
        return {"cancelled": False, "iterations": 50, "V": V}
    return fit


def test_run_in_the_calling_thread_records_progress_and_result():
    release = threading.Event()
    release.set()
    job = fit_job.FitJob(iterating_fit(release), {"V": "soup", "max_rounds": 1, "max_iterations": 100})
    job.run()
    assert job.done and not job.cancelled and job.error is None
    assert job.result == {"cancelled": False, "iterations": 50, "V": "soup"}
    assert (job.round, job.iteration, job.energy) == (5, 50, 1.0 / 50)
    assert job.fraction == 0.5


def test_cancel_stops_the_worker_at_the_next_progress_call():
    release = threading.Event()
    job = fit_job.FitJob(iterating_fit(release), {"V": None})
    job.start()
    assert not job.wait(0.05)
    job.cancel()
    release.set()
    assert job.wait(5)
    assert job.cancelled and job.result["cancelled"] and job.result["iterations"] < 50


def test_an_error_in_the_worker_is_kept_for_the_main_thread():
    def failing(**_):
        raise RuntimeError("engine failed")
    job = fit_job.FitJob(failing, {})
    job.start()
    assert job.wait(5)
    assert isinstance(job.error, RuntimeError) and job.result is None
