"""Old path of the workshop module, since split into outlines, nesting and workshop: see legacy.py."""

from ..legacy import alias

alias(__name__)
