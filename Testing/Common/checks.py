"""Collects a test's failures, so that one run reports every difference at once."""


class Checks:
    def __init__(self):
        self.failures = []

    def expect(self, ok, message):
        print(("ok: " if ok else "FAILED: ") + message, flush=True)
        if not ok:
            self.failures.append(message)
        return ok
