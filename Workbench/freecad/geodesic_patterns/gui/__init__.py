"""GUI parts of the workbench: commands and task panels (imported only when the GUI is up)."""
