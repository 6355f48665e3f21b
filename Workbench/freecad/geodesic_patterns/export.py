"""Old path of the workshop files: the module now lives in compute/export.py (kept so that
scripts and saved documents that name this path keep working; it is the same module)."""

import sys

from .compute import export as _module

sys.modules[__name__] = _module
