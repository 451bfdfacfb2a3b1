# Run by `npm run bench:clips` inside Blender (issue 20 §3):
#   blender -b --factory-startup -P scripts/lib/blender-sample.py -- MODEL.glb REQUEST.json OUT.json
# Imports MODEL.glb with Blender's own glTF importer, then for each request
# ({"clip": name, "times": [seconds...]}) makes that clip the armatures'
# action (every other track muted, every pose bone first cleared to its rest
# pose: a bone the clip does not key must not keep another clip's pose) and
# writes every pose bone's head in world space at each time, converted from
# Blender's Z-up to glTF's Y-up (glTF = (x, z, -y)), keyed by bone name:
#   {"fps": F, "clips": {name: {"frames": [{bone: [x, y, z]}, ...], "first_frame": f}}}
import json
import sys

import numpy as np

# Blender 3.4's glTF add-on still uses aliases numpy 1.24 removed.
for alias, kind in (("bool", bool), ("int", int), ("float", float), ("object", object)):
    if alias not in np.__dict__:
        setattr(np, alias, kind)

import bpy  # noqa: E402

model, request_path, out_path = sys.argv[sys.argv.index("--") + 1:][:3]
with open(request_path, encoding="utf-8") as f:
    requests = json.load(f)

bpy.ops.wm.read_factory_settings(use_empty=True)
bpy.ops.import_scene.gltf(filepath=model)
scene = bpy.context.scene
fps = scene.render.fps / scene.render.fps_base
armatures = [o for o in scene.objects if o.type == "ARMATURE"]


def bone_action(req, arm):
    """The action the importer made of clip `req` for armature `arm`: named
    "<clip>" or "<clip>_<object>", preferring this armature's and one that
    keys its pose bones."""
    named = [a for a in bpy.data.actions if a.name == req or a.name.startswith(req + "_")]
    def score(a):
        bones = any(fc.data_path.startswith("pose.bones") for fc in a.fcurves)
        return (a.name.endswith("_" + arm.name), bones)
    named.sort(key=score, reverse=True)
    return named[0] if named else None


def pose(req):
    """Makes clip `req` every armature's action, every pose bone first at rest
    (a bone the clip does not key must not keep another clip's pose)."""
    chosen = None
    for arm in armatures:
        ad = arm.animation_data or arm.animation_data_create()
        for track in ad.nla_tracks:
            track.mute = True
        ad.action = None
        for pb in arm.pose.bones:
            pb.location = (0.0, 0.0, 0.0)
            pb.rotation_quaternion = (1.0, 0.0, 0.0, 0.0)
            pb.rotation_euler = (0.0, 0.0, 0.0)
            pb.scale = (1.0, 1.0, 1.0)
        action = bone_action(req, arm)
        ad.action = action
        chosen = chosen or action
    return chosen


out = {"fps": fps, "blender": bpy.app.version_string, "clips": {}}
for req in requests:
    action = pose(req["clip"])
    if action is None:
        out["clips"][req["clip"]] = {"error": "no action named %s (have %s)" % (req["clip"], [a.name for a in bpy.data.actions])}
        continue
    first = action.frame_range[0]
    frames = []
    for t in req["times"]:
        f = first + (t - req.get("t0", 0.0)) * fps
        whole = int(np.floor(f))
        scene.frame_set(whole, subframe=float(f - whole))
        heads = {}
        for arm in armatures:
            for pb in arm.pose.bones:
                h = arm.matrix_world @ pb.head
                heads[pb.name] = [h.x, h.z, -h.y]
        frames.append(heads)
    out["clips"][req["clip"]] = {"frames": frames, "first_frame": first, "action": action.name}

with open(out_path, "w", encoding="utf-8") as f:
    json.dump(out, f)
