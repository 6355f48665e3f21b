<?xml version="1.0" encoding="UTF-8" standalone="no" ?>
<package format="1" xmlns="https://wiki.freecad.org/Package_Metadata">
  <name>Geodesic Patterns</name>
  <description>Clad freeform surfaces with straight planks: geodesic patterns, developable panels, unrolling and shop drawings.</description>
  <version>0.1.0</version>
  <date>2026-12-13</date>
  <maintainer email="dev@geodesic-patterns.invalid">Geodesic Patterns developers</maintainer>
  <license file="LICENSE">LGPL-2.1-or-later</license>
  <url type="repository" branch="main">https://example.invalid/geodesic-patterns</url>
  <icon>freecad/geodesic_patterns/Resources/icons/GeodesicPatterns.svg</icon>
  <content>
    <workbench>
      <classname>GeodesicPatternsWorkbench</classname>
      <subdirectory>./</subdirectory>
      <freecadmin>0.20.0</freecadmin>
      <pythonmin>3.8.0</pythonmin>
      <tag>architecture</tag>
      <tag>geodesic</tag>
      <tag>fabrication</tag>
    </workbench>
  </content>
</package>
