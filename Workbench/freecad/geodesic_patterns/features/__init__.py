"""Parametric document objects (Part::FeaturePython proxies) of the workbench."""
