"""Registers the Geodesic Patterns workbench with FreeCAD's GUI."""

import FreeCADGui as Gui

from freecad.geodesic_patterns import icon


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
