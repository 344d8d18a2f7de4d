#!/usr/bin/env python3
"""Draws each glider shape with MuJoCo's renderer into docs/glider_<shape>.png.

Needs an OpenGL context: run it under Xvfb, from a checkout with a build (for the plugin):

    xvfb-run -a -s "-screen 0 1280x1024x24" .venv/bin/python models/meshes/render_shapes.py

The pictures add only a backdrop and lights to the shipped models (in an mjSpec copy); the
glider is drawn as the viewers draw it (geom groups 0-2), from a three-quarter view ahead of
the left wing and above.
"""
import os
import sys

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
REPO = os.path.dirname(os.path.dirname(HERE))
sys.path.insert(0, os.path.join(REPO, "python"))

import glidersim  # noqa: E402  (registers the plugin)
import mujoco  # noqa: E402

# shape: (model, camera distance, lookat x) chosen so the glider fills the frame
PICTURES = {
    "slocum": ("slocum_paper/slocum_paper.xml", 1.75, -0.08),
    "seaglider": ("seaglider/seaglider.xml", 2.6, -0.35),
    "seawing": ("seawing/seawing.xml", 2.0, -0.18),
}
WIDTH, HEIGHT = 1200, 800


def scene_of(path):
    spec = mujoco.MjSpec.from_file(path)
    # a pale sea-water gradient behind the glider, and two soft lights
    spec.add_texture(name="backdrop", type=mujoco.mjtTexture.mjTEXTURE_SKYBOX,
                     builtin=mujoco.mjtBuiltin.mjBUILTIN_GRADIENT,
                     rgb1=[0.86, 0.93, 0.97], rgb2=[0.55, 0.72, 0.82], width=512, height=512)
    spec.worldbody.add_light(name="key", pos=[2, 3, 4], dir=[-0.4, -0.6, -0.7],
                             diffuse=[0.6, 0.6, 0.6])
    spec.worldbody.add_light(name="fill", pos=[-3, -2, 1], dir=[0.7, 0.4, -0.2],
                             diffuse=[0.3, 0.3, 0.32])
    spec.visual.global_.offwidth = WIDTH
    spec.visual.global_.offheight = HEIGHT
    spec.visual.headlight.ambient = [0.35, 0.35, 0.35]
    spec.visual.headlight.diffuse = [0.35, 0.35, 0.35]
    spec.visual.quality.shadowsize = 4096
    return spec.compile()


def render(shape, out_dir):
    rel, distance, lookat_x = PICTURES[shape]
    model = scene_of(os.path.join(REPO, "models", rel))
    data = mujoco.MjData(model)
    if model.nkey:
        mujoco.mj_resetDataKeyframe(model, data, 0)
    mujoco.mj_forward(model, data)
    camera = mujoco.MjvCamera()
    camera.type = mujoco.mjtCamera.mjCAMERA_FREE
    camera.lookat[:] = [lookat_x, 0.0, 0.02]
    camera.distance = distance
    camera.azimuth = 135.0  # ahead of the left (port) wing
    camera.elevation = -22.0
    option = mujoco.MjvOption()  # groups 0-2, as the viewers open
    with mujoco.Renderer(model, HEIGHT, WIDTH) as renderer:
        renderer.update_scene(data, camera, option)
        pixels = renderer.render()
    path = os.path.join(out_dir, f"glider_{shape}.png")
    write_png(path, pixels)
    return path


def write_png(path, pixels):
    """An 8-bit RGB PNG (zlib only, so no imaging package is needed)."""
    import struct
    import zlib
    h, w, _ = pixels.shape
    raw = b"".join(b"\x00" + np.ascontiguousarray(pixels[y]).tobytes() for y in range(h))

    def chunk(kind, body):
        return (struct.pack(">I", len(body)) + kind + body
                + struct.pack(">I", zlib.crc32(kind + body) & 0xFFFFFFFF))
    png = (b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", struct.pack(">IIBBBBB", w, h, 8, 2, 0, 0, 0))
           + chunk(b"IDAT", zlib.compress(raw, 9)) + chunk(b"IEND", b""))
    with open(path, "wb") as f:
        f.write(png)


def main():
    out_dir = os.path.join(REPO, "docs")
    for shape in (sys.argv[1:] or PICTURES):
        print(render(shape, out_dir))


if __name__ == "__main__":
    main()
