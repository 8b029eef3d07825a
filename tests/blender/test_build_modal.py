"""Build from Blender as an artist runs it: Blender with a window (under Xvfb), the Build
operator invoked from the window, running modally (progress in the status bar, the window
responsive). First a 100k-strand build cancelled with Esc (a real key press from xdotool): coif is
stopped and nothing is imported; then a small build that runs until coif finishes and imports the
hair. Exits 0 when both behaved.

xvfb-run -a blender --factory-startup --python-exit-code 1 --python tests/blender/test_build_modal.py --
    --addon-dir src/blender --coif build/bin/coif --project P.coif --work DIR
"""

import os
import shutil
import struct
import subprocess
import sys
import time

import addon_utils
import bpy

sys.path.insert(0, os.path.dirname(__file__))
from blender_test import args, clear_scene  # noqa: E402

A = args({"--coif": {"required": True}, "--project": {"required": True}, "--work": {"required": True}})
STATE = {"start": None, "ticks": 0, "phase": "cancel"}


def finish(ok, message):
    print(("ok: " if ok else "FAIL: ") + message, flush=True)
    sys.stdout.flush()
    os._exit(0 if ok else 1)


def window_override():
    win = bpy.context.window_manager.windows[0]
    area = next(a for a in win.screen.areas if a.type == "VIEW_3D")
    return dict(window=win, screen=win.screen, area=area,
                region=next(r for r in area.regions if r.type == "WINDOW"))


def start():
    sys.path.insert(0, os.path.abspath(A.addon_dir))
    addon_utils.enable("coif_hair", default_set=True)
    bpy.context.preferences.addons["coif_hair"].preferences.coif_binary = os.path.abspath(A.coif)
    clear_scene()
    proj_dir = os.path.join(A.work, "project")
    shutil.rmtree(proj_dir, ignore_errors=True)
    shutil.copytree(os.path.dirname(os.path.abspath(A.project)), proj_dir,
                    ignore=shutil.ignore_patterns("reference", "*.hair*", "*.ply"))
    STATE["project"] = os.path.join(proj_dir, os.path.basename(A.project))
    invoke(100000)
    return None


def invoke(strands):
    with bpy.context.temp_override(**window_override()):
        result = bpy.ops.coif.build("INVOKE_DEFAULT", filepath=STATE["project"], strands=strands)
    if result != {"RUNNING_MODAL"}:
        finish(False, f"the build runs modally in a window (got {result})")
    print(f"ok: the {strands}-strand build runs modally", flush=True)
    STATE["start"] = time.time()


def coif_running():
    out = os.path.splitext(STATE["project"])[0] + ".blender.hair"
    return subprocess.run(["pgrep", "-f", out], capture_output=True).returncode == 0


def poll():
    STATE["ticks"] += 1  # the window keeps handling events while coif runs
    if STATE["start"] is None:
        return 0.1
    hair = [o for o in bpy.data.objects if o.type == "CURVES"]
    if STATE["phase"] == "cancel":
        if "esc" not in STATE:
            # Esc once coif is seen running, so Esc is what stops it (twice: a fresh user
            # folder first shows the splash screen).
            if coif_running():
                STATE["esc"] = subprocess.Popen(
                    ["bash", "-c", "W=$(xdotool search --onlyvisible --name Blender | head -1); "
                     "xdotool mousemove --window $W 500 400 key Escape sleep 0.5 key Escape"])
                STATE["esc_at"] = time.time()
            elif time.time() - STATE["start"] > 20:
                finish(False, "coif build is not running 20 s after Build")
            return 0.1
        if STATE["esc"].poll() is None or time.time() - STATE["esc_at"] < 3.0:
            return 0.1
        if hair or coif_running():
            finish(False, f"Esc stops the build (hair objects {len(hair)}, coif still running "
                   f"{coif_running()})")
        print("ok: Esc stopped coif and imported nothing", flush=True)
        STATE["phase"] = "build"
        invoke(400)
        return 0.1
    if hair:
        n = len(hair[0].data.curves)
        out = os.path.splitext(STATE["project"])[0] + ".blender.hair"
        with open(out, "rb") as f:
            built = struct.unpack("<I", f.read(8)[4:8])[0]  # the build's strand count
        ok = n == built and 0 < n <= 400 and hair[0].data.surface is not None
        finish(ok and STATE["ticks"] > 3,
               f"the modal build imported {n} strands on a surface; the UI ran {STATE['ticks']} "
               "timer ticks meanwhile")
    if time.time() - STATE["start"] > 240:
        finish(False, "the modal build did not finish in 240 s")
    return 0.1


bpy.app.timers.register(start, first_interval=1.0)
bpy.app.timers.register(poll, first_interval=1.5)
