# app/: the `relief` executable; thin commands over the libraries. One source per line (merge-friendly).
relief_add_library(relief_app_lib
  SOURCES
    cli.cpp
    commands.cpp
    cmd_info.cpp
    cmd_render.cpp
    cmd_compare.cpp
    cmd_gen.cpp
    cmd_bake.cpp
    cmd_bench.cpp
  DEPS relief_renderer relief_maps relief_mesh relief_bake nlohmann_json::nlohmann_json)
add_executable(relief main.cpp)
target_link_libraries(relief PRIVATE relief_app_lib relief_warnings)
