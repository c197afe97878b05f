# bake/: maps from 3D models on the CPU (Embree 3 rays, TBB threads). Never includes a GL header.
relief_add_library(relief_bake
  SOURCES ray_scene.cpp height_from_model.cpp map_baker.cpp terrain.cpp uv_layout.cpp
  DEPS relief_mesh relief_maps embree TBB::tbb)
