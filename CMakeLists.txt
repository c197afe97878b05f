# SPDX-License-Identifier: MIT
cmake_minimum_required(VERSION 3.25)
project(Relief VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(RELIEF_BUILD_TESTS "Build the unit, GL and golden-image tests" ON)
option(RELIEF_BUILD_BENCHMARKS "Build the benchmarks (needs OpenCV and libnoise for the peers)" OFF)
option(RELIEF_WARNINGS_AS_ERRORS "Treat compiler warnings as errors (on in CI)" OFF)
option(RELIEF_ENABLE_ASAN "Build with AddressSanitizer and UBSan (the sanitize preset)" OFF)
option(RELIEF_BUILD_FUZZERS "Build the libFuzzer targets of fuzz/ (clang; the fuzz and sanitize presets)" OFF)

# Warnings for our own targets only (third-party headers come in as SYSTEM).
add_library(relief_warnings INTERFACE)
target_compile_options(relief_warnings INTERFACE -Wall -Wextra $<$<BOOL:${RELIEF_WARNINGS_AS_ERRORS}>:-Werror>)
if(RELIEF_ENABLE_ASAN)
  # Every report stops the run (-fno-sanitize-recover: UBSan's halt_on_error). float-cast-overflow is part of
  # clang's "undefined" group but not of GCC's, so it is named. With clang, unsigned-integer-overflow too
  # (well-defined, but almost always a size bug here): system headers are ignored by path
  # (tests/sanitizers/ubsan_ignorelist.txt), Relief's intended wraps marked with RELIEF_INTENDED_WRAP.
  set(relief_sanitizers address,undefined,float-cast-overflow)
  if(CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    string(APPEND relief_sanitizers ",unsigned-integer-overflow")
    add_compile_options(-fsanitize-ignorelist=${PROJECT_SOURCE_DIR}/tests/sanitizers/ubsan_ignorelist.txt)
  endif()
  add_compile_options(-fsanitize=${relief_sanitizers} -fno-sanitize-recover=all -fno-omit-frame-pointer)
  add_link_options(-fsanitize=${relief_sanitizers})
  # Keeps Mesa's driver mapped until exit so LeakSanitizer can name it (cmake/asan_pin_gl_driver.c); the
  # sanitize test preset preloads it.
  add_library(relief_asan_pin_gl_driver SHARED cmake/asan_pin_gl_driver.c)
  target_compile_options(relief_asan_pin_gl_driver PRIVATE -fno-sanitize=all)
  target_link_options(relief_asan_pin_gl_driver PRIVATE -fno-sanitize=all)
  target_link_libraries(relief_asan_pin_gl_driver PRIVATE ${CMAKE_DL_LIBS})
  set_target_properties(relief_asan_pin_gl_driver PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
endif()
if(RELIEF_BUILD_FUZZERS)
  add_compile_options(-fsanitize=fuzzer-no-link)  # coverage for libFuzzer in every library the targets link
endif()

find_package(glfw3 3.3 REQUIRED)
find_package(glm REQUIRED)
find_package(assimp REQUIRED)
find_package(TinyGLTF REQUIRED)
find_package(embree 3 REQUIRED)
find_package(TBB REQUIRED)
find_package(OpenGL REQUIRED COMPONENTS OpenGL EGL)
find_package(nlohmann_json 3 REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(IMGUI REQUIRED IMPORTED_TARGET imgui)
pkg_check_modules(STB REQUIRED IMPORTED_TARGET stb)
pkg_check_modules(TIFF REQUIRED IMPORTED_TARGET libtiff-4)
pkg_check_modules(OPENEXR REQUIRED IMPORTED_TARGET OpenEXR)
pkg_check_modules(FFTW REQUIRED IMPORTED_TARGET fftw3f)

include(GNUInstallDirs)
include(cmake/Glad.cmake)
include(cmake/ReliefHelpers.cmake)
include(cmake/ReliefVersion.cmake)

# Shaders are found at run time relative to the executable (renderer/shader_loader.h): the build tree gets
# the installed layout, share/relief/shaders, as a link to the source folder (edits reload in the viewer).
file(MAKE_DIRECTORY ${CMAKE_BINARY_DIR}/share/relief)
file(CREATE_LINK ${CMAKE_CURRENT_SOURCE_DIR}/shaders ${CMAKE_BINARY_DIR}/share/relief/shaders SYMBOLIC)

add_subdirectory(core)
add_subdirectory(maps)
add_subdirectory(mesh)
add_subdirectory(bake)
add_subdirectory(renderer)
add_subdirectory(app)
include(cmake/ReliefInstall.cmake)

if(RELIEF_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(RELIEF_BUILD_FUZZERS)
  add_subdirectory(fuzz)
endif()
if(RELIEF_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()
