# maps/: CPU images and map generators. Never includes a GL header.
find_package(ZLIB REQUIRED)
relief_add_library(relief_maps
  SOURCES image.cpp image_io.cpp image_compare.cpp
  DEPS relief_core PkgConfig::STB ZLIB::ZLIB TBB::tbb)
