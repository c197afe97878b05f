# app/: the `relief` executable; thin commands over the libraries.
relief_add_library(relief_app_lib
  SOURCES cli.cpp commands.cpp cmd_info.cpp cmd_render.cpp cmd_compare.cpp cmd_gen.cpp cmd_bake.cpp
  DEPS relief_renderer relief_maps relief_mesh relief_bake)
add_executable(relief main.cpp)
target_link_libraries(relief PRIVATE relief_app_lib relief_warnings)
