"""MuJoCo 4.1.0's desktop renderer (mujoco/rendering/filament/renderer.py) imports
collections.abc.Buffer, which Python has only from 3.12, though the wheels claim Python >= 3.11:
on our 3.11 venv the desktop Studio cannot even start. Until MuJoCo fixes that, give 3.11 an
ABC of that name that knows the buffer types Studio hands the renderer (numpy arrays and the
builtin byte buffers); on 3.12 and later this does nothing."""
import abc
import array
import collections.abc

import numpy as np


class Buffer(abc.ABC):
    """Stands in for collections.abc.Buffer (PEP 688) on Python 3.11."""


def install():
    if hasattr(collections.abc, "Buffer"):
        return
    for cls in (bytes, bytearray, memoryview, array.array, np.ndarray):
        Buffer.register(cls)
    collections.abc.Buffer = Buffer
