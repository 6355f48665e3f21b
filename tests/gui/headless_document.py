"""Makes a document without the GUI (run by freecadcmd, as a user's script would) for the GUI
smoke test to open: its objects must get the workbench's view providers there."""

import os

import FreeCAD as App

from freecad.geodesic_patterns import api

path = os.environ["GEOPAT_HEADLESS_DOC"]
doc = App.newDocument("Headless")
roof = api.make_example_roof(doc)
pattern = api.make_pattern(roof, "Face1", width=3000.0, method="parallel transport")
panels = api.make_panels(pattern)
doc.recompute()
assert all("Invalid" not in o.State for o in doc.Objects), [(o.Name, o.State) for o in doc.Objects]
doc.saveAs(path)
