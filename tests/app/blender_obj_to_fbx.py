# Blender: OBJ in, binary FBX out (for tests/app/test_cage_command.cpp).
#   blender -b --factory-startup --python blender_obj_to_fbx.py -- IN.obj OUT.fbx
import sys

import bpy

source, target = sys.argv[sys.argv.index("--") + 1:][:2]
bpy.ops.wm.read_factory_settings(use_empty=True)
bpy.ops.wm.obj_import(filepath=source)
bpy.ops.export_scene.fbx(filepath=target)
