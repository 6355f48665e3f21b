"""Old path of fabrication: see legacy.py."""

from .legacy import alias

alias(__name__)
