"""Old path of export: see legacy.py."""

from .legacy import alias

alias(__name__)
