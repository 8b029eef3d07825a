"""Blender's Comb brush combs the imported hair: Blender with a window (under Xvfb), the build
imported, Sculpt mode on the hair with the Comb tool, and one stroke across the hair from the
front made by real X mouse events (xdotool), as an artist's mouse makes them. Points under the
brush move, every root stays where it grew (on the head), and strands keep their lengths.

xvfb-run -a blender --factory-startup --python-exit-code 1 --python tests/blender/test_comb.py --
    --addon-dir src/blender --hair X.hair [--screenshot SHOT.png]
"""

import math
import os
import subprocess
import sys

import bpy
import numpy as np
from bpy_extras.view3d_utils import location_3d_to_region_2d
from mathutils import Euler, Vector

sys.path.insert(0, os.path.dirname(__file__))
from blender_test import FAILURES, args, check, clear_scene, register_addon  # noqa: E402

A = args({"--hair": {"required": True}, "--screenshot": {"default": ""}})
STATE = {}


def positions(curves):
    p = np.empty(3 * len(curves.points), np.float32)
    curves.position_data.foreach_get("vector", p)
    return p.reshape(-1, 3)


def lengths(p, off):
    seg = np.linalg.norm(np.diff(p, axis=0), axis=1)
    seg[off[1:-1] - 1] = 0  # no segment between the end of one strand and the next root
    return np.add.reduceat(np.append(seg, 0), off[:-1])


def done():
    print(f"{len(FAILURES)} check(s) failed" if FAILURES else "all checks passed", flush=True)
    os._exit(1 if FAILURES else 0)


def setup():
    register_addon(A.addon_dir)
    clear_scene()
    bpy.ops.import_scene.coif_hair(filepath=A.hair)
    hair = next(o for o in bpy.data.objects if o.type == "CURVES")
    c = hair.data
    off = np.empty(len(c.curves) + 1, np.int32)
    c.curve_offset_data.foreach_get("value", off)
    win = bpy.context.window_manager.windows[0]
    area = max((a for a in win.screen.areas if a.type == "VIEW_3D"), key=lambda a: a.width * a.height)
    region = next(r for r in area.regions if r.type == "WINDOW")
    with bpy.context.temp_override(window=win, screen=win.screen, area=area, region=region,
                                   active_object=hair, object=hair):
        bpy.context.view_layer.objects.active = hair
        hair.select_set(True)
        bpy.ops.object.mode_set(mode="SCULPT_CURVES")
        bpy.ops.wm.tool_set_by_id(name="builtin_brush.comb")
    brush = bpy.context.tool_settings.curves_sculpt.brush
    check(brush is not None and brush.curves_sculpt_tool == "COMB", "the Comb brush is active",
          brush and brush.curves_sculpt_tool)
    brush.size = 80
    brush.strength = 1.0
    bpy.context.tool_settings.unified_paint_settings.size = 80
    # Look at the face, framing the hair (set directly: view operators need a redraw to land).
    before = positions(c)
    rv3d = area.spaces.active.region_3d
    rv3d.view_perspective = "ORTHO"
    rv3d.view_rotation = Euler((math.pi / 2, 0.0, 0.0)).to_quaternion()
    rv3d.view_location = Vector(((before.min(0) + before.max(0)) / 2).tolist())
    rv3d.view_distance = 0.5
    STATE.update(hair=hair, off=off, before=before, win=win, area=area, region=region)


def start_stroke():
    """A sideways stroke across the whole width of the hair at the height of the bangs, sent as X
    events by xdotool (window coordinates from the top left; Blender's are from the bottom left)."""
    region, before, win = STATE["region"], STATE["before"], STATE["win"]
    rv3d = STATE["area"].spaces.active.region_3d
    lo, hi = before.min(0), before.max(0)
    z = float(hi[2] - 0.2 * (hi[2] - lo[2]))
    a = location_3d_to_region_2d(region, rv3d, Vector((float(lo[0]) - 0.02, float(lo[1]), z)))
    b = location_3d_to_region_2d(region, rv3d, Vector((float(hi[0]) + 0.02, float(lo[1]), z)))
    pts = [a.lerp(b, i / 30) for i in range(31)]
    xy = [(int(region.x + p.x), int(win.height - (region.y + p.y))) for p in pts]
    moves = " ".join(f"mousemove --window $W {x} {y} sleep 0.03" for x, y in xy[1:])
    # Escape first: a fresh user folder opens Blender with the Quick Setup splash over the view.
    script = ("W=$(xdotool search --onlyvisible --name Blender | head -1); "
              f"xdotool mousemove --window $W {xy[0][0]} {xy[0][1]} key Escape sleep 0.5; "
              f"xdotool mousemove --window $W {xy[0][0]} {xy[0][1]} sleep 0.3 mousedown 1 sleep 0.1 "
              f"{moves} sleep 0.1 mouseup 1 sleep 0.5")
    if A.screenshot:  # the window after the stroke (ImageMagick's import, as the app's screenshots)
        script += f"; import -window root '{A.screenshot}'"
    STATE["xdotool"] = subprocess.Popen(["bash", "-c", script])


def step():
    try:
        if "hair" not in STATE:
            setup()
            return 0.5
        if "xdotool" not in STATE:  # after a redraw, so the view's matrices are the new ones
            start_stroke()
            return 0.1
        if STATE["xdotool"].poll() is None:
            return 0.1  # Blender handles the events meanwhile
        if not STATE.get("settled"):
            STATE["settled"] = True
            return 0.5
        check(STATE["xdotool"].returncode == 0, "xdotool sent the stroke", STATE["xdotool"].returncode)
        hair, off, before = STATE["hair"], STATE["off"], STATE["before"]
        after = positions(hair.data)
        moved = np.linalg.norm(after - before, axis=1)
        check((moved > 1e-3).sum() > 100, "the comb moved points (more than 100 by over 1 mm)",
              int((moved > 1e-3).sum()))
        check(moved[off[:-1]].max() < 1e-6, "the roots stay on the head", float(moved[off[:-1]].max()))
        dl = np.abs(lengths(after, off) - lengths(before, off))
        check(dl.max() < 2e-3, "strands keep their lengths (within 2 mm)", float(dl.max()))
    except Exception:
        import traceback

        traceback.print_exc()
        FAILURES.append("exception")
    done()


bpy.app.timers.register(step, first_interval=1.0)
