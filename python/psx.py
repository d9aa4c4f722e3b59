"""`import psx`: the short name of the module point_set_processing_ext."""
from point_set_processing_ext import *  # noqa: F401,F403
from point_set_processing_ext import __all__, __version__  # noqa: F401
