"""A progress callback as the headless computations take it: ``progress(fraction)`` returning
False cancels. Told wraps one (or None) and raises geopat.Cancelled when it says stop."""

import geopat


class Told:
    """``progress`` (fraction -> bool, or None) told fractions clamped to 0..1; geopat.Cancelled
    (with ``what`` cancelled) when it returns False."""

    def __init__(self, progress, what):
        self.progress, self.what = progress, what

    def __call__(self, fraction):
        if self.progress is not None and not self.progress(min(1.0, max(0.0, fraction))):
            raise geopat.Cancelled("%s cancelled" % self.what)

    def each(self, value, k, n, lo, hi):
        """``value``, after telling the fraction of item k of n between lo and hi."""
        self(lo + (hi - lo) * (k + 1) / max(1, n))
        return value

    def within(self, lo, hi):
        """A callback for a step that reports 0..1 itself, mapped to lo..hi (None without one)."""
        if self.progress is None:
            return None
        # (a negative fraction, work that reports none, is passed on: it only asks)
        return lambda f: self.progress(f if f < 0 else lo + (hi - lo) * min(1.0, f))
