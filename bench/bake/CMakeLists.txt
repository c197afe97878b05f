# bench_bake: ~1M-triangle high-poly onto a low-poly at 1024^2, 4 rays per texel; OBJ load time; Embree floor.
add_executable(bench_bake bench_bake.cpp)
target_link_libraries(bench_bake PRIVATE relief_bake relief_mesh relief_maps relief_core relief_warnings)
