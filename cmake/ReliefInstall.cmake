# `cmake --install BUILD --prefix P`: the relief binary (P/bin), its shaders and sample content
# (P/share/relief), the libraries' headers (P/include/relief/<lib>/, included as "maps/image.h" as in the
# tree) and static libraries, and the CMake package: find_package(Relief) gives Relief::core, ::maps,
# ::mesh, ::bake, ::renderer (and ::glad, the GL/EGL loader generated at build time that the renderer's
# headers include), each with its dependencies.
include(CMakePackageConfigHelpers)

set(RELIEF_EXPORTED_LIBRARIES relief_core relief_maps relief_mesh relief_bake relief_renderer)
foreach(lib IN LISTS RELIEF_EXPORTED_LIBRARIES)
  string(REPLACE "relief_" "" export_name ${lib})
  set_target_properties(${lib} PROPERTIES EXPORT_NAME ${export_name})
  add_library(Relief::${export_name} ALIAS ${lib})
endforeach()
add_library(Relief::glad ALIAS glad)

set(RELIEF_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/Relief)

install(TARGETS relief RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(TARGETS ${RELIEF_EXPORTED_LIBRARIES} glad EXPORT ReliefTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/relief)
install(DIRECTORY core maps mesh bake renderer DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/relief
        FILES_MATCHING PATTERN "*.h")
# renderer/scene.h includes the C++/GLSL layout header, so shaders/common's headers are headers too.
install(DIRECTORY shaders/common DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/relief/shaders FILES_MATCHING PATTERN "*.h")
install(DIRECTORY ${GLAD_OUT}/include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/relief/third_party/glad)
install(DIRECTORY shaders DESTINATION ${CMAKE_INSTALL_DATADIR}/relief)
install(DIRECTORY content DESTINATION ${CMAKE_INSTALL_DATADIR}/relief)
install(FILES LICENSE README.md DESTINATION ${CMAKE_INSTALL_DATADIR}/doc/relief)

install(EXPORT ReliefTargets NAMESPACE Relief:: DESTINATION ${RELIEF_CMAKE_DIR})
configure_package_config_file(cmake/ReliefConfig.cmake.in ${CMAKE_BINARY_DIR}/ReliefConfig.cmake
                              INSTALL_DESTINATION ${RELIEF_CMAKE_DIR}
                              PATH_VARS CMAKE_INSTALL_DATADIR)
write_basic_package_version_file(${CMAKE_BINARY_DIR}/ReliefConfigVersion.cmake COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_BINARY_DIR}/ReliefConfig.cmake ${CMAKE_BINARY_DIR}/ReliefConfigVersion.cmake
        DESTINATION ${RELIEF_CMAKE_DIR})
