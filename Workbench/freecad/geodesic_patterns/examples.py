"""Old path of the example surfaces: the module now lives in compute/examples.py (kept so that
scripts and saved documents that name this path keep working; it is the same module)."""

import sys

from .compute import examples as _module

sys.modules[__name__] = _module
