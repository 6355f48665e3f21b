"""Old path of examples: see legacy.py."""

from .legacy import alias

alias(__name__)
