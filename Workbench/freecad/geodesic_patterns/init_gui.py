"""Registers the Geodesic Patterns workbench with FreeCAD's GUI."""

import os

import FreeCADGui as Gui

from freecad.geodesic_patterns import RESOURCES, icon, legacy, set_progress_factory, set_view_provider_restorer

# the workbench's translations (Resources/translations/GeodesicPatterns_<language>.qm, made from
# the template GeodesicPatterns.ts by `make ts` and lrelease)
Gui.addLanguagePath(os.path.join(RESOURCES, "translations"))
Gui.updateLocale()


def _give_view_provider(obj):
    """Objects of a document made without the GUI get their view providers when it opens."""
    from freecad.geodesic_patterns.gui import view_providers

    view_providers.give_view_provider(obj)


set_view_provider_restorer(_give_view_provider)

# documents saved by 0.1.0 name their view providers under features.<module>
legacy.hand_over_view_providers()


def _progress_dialog(title):
    """The core's long computations show a progress dialog that keeps the window alive."""
    from freecad.geodesic_patterns.gui import progress

    return progress.ProgressDialog(title)


set_progress_factory(_progress_dialog)


class GeodesicPatternsWorkbench(Gui.Workbench):
    MenuText = "Geodesic Patterns"
    ToolTip = "Clad freeform surfaces with straight planks along geodesics"
    Icon = icon("GeodesicPatterns")

    def Initialize(self):
        from freecad.geodesic_patterns.gui import commands

        commands.register()
        from freecad.geodesic_patterns.gui import preferences

        preferences.register()
        self.appendToolbar("Geodesic Patterns", commands.TOOLBAR)
        self.appendMenu("Geodesic Patterns", commands.MENU)

    def Activated(self):
        pass

    def Deactivated(self):
        pass

    def GetClassName(self):
        return "Gui::PythonWorkbench"


Gui.addWorkbench(GeodesicPatternsWorkbench())
