"""Old path of materials and admissibility: the module now lives in compute/fabrication.py (kept so that
scripts and saved documents that name this path keep working; it is the same module)."""

import sys

from .compute import fabrication as _module

sys.modules[__name__] = _module
