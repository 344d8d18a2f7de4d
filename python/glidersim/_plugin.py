"""MuJoCo's `mujoco.plugins` entry point: `import mujoco` calls register() in any environment
glidersim is pip-installed in, so MuJoCo's own viewer, Studio and scripts find glider.hydro
without importing glidersim. It runs while `mujoco` is still importing, so it loads the library
with ctypes, as MuJoCo loads the plugins of its own plugin/ folder."""
import ctypes
import os

from glidersim import locations

_handle = None


def register():
    global _handle
    path = os.environ.get("GLIDER_PLUGIN") or locations.library("libglider_plugin.so")
    if _handle is None and os.path.isfile(path):
        _handle = ctypes.CDLL(path)  # registers on load (a copy loaded before is left alone)
