"""What keeps documents and scripts of earlier versions working, in one place. Nothing of the
workbench's own floors imports it: only the old module paths themselves (each a line calling
``alias``) and the GUI's start (init_gui.py calls ``hand_over_view_providers``).

* **Old module paths.** 0.1.0 kept its modules at the package top (``panels``, ``fabrication``,
  ``export``, ``examples``, ``drawings``); compute/export.py was then split into
  compute/outlines.py, compute/nesting.py and compute/workshop.py. Each old path is the module
  that replaced it (or, for ``export``, the three merged), so that saved documents, which name
  proxies by module and class, and scripts keep working.
* **View providers of 0.1.0 documents.** They are named under ``features.<module>``; they live
  in gui/view_providers.py. Only a GUI restoring such a document asks for them.
"""

import sys
import types

PACKAGE = __name__.rsplit(".", 1)[0]

# the names the split gave a public spelling (old name in export -> new name)
RENAMED = {
    "_clip": "clip",
    "_clip_segment": "clip_segment",
    "_on_plank": "on_plank",
    "_along_plank": "along_plank",
    "_row_extents": "row_extents",
}

# features.<module> -> the view providers 0.1.0 documents name under it
SAVED_VIEW_PROVIDERS = {
    "features.geodesic": ("ViewProviderEdgeFeature", "ViewProviderGeodesic"),
    "features.nesting": ("ViewProviderNesting",),
    "features.panels": ("ViewProviderPanels", "ViewProviderFlatPanels"),
    "features.pattern": ("ViewProviderGeodesicPattern",),
    "features.shortest": ("ViewProviderShortestGeodesic",),
    "features.web": ("ViewProviderGeodesicWeb",),
}


def _modules(rel):
    """The modules an old path now is (imported here, not before: an old path may never be asked)."""
    if rel == "panels":
        from .compute import panels

        return (panels,)
    if rel == "fabrication":
        from .compute import fabrication

        return (fabrication,)
    if rel == "examples":
        from .compute import examples

        return (examples,)
    if rel == "drawings":
        from .features import drawings

        return (drawings,)
    if rel in ("export", "compute.export"):
        from .compute import nesting, outlines, workshop

        return (outlines, nesting, workshop)
    raise KeyError(rel)


def alias(old_name):
    """Makes the module ``old_name`` (a full name, the old path's __name__) what it now is."""
    rel = old_name[len(PACKAGE) + 1 :]
    targets = _modules(rel)
    if len(targets) == 1:
        sys.modules[old_name] = targets[0]
        return targets[0]
    merged = types.ModuleType(old_name, "Old path: the modules %s, merged." % ", ".join(m.__name__ for m in targets))
    for module in targets:
        merged.__dict__.update({k: v for k, v in vars(module).items() if not k.startswith("__")})
    for old, new in RENAMED.items():
        merged.__dict__[old] = merged.__dict__[new]
    sys.modules[old_name] = merged
    return merged


def _view_provider_getter(module_name, names):
    def __getattr__(name):
        if name in names:
            from .gui import view_providers

            return getattr(view_providers, name)
        raise AttributeError("module %r has no attribute %r" % (module_name, name))

    return __getattr__


def hand_over_view_providers():
    """Lets FreeCAD's GUI find the view providers 0.1.0 documents name under features.<module>."""
    from .features import geodesic, nesting, panels, pattern, shortest, web

    for module in (geodesic, nesting, panels, pattern, shortest, web):
        names = SAVED_VIEW_PROVIDERS[module.__name__[len(PACKAGE) + 1 :]]
        module.__getattr__ = _view_provider_getter(module.__name__, names)
