"""Scripted glider runs on MuJoCo's Python bindings with the glider.hydro plugin.

Importing the package loads the plugin library into `mujoco` exactly once.
"""
import os

import mujoco

_REPO = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
_loaded = False


def plugin_path():
    """Path of the plugin library: $GLIDER_PLUGIN, else the one in build/lib."""
    return os.environ.get("GLIDER_PLUGIN") or os.path.join(_REPO, "build", "lib",
                                                           "libglider_plugin.so")


def load_plugin():
    """Loads glider.hydro into mujoco once per process (a second load would be fatal)."""
    global _loaded
    if _loaded:
        return
    path = plugin_path()
    if not os.path.isfile(path):
        raise FileNotFoundError(f"glider plugin library not found: {path} "
                                "(run scripts/setup.sh, or set GLIDER_PLUGIN)")
    mujoco.mj_loadPluginLibrary(path)
    _loaded = True


def load_model(path):
    """Compiles an MJCF file with the plugin loaded; errors name the file."""
    load_plugin()
    if not os.path.isfile(path):
        raise FileNotFoundError(f"{path}: cannot open model file")
    try:
        return mujoco.MjModel.from_xml_path(path)
    except ValueError as e:
        raise ValueError(f"{path}: {e}") from None


def repo_path(*parts):
    """Absolute path of a file in the repository."""
    return os.path.join(_REPO, *parts)


def data_path(*parts):
    """Absolute path of shipped data (models/, maps/, missions/), in a checkout or installed."""
    return os.path.join(_REPO, *parts)


load_plugin()

from glidersim.flight import Flight, FlightError, run_columns  # noqa: E402,F401
