"""Registers the Geodesic Patterns workbench with FreeCAD's GUI."""

import FreeCADGui as Gui

from freecad.geodesic_patterns import icon, set_view_provider_restorer


def _give_view_provider(obj):
    """Objects of a document made without the GUI get their view providers when it opens."""
    from freecad.geodesic_patterns.gui import view_providers

    view_providers.give_view_provider(obj)


set_view_provider_restorer(_give_view_provider)


class GeodesicPatternsWorkbench(Gui.Workbench):
    MenuText = "Geodesic Patterns"
    ToolTip = "Clad freeform surfaces with straight planks along geodesics"
    Icon = icon("GeodesicPatterns")

    def Initialize(self):
        from freecad.geodesic_patterns.gui import commands

        commands.register()
        self.appendToolbar("Geodesic Patterns", commands.TOOLBAR)
        self.appendMenu("Geodesic Patterns", commands.MENU)

    def Activated(self):
        pass

    def Deactivated(self):
        pass

    def GetClassName(self):
        return "Gui::PythonWorkbench"


Gui.addWorkbench(GeodesicPatternsWorkbench())
