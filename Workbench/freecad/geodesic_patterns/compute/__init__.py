"""Headless computation of the workbench: Part, Mesh and geopat only, no document objects."""
