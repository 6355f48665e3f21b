"""Old path of panels: see legacy.py."""

from .legacy import alias

alias(__name__)
