# Run by test_exports.cpp inside Blender (blender -b --factory-startup --python THIS -- OBJ PC2 MDD OUT FRAME...).
# Imports the OBJ twice (without axis conversion; with Blender's default
# Y-up -> Z-up, which Blender 3.4 puts in the object's transform, leaving the
# mesh data in file coordinates), plays the PC2 and the MDD through Blender's
# own Mesh Cache modifier (default axes: the cache is in the mesh data's
# coordinates) and writes the evaluated vertices in world space at the given
# scene frames:
#   objects VARIANT COUNT VERTICES
#   VARIANT FORMAT FRAME VERTEX x y z
import sys

import bpy

obj_path, pc2_path, mdd_path, out_path = sys.argv[sys.argv.index("--") + 1:][:4]
frames = [int(f) for f in sys.argv[sys.argv.index("--") + 5:]]

# variant: the OBJ importer's axes (y_up: its defaults, -Z forward, Y up)
variants = {"identity": dict(forward_axis="Y", up_axis="Z"), "y_up": dict()}

with open(out_path, "w") as out:
    for name, import_axes in variants.items():
        bpy.ops.wm.read_factory_settings(use_empty=True)
        bpy.ops.wm.obj_import(filepath=obj_path, **import_axes)
        objects = [o for o in bpy.context.scene.objects if o.type == "MESH"]
        out.write("objects %s %d %d\n" % (name, len(objects), len(objects[0].data.vertices) if objects else 0))
        if len(objects) != 1:
            continue
        ob = objects[0]
        for fmt, path in (("PC2", pc2_path), ("MDD", mdd_path)):
            ob.modifiers.clear()
            m = ob.modifiers.new("myofem", "MESH_CACHE")
            m.cache_format = fmt
            m.filepath = path
            m.frame_start = 0.0  # scene frame f shows sample f
            for frame in frames:
                bpy.context.scene.frame_set(frame)
                evaluated = ob.evaluated_get(bpy.context.evaluated_depsgraph_get())
                mesh = evaluated.to_mesh()
                for i, v in enumerate(mesh.vertices):
                    co = ob.matrix_world @ v.co
                    out.write("%s %s %d %d %.9g %.9g %.9g\n" % (name, fmt, frame, i, co[0], co[1], co[2]))
                evaluated.to_mesh_clear()
