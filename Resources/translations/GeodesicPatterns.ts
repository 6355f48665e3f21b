<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1">
<context>
    <name>GeodesicPatterns</name>
    <message>
        <location filename="../../Workbench/freecad/geodesic_patterns/gui/commands.py" line="63"/>
        <source>close the open task panel first</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../Workbench/freecad/geodesic_patterns/gui/fabrication_panels.py" line="17"/>
        <source>Admissibility</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../Workbench/freecad/geodesic_patterns/gui/panels_panel.py" line="50"/>
        <source>Panels</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../Workbench/freecad/geodesic_patterns/gui/fabrication_panels.py" line="20"/>
        <source>Material</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../Workbench/freecad/geodesic_patterns/gui/fabrication_panels.py" line="20"/>
        <source>Thickness (0: the material&apos;s)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../Workbench/freecad/geodesic_patterns/gui/fabrication_panels.py" line="26"/>
        <source>every panel passes</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../Workbench/freecad/geodesic_patterns/gui/fabrication_panels.py" line="26"/>
        <source>panels fail</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../Workbench/freecad/geodesic_patterns/gui/fabrication_panels.py" line="38"/>
        <source>Failing:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../Workbench/freecad/geodesic_patterns/gui/fabrication_panels.py" line="43"/>
        <source>Nest on boards</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../Workbench/freecad/geodesic_patterns/gui/fabrication_panels.py" line="71"/>
        <source>Flat planks</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../Workbench/freecad/geodesic_patterns/gui/fabrication_panels.py" line="47"/>
        <source>Board</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../Workbench/freecad/geodesic_patterns/gui/fabrication_panels.py" line="47"/>
        <source>Board length</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../Workbench/freecad/geodesic_patterns/gui/fabrication_panels.py" line="47"/>
        <source>Board width</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../Workbench/freecad/geodesic_patterns/gui/fabrication_panels.py" line="47"/>
        <source>Kerf</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../Workbench/freecad/geodesic_patterns/gui/fabrication_panels.py" line="47"/>
        <source>Stock length (0: the board&apos;s)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../Workbench/freecad/geodesic_patterns/gui/fabrication_panels.py" line="47"/>
        <source>Joint stagger</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../Workbench/freecad/geodesic_patterns/gui/fabrication_panels.py" line="47"/>
        <source>Nest on outlines</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../Workbench/freecad/geodesic_patterns/gui/fabrication_panels.py" line="69"/>
        <source>Shop drawings</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../Workbench/freecad/geodesic_patterns/gui/fabrication_panels.py" line="72"/>
        <source>Project</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../Workbench/freecad/geodesic_patterns/gui/fabrication_panels.py" line="72"/>
        <source>Material (without an Admissibility)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../Workbench/freecad/geodesic_patterns/gui/fabrication_panels.py" line="72"/>
        <source>Sheet size</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../Workbench/freecad/geodesic_patterns/gui/fabrication_panels.py" line="93"/>
        <source>Gridshell laths</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../Workbench/freecad/geodesic_patterns/gui/fabrication_panels.py" line="95"/>
        <source>Web</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../Workbench/freecad/geodesic_patterns/gui/fabrication_panels.py" line="96"/>
        <source>Lath width</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../Workbench/freecad/geodesic_patterns/gui/fabrication_panels.py" line="118"/>
        <source>Export for the workshop</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../Workbench/freecad/geodesic_patterns/gui/fabrication_panels.py" line="124"/>
        <source>Object</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../Workbench/freecad/geodesic_patterns/gui/fabrication_panels.py" line="127"/>
        <source>Browse...</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../Workbench/freecad/geodesic_patterns/gui/fabrication_panels.py" line="135"/>
        <source>Folder</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../Workbench/freecad/geodesic_patterns/gui/fabrication_panels.py" line="146"/>
        <source>Folder for the workshop&apos;s files</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../Workbench/freecad/geodesic_patterns/gui/fabrication_panels.py" line="156"/>
        <source>Writes:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../Workbench/freecad/geodesic_patterns/gui/fabrication_panels.py" line="158"/>
        <source>%d exist already: you will be asked before they are replaced</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../Workbench/freecad/geodesic_patterns/gui/fabrication_panels.py" line="169"/>
        <source>Export for the workshop: choose a folder first</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../Workbench/freecad/geodesic_patterns/gui/geodesic_panel.py" line="12"/>
        <source>Geodesic</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../Workbench/freecad/geodesic_patterns/gui/geodesic_panel.py" line="14"/>
        <source>Angle to u direction</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../Workbench/freecad/geodesic_patterns/gui/geodesic_panel.py" line="14"/>
        <source>Length</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../Workbench/freecad/geodesic_patterns/gui/geodesic_panel.py" line="14"/>
        <source>Start point (u, v)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../Workbench/freecad/geodesic_patterns/gui/web_panel.py" line="11"/>
        <source>Mesh edge length (0: automatic)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../Workbench/freecad/geodesic_patterns/gui/panel_base.py" line="219"/>
        <source>Pick</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../Workbench/freecad/geodesic_patterns/gui/panel_base.py" line="222"/>
        <source>Click on the face in the 3D view to place this point</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../Workbench/freecad/geodesic_patterns/gui/panel_base.py" line="462"/>
        <source>Not computed: see the report view for the reason.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../Workbench/freecad/geodesic_patterns/gui/panel_base.py" line="488"/>
        <source>click on</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../Workbench/freecad/geodesic_patterns/gui/panels_panel.py" line="12"/>
        <source>Pattern</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../Workbench/freecad/geodesic_patterns/gui/pattern_panel.py" line="16"/>
        <source>Method</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../Workbench/freecad/geodesic_patterns/gui/panels_panel.py" line="13"/>
        <source>Panel width (0: the pattern&apos;s)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../Workbench/freecad/geodesic_patterns/gui/panels_panel.py" line="13"/>
        <source>Smallest ruling angle</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../Workbench/freecad/geodesic_patterns/gui/panels_panel.py" line="13"/>
        <source>Fitting tolerance</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../Workbench/freecad/geodesic_patterns/gui/panels_panel.py" line="13"/>
        <source>Cut at the border</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../Workbench/freecad/geodesic_patterns/gui/panels_panel.py" line="13"/>
        <source>Border rows</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../Workbench/freecad/geodesic_patterns/gui/panels_panel.py" line="48"/>
        <source>Unroll</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../Workbench/freecad/geodesic_patterns/gui/panels_panel.py" line="51"/>
        <source>Spacing (0: a quarter of the widest)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../Workbench/freecad/geodesic_patterns/gui/pattern_panel.py" line="14"/>
        <source>Geodesic pattern</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../Workbench/freecad/geodesic_patterns/gui/web_panel.py" line="11"/>
        <source>Width</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../Workbench/freecad/geodesic_patterns/gui/pattern_panel.py" line="16"/>
        <source>Angle to the source</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../Workbench/freecad/geodesic_patterns/gui/web_panel.py" line="11"/>
        <source>Source point (u, v)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../Workbench/freecad/geodesic_patterns/gui/web_panel.py" line="11"/>
        <source>Source direction</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../Workbench/freecad/geodesic_patterns/gui/pattern_panel.py" line="16"/>
        <source>Along the longest extent</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../Workbench/freecad/geodesic_patterns/gui/pattern_panel.py" line="16"/>
        <source>Tolerance</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../Workbench/freecad/geodesic_patterns/gui/pattern_panel.py" line="16"/>
        <source>Breakpoint alignment</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../Workbench/freecad/geodesic_patterns/gui/pattern_panel.py" line="16"/>
        <source>Level-set start</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../Workbench/freecad/geodesic_patterns/gui/pattern_panel.py" line="16"/>
        <source>Regularity weight</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../Workbench/freecad/geodesic_patterns/gui/pattern_panel.py" line="16"/>
        <source>Width weight</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../Workbench/freecad/geodesic_patterns/gui/web_panel.py" line="11"/>
        <source>Iterations</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../Workbench/freecad/geodesic_patterns/gui/preferences.py" line="25"/>
        <source>Mesh deflection (0: no limit)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../Workbench/freecad/geodesic_patterns/gui/preferences.py" line="25"/>
        <source>Plank material</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../Workbench/freecad/geodesic_patterns/gui/preferences.py" line="25"/>
        <source>Plank thickness (0: the material&apos;s)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../Workbench/freecad/geodesic_patterns/gui/preferences.py" line="25"/>
        <source>Board catalogue (JSON; empty: the bundled)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../Workbench/freecad/geodesic_patterns/gui/preferences.py" line="25"/>
        <source>Stock board</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../Workbench/freecad/geodesic_patterns/gui/preferences.py" line="25"/>
        <source>Drawing sheet</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../Workbench/freecad/geodesic_patterns/gui/shortest_panel.py" line="12"/>
        <source>Shortest geodesic</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../Workbench/freecad/geodesic_patterns/gui/shortest_panel.py" line="14"/>
        <source>Start (u, v)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../Workbench/freecad/geodesic_patterns/gui/shortest_panel.py" line="14"/>
        <source>End (u, v)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../Workbench/freecad/geodesic_patterns/gui/web_panel.py" line="9"/>
        <source>Geodesic web</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../Workbench/freecad/geodesic_patterns/gui/web_panel.py" line="11"/>
        <source>Families</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../Workbench/freecad/geodesic_patterns/gui/web_panel.py" line="11"/>
        <source>Crossing angle (0: automatic)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../Workbench/freecad/geodesic_patterns/gui/web_panel.py" line="11"/>
        <source>Angle weight</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../Workbench/freecad/geodesic_patterns/gui/view_providers.py" line="140"/>
        <source>Pattern: spacing off the width</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../Workbench/freecad/geodesic_patterns/gui/view_providers.py" line="181"/>
        <source>Planks: offset from the surface</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../Workbench/freecad/geodesic_patterns/gui/geodesic_panel.py" line="33"/>
        <source>Curvature analysis</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../Workbench/freecad/geodesic_patterns/gui/view_providers.py" line="295"/>
        <source>Gaussian curvature</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../Workbench/freecad/geodesic_patterns/gui/panel_base.py" line="293"/>
        <source>Aim</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../Workbench/freecad/geodesic_patterns/gui/panel_base.py" line="296"/>
        <source>Click on the face in the 3D view: the direction points there</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../Workbench/freecad/geodesic_patterns/gui/preferences.py" line="25"/>
        <source>Lengths in the panels&apos; results</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../Workbench/freecad/geodesic_patterns/gui/fabrication_panels.py" line="72"/>
        <source>Scale 1: (0: the smallest that fits)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../Workbench/freecad/geodesic_patterns/gui/preferences.py" line="25"/>
        <source>Drawing scale 1: (0: the smallest that fits)</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>GeodesicPatterns_Admissibility</name>
    <message>
        <location filename="../../Workbench/freecad/geodesic_patterns/gui/commands.py" line="347"/>
        <source>Admissibility</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../Workbench/freecad/geodesic_patterns/gui/commands.py" line="354"/>
        <source>Checks every panel against a material (strain, width limit, bending, shear): select a Panels object, then choose the material and thickness; the thesis&apos; Tab. 2 goes to a spreadsheet</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>GeodesicPatterns_Curvature</name>
    <message>
        <location filename="../../Workbench/freecad/geodesic_patterns/gui/commands.py" line="251"/>
        <source>Curvature analysis</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../Workbench/freecad/geodesic_patterns/gui/commands.py" line="252"/>
        <source>The Gaussian curvature of a face, shown on its tessellation from blue (saddles, K &lt; 0) through white to red (domes), with a colour bar in 1/m2: select a face, several faces or a mesh</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>GeodesicPatterns_ExampleRoof</name>
    <message>
        <location filename="../../Workbench/freecad/geodesic_patterns/gui/commands.py" line="89"/>
        <source>Example roof</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../Workbench/freecad/geodesic_patterns/gui/commands.py" line="84"/>
        <source>Adds the bundled example: a doubly curved B-spline roof, 40 m x 30 m</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>GeodesicPatterns_Export</name>
    <message>
        <location filename="../../Workbench/freecad/geodesic_patterns/gui/commands.py" line="485"/>
        <source>Export for the workshop</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../Workbench/freecad/geodesic_patterns/gui/commands.py" line="480"/>
        <source>Writes panels.dxf (CUT, MARK, TEXT; every board and piece named), schedule.csv and the shop drawings as PDF and SVG into a folder: select a Nesting object</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>GeodesicPatterns_Geodesic</name>
    <message>
        <location filename="../../Workbench/freecad/geodesic_patterns/gui/commands.py" line="114"/>
        <source>Geodesic</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../Workbench/freecad/geodesic_patterns/gui/commands.py" line="109"/>
        <source>Straightest geodesic on a face: select a face, several faces or a mesh (the click point is the start), then set the direction and length</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>GeodesicPatterns_GridshellLaths</name>
    <message>
        <location filename="../../Workbench/freecad/geodesic_patterns/gui/commands.py" line="403"/>
        <source>Gridshell laths</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../Workbench/freecad/geodesic_patterns/gui/commands.py" line="410"/>
        <source>The laths of a geodesic web, flat with their nodes marked, their lengths between nodes, node IDs and crossing angles (export them with Export for the workshop): select a GeodesicWeb object</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>GeodesicPatterns_MakeAdmissible</name>
    <message>
        <location filename="../../Workbench/freecad/geodesic_patterns/gui/commands.py" line="366"/>
        <source>Make admissible</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../Workbench/freecad/geodesic_patterns/gui/commands.py" line="361"/>
        <source>Narrows the pattern and its panels to the widest width every panel passes: select an Admissibility object</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>GeodesicPatterns_Nest</name>
    <message>
        <location filename="../../Workbench/freecad/geodesic_patterns/gui/commands.py" line="389"/>
        <source>Nest on boards</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../Workbench/freecad/geodesic_patterns/gui/commands.py" line="396"/>
        <source>Cuts the flat planks into stock-length pieces, joints staggered between neighbours, and places them onto boards or sheets of the stock catalogue (the one with the best yield unless you choose): select a FlatPanels object, then set the board, kerf, stock length and stagger</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>GeodesicPatterns_Panels</name>
    <message>
        <location filename="../../Workbench/freecad/geodesic_patterns/gui/commands.py" line="299"/>
        <source>Panels</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../Workbench/freecad/geodesic_patterns/gui/commands.py" line="306"/>
        <source>Developable planks along a geodesic pattern, as B-spline ruled faces coloured by their offset from the surface: select a geodesic pattern</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>GeodesicPatterns_Pattern</name>
    <message>
        <location filename="../../Workbench/freecad/geodesic_patterns/gui/commands.py" line="241"/>
        <source>Geodesic pattern</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../Workbench/freecad/geodesic_patterns/gui/commands.py" line="246"/>
        <source>A family of geodesics at the plank width on a face: select a face, several faces or a mesh (the click point is on the source geodesic), then choose the method and the width</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>GeodesicPatterns_ShopDrawings</name>
    <message>
        <location filename="../../Workbench/freecad/geodesic_patterns/gui/commands.py" line="422"/>
        <source>Shop drawings</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../Workbench/freecad/geodesic_patterns/gui/commands.py" line="417"/>
        <source>TechDraw sheets (A3) of the flat planks, each dimensioned with its ID and ruling marks, and a schedule sheet, kept up to date on every recompute: select a FlatPanels object</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>GeodesicPatterns_ShortestGeodesic</name>
    <message>
        <location filename="../../Workbench/freecad/geodesic_patterns/gui/commands.py" line="145"/>
        <source>Shortest geodesic</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../Workbench/freecad/geodesic_patterns/gui/commands.py" line="140"/>
        <source>Shortest geodesic between two points of a face: select a face, several faces or a mesh (the click point is the start; a selected vertex, if any, is the end), then pick the end on the face</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>GeodesicPatterns_Unroll</name>
    <message>
        <location filename="../../Workbench/freecad/geodesic_patterns/gui/commands.py" line="311"/>
        <source>Unroll</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../Workbench/freecad/geodesic_patterns/gui/commands.py" line="318"/>
        <source>The exact developments of the panels, side by side in the XY plane: select a Panels object</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>GeodesicPatterns_Web</name>
    <message>
        <location filename="../../Workbench/freecad/geodesic_patterns/gui/commands.py" line="261"/>
        <source>Geodesic web</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../../Workbench/freecad/geodesic_patterns/gui/commands.py" line="262"/>
        <source>Two or three families of geodesics crossing at a given angle (a gridshell&apos;s beams and joints): select a face, several faces or a mesh (the click point is on the first source geodesic)</source>
        <translation type="unfinished"></translation>
    </message>
</context>
</TS>
