"""Old path of drawings: see legacy.py."""

from .legacy import alias

alias(__name__)
