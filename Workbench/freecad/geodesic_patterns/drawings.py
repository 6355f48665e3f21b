"""Old path of shop drawings (document objects): the module now lives in features/drawings.py (kept so that
scripts and saved documents that name this path keep working; it is the same module)."""

import sys

from .features import drawings as _module

sys.modules[__name__] = _module
