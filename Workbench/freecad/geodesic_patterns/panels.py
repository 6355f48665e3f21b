"""Old path of panels (headless): the module now lives in compute/panels.py (kept so that
scripts and saved documents that name this path keep working; it is the same module)."""

import sys

from .compute import panels as _module

sys.modules[__name__] = _module
