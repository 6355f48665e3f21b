"""Progress and Cancel of the core's long computations inside a recompute: under the GUI its
progress dialog (the computation off the main thread), else FreeCAD's sequencer, headless
nothing."""

import FreeCAD as App


class CoreProgress:
    """The progress callback (fraction -> bool) of a long computation of the core, and ``run``,
    which runs the computation. Under the GUI, the gui floor's progress dialog
    (set_progress_factory): ``run`` computes in a worker thread while the window stays painted;
    the dialog shows after 0.3 s and its Cancel (or Esc) makes the callback return False: the core
    stops with geopat.Cancelled, the recompute fails and the document keeps its previous shapes.
    Without one, FreeCAD's sequencer (Esc cancels where it is processed). Without the GUI it
    reports nothing and never cancels. What ``run`` computes must not touch document objects:
    read their properties before, write the results after."""

    STEPS = 100

    def __init__(self, title):
        self.title = title
        self.bar = self.dialog = None
        self.done = 0

    def __enter__(self):
        from .. import progress_factory

        if App.GuiUp:
            factory = progress_factory()
            if factory is not None:
                self.dialog = factory(self.title)
            else:
                self.bar = App.Base.ProgressIndicator()
                self.bar.start(self.title, self.STEPS)
        return self

    def __call__(self, fraction):
        if self.dialog is not None:
            return bool(self.dialog.step(fraction))
        if self.bar is None:
            return True
        try:
            while self.done < min(self.STEPS, int(fraction * self.STEPS)):
                self.bar.next(True)  # raises when the user pressed Esc
                self.done += 1
        except Exception:
            return False
        return True

    def run(self, fn):
        """fn(): off the main thread under the GUI's dialog, here otherwise."""
        if self.dialog is not None and hasattr(self.dialog, "run"):
            return self.dialog.run(fn)
        return fn()

    def __exit__(self, *exc):
        if self.dialog is not None:
            self.dialog.close()
        if self.bar is not None:
            self.bar.stop()
        return False


def computed(title, fn):
    """fn(progress) under a CoreProgress titled ``title``: off the main thread under the GUI (the
    window stays painted, Cancel stops it), here otherwise. fn must not touch document objects."""
    with CoreProgress(title) as progress:
        return progress.run(lambda: fn(progress))
