# SPDX-License-Identifier: MIT
# Cycles bakes the same pair as bench_bake (docs/BENCHMARKS.md, "Baking"):
#   blender -b --factory-startup -P bench/bake/blender_bake.py -- LOW.obj HIGH.obj OUT.png SIZE SAMPLES EXTRUSION
# Prints "BLENDER import_s=.. bake_s=.. bake_cpu_s=.." (the bpy.ops.object.bake call alone; CPU seconds of all
# threads, comparable on a shared machine).
import sys
import time

import bpy

low_path, high_path, out_path, size, samples, extrusion = sys.argv[sys.argv.index("--") + 1:]
size, samples, extrusion = int(size), int(samples), float(extrusion)

bpy.ops.wm.read_factory_settings(use_empty=True)
t0 = time.time()
bpy.ops.wm.obj_import(filepath=high_path)
high = bpy.context.selected_objects[0]
bpy.ops.wm.obj_import(filepath=low_path)
low = bpy.context.selected_objects[0]
t1 = time.time()

scene = bpy.context.scene
scene.render.engine = 'CYCLES'
scene.cycles.device = 'CPU'
scene.cycles.samples = samples
# Debian's Blender is built without OpenImageDenoise; with denoising on (the default), Cycles fails silently
# and the bake leaves grey (0.5, 0.5, 0.5) everywhere.
scene.cycles.use_denoising = False
scene.render.bake.margin = 4
image = bpy.data.images.new("bake", size, size)
material = bpy.data.materials.new("bake")
material.use_nodes = True
node = material.node_tree.nodes.new('ShaderNodeTexImage')
node.image = image
node.select = True
material.node_tree.nodes.active = node
low.data.materials.clear()
low.data.materials.append(material)

bpy.ops.object.select_all(action='DESELECT')
high.select_set(True)
low.select_set(True)
bpy.context.view_layer.objects.active = low
t2 = time.time()
c2 = time.process_time()
bpy.ops.object.bake(type='NORMAL', use_selected_to_active=True, cage_extrusion=extrusion,
                    max_ray_distance=2 * extrusion, normal_space='TANGENT')
t3 = time.time()
c3 = time.process_time()
image.filepath_raw = out_path
image.file_format = 'PNG'
image.save()
print(f"BLENDER import_s={t1 - t0:.3f} setup_s={t2 - t1:.3f} bake_s={t3 - t2:.3f} bake_cpu_s={c3 - c2:.3f}", flush=True)
