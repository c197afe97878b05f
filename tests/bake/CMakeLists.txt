# tests/bake: height from models, high->low baking, terrain, bad input; GL: depth-buffer heights, render check.
relief_add_test(test_bake_cpu SOURCES test_height_from_model.cpp test_map_baker.cpp test_ray_scene.cpp test_terrain.cpp
  DEPS relief_bake LABELS "bake;cpu")
relief_add_test(test_bake_gl SOURCES test_depth_height.cpp DEPS relief_renderer relief_bake LABELS "bake;gl")
relief_add_test(test_bake_cli SOURCES test_bake_cli.cpp DEPS relief_mesh relief_maps LABELS "bake;cli")
add_dependencies(test_bake_cli relief)
relief_add_test(test_bake_render SOURCES test_bake_render.cpp DEPS relief_renderer relief_bake LABELS "bake;gl")
