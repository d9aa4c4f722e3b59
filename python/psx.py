"""`import psx`: the short name of the package point_set_processing_ext (the same module object,
so its submodules, e.g. psx.ply, are there too)."""
import sys

import point_set_processing_ext
import point_set_processing_ext.ply  # noqa: F401  (psx.ply)

sys.modules[__name__] = point_set_processing_ext
