"""Where glidersim's libraries, programs and data are, installed or in a checkout.

Installed (pip), the package carries the CMake install tree: lib/ (plugin, C interface),
bin/ (glider-run, glider-viewer, glider-check), share/glidersim/ (models, maps, missions). In
a checkout the same tree is its build folder: build/ or $GLIDER_BUILD_DIR. This module imports
nothing heavy, so MuJoCo's plugin entry point can use it while `mujoco` is still importing.
"""
import os

_PACKAGE = os.path.dirname(os.path.abspath(__file__))
_REPO = os.path.dirname(os.path.dirname(_PACKAGE))


def installed():
    """True when this package carries its own libraries (a pip install)."""
    return os.path.isdir(os.path.join(_PACKAGE, "lib"))


def prefix():
    """The tree with lib/, bin/ and share/glidersim/."""
    if installed():
        return _PACKAGE
    return os.environ.get("GLIDER_BUILD_DIR") or os.path.join(_REPO, "build")


def library(name):
    return os.path.join(prefix(), "lib", name)


def program(name):
    return os.path.join(prefix(), "bin", name)


def repo_path(*parts):
    """Absolute path of a file in the checkout this package lives in (tests, scripts)."""
    return os.path.join(_REPO, *parts)


def data_path(*parts):
    """Absolute path of shipped data (models/, maps/, missions/), installed or in a checkout."""
    if installed():
        return os.path.join(_PACKAGE, "share", "glidersim", *parts)
    return os.path.join(_REPO, *parts)


def built_mujoco_version():
    """The MuJoCo version the libraries were built against ("" if not recorded)."""
    try:
        with open(os.path.join(prefix(), "share", "glidersim", "mujoco-version")) as f:
            return f.read().strip()
    except OSError:
        return ""


def resolve_model(arg):
    """A model given on a command line or to load_model: the file if it exists, else a shipped
    glider (models/NAME/NAME.xml) or scene (models/scenes/NAME.xml), else `arg` unchanged."""
    arg = os.fspath(arg)
    if os.path.exists(arg) or os.sep in arg:
        return arg
    for candidate in (data_path("models", arg, arg + ".xml"),
                      data_path("models", "scenes", arg + ".xml")):
        if os.path.isfile(candidate):
            return candidate
    return arg
