"""Polling with a bound, for the Python tests and benchmarks."""
import time


def wait_for(what, predicate, timeout=60.0, interval=0.1):
    """The first truthy value of predicate(), polled every `interval` s; fails after `timeout` s."""
    deadline = time.time() + timeout
    while time.time() < deadline:
        value = predicate()
        if value:
            return value
        time.sleep(interval)
    raise AssertionError(f"timed out after {timeout:.0f} s waiting for {what}")
