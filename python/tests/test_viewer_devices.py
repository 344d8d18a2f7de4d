"""Pilot input devices in glider-viewer under Xvfb: the emulated Falcon (our driver on the
emulated USB device: firmware upload, homing, the 1 kHz loop) flies the glider, an unplug hands
over to the keyboard, force feedback reaches the grip, and absent devices are clear errors."""
import csv
import json
import os
import random
import subprocess

import pytest

import glidersim

# GLIDER_BIN_DIR runs the tests against another build directory's binaries (default build/bin)
BIN_DIR = os.environ.get("GLIDER_BIN_DIR", glidersim.repo_path("build", "bin"))
VIEWER = os.path.join(BIN_DIR, "glider-viewer")
SLOCUM = glidersim.repo_path("models", "slocum_paper", "slocum_paper.xml")
SEAFLOOR = glidersim.repo_path("models", "scenes", "slocum_paper_seafloor_flat.xml")
needs_display = pytest.mark.skipif(not os.environ.get("DISPLAY"),
                                   reason="needs an X display (run under xvfb-run)")

# grip held down (y: the bladder heavier) and pushed in (z: the mass forward, nose down)
DIVE = "t,x,y,z\n0,0,-0.025,0.100\n"


def run(tmp_path, model, frames, *args, script=()):
    layout = tmp_path / "layout.json"
    script_file = tmp_path / "events.script"
    script_file.write_text("\n".join([*script, f"{frames - 1} layout {layout}"]) + "\n")
    log = tmp_path / "flight.csv"
    r = subprocess.run([VIEWER, model, "--frames", str(frames), "--steps-per-frame", "100",
                        "--log", str(log), "--script", str(script_file),
                        "--screenshot", str(tmp_path / "shot.png"), *args],
                       capture_output=True, text=True, timeout=300)
    assert r.returncode == 0, r.stderr
    with open(log) as f:
        rows = [{k: float(v) for k, v in row.items()} for row in csv.DictReader(f)]
    return rows, json.loads(layout.read_text())


def synthetic_firmware(path):
    """a stand-in image in the boot loader's format (key 0x08AA first); not Novint's firmware"""
    rng = random.Random(7)
    path.write_bytes(bytes([0xAA, 0x08]) + bytes(rng.randrange(256) for _ in range(4094)))


@needs_display
def test_emulated_falcon_from_cold_flies_a_dive(tmp_path):
    # a cold Falcon: the driver uploads the firmware, then the pilot homes the grip (pull it out,
    # push it in) and holds it down and in
    firmware = tmp_path / "firmware.bin"
    synthetic_firmware(firmware)
    grip = tmp_path / "grip.csv"
    grip.write_text("t,x,y,z\n0,0,0,0.125\n2.0,0,0,0.125\n2.6,0,0,0.178\n3.2,0,0,0.125\n"
                    "3.6,0,-0.025,0.100\n")
    rows, layout = run(tmp_path, SLOCUM, 150, "--device", "falcon-emulator", "--grip-script",
                       str(grip), "--firmware", str(firmware))
    # the device the pilot chose, not the driver's own name for it
    assert layout["device"] == "falcon-emulator"
    assert rows[0]["bladder_cc"] == 0  # nothing moves before homing
    last = rows[-30:]
    assert all(r["bladder_cc"] < -150 and r["pitch_deg"] < -20 for r in last)
    assert last[-1]["depth"] > last[0]["depth"] + 10


@needs_display
def test_falcon_centre_button_pauses(tmp_path):
    grip = tmp_path / "grip.csv"
    # the centre button (bit 0x4) pressed for 0.2 s after a second
    grip.write_text("t,x,y,z,buttons\n0,0,0,0.125,0\n1.0,0,0,0.125,4\n1.2,0,0,0.125,0\n")
    rows, layout = run(tmp_path, SLOCUM, 120, "--device", "falcon-emulator", "--grip-script",
                       str(grip))
    assert 0 < layout["time"] < 119  # it stopped on the way (every frame is 1 s otherwise)
    assert rows[-1]["t"] <= layout["time"]


@needs_display
def test_unplugged_falcon_hands_over_to_the_keyboard(tmp_path):
    grip = tmp_path / "grip.csv"
    grip.write_text(DIVE)
    climb = ["120 key PAGE_UP"] * 12 + ["120 key DOWN"] * 20
    rows, layout = run(tmp_path, SLOCUM, 160, "--device", "falcon-emulator", "--grip-script",
                       str(grip), "--emulator-unplug-ms", "2500", script=climb)
    assert "falcon-emulator not connected (unplugged" in layout["device"]
    assert layout["device"].endswith("keyboard")
    dive = [r for r in rows if 20 < r["t"] < 100]
    assert dive and all(r["bladder_cc"] < -150 for r in dive)  # the Falcon flew this part
    # the keys took over from where the Falcon left the set points, and the flight went on
    end = rows[-1]
    assert end["t"] == pytest.approx(160) and end["bladder_cc"] > 50


@needs_display
def test_force_feedback_reaches_the_grip_on_the_seafloor(tmp_path):
    grip = tmp_path / "grip.csv"
    grip.write_text(DIVE)
    rows, felt = run(tmp_path, SEAFLOOR, 120, "--device", "falcon-emulator", "--grip-script",
                     str(grip), "--force-feedback")
    assert max(r["depth"] for r in rows) > 28  # down on the seabed (30 m)
    assert 0.3 < felt["force_n"][1] <= 4.0  # pushed up through the grip, within the cap
    _, numb = run(tmp_path, SEAFLOOR, 120, "--device", "falcon-emulator", "--grip-script",
                  str(grip))
    assert numb["force_n"] == [0, 0, 0]  # off by default


def test_absent_and_bad_devices_are_clear_errors(tmp_path):
    def fails(*args):
        r = subprocess.run([VIEWER, SLOCUM, "--frames", "2", *args], capture_output=True,
                           text=True, timeout=60)
        assert r.returncode == 2, r.stderr
        return r.stderr

    bad = tmp_path / "grip.csv"
    bad.write_text("t,x,y,z\n0,0,0,0.125\n1,0,oops,0.1\n")
    assert "grip.csv:3" in fails("--device", "falcon-emulator", "--grip-script", str(bad))
    assert "--grip-script and --emulator-unplug-ms need --device falcon-emulator" in fails(
        "--grip-script", str(bad))
    if os.environ.get("DISPLAY"):
        # no Falcon on this machine's USB: libusb answers, the driver names what is missing
        msg = fails("--device", "falcon")
        assert msg.startswith("glider-viewer: falcon: ") and "0403:cb48" in msg.lower()
        assert "no gamepad" in fails("--device", "gamepad")
        assert "spacenavd" in fails("--device", "spacemouse")
        grip = tmp_path / "ok.csv"
        grip.write_text(DIVE)
        missing = tmp_path / "missing.bin"
        assert "missing.bin" in fails("--device", "falcon-emulator", "--grip-script", str(grip),
                                      "--firmware", str(missing))
