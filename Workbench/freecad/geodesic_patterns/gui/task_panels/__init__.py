"""The task panels of the workbench's commands (FreeCAD's task dialogs, with OK and Cancel): rows
bound to a document object's properties (base.py), one module a family of objects. "Panel" here
is FreeCAD's task panel; the Panels object (the planks) has its own, in planks.py."""
