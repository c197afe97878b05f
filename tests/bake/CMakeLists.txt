# tests/bake: height from models, high->low baking, terrain, bad input; GL: depth-buffer heights, render check.
relief_add_test(test_bake_cpu SOURCES test_height_from_model.cpp test_map_baker.cpp test_terrain.cpp
  DEPS relief_bake LABELS cpu)
