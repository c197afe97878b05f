# maps/: CPU images and map generators. Never includes a GL header.
find_package(ZLIB REQUIRED)
relief_add_library(relief_maps
  SOURCES image.cpp image_io.cpp image_compare.cpp progress.cpp height_generators.cpp filters.cpp
          normal_maps.cpp extra_maps.cpp operations.cpp
  DEPS relief_core PkgConfig::STB ZLIB::ZLIB TBB::tbb PkgConfig::TIFF PkgConfig::OPENEXR PkgConfig::FFTW)
# The generators' inner loops are written to vectorise: -O3 lets GCC do it in every build type, and
# -fno-math-errno lets it vectorise sqrt (maps/ never reads errno).
set_source_files_properties(height_generators.cpp normal_maps.cpp filters.cpp PROPERTIES COMPILE_OPTIONS "-O3;-fno-math-errno")
