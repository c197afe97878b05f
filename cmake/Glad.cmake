# The GL 4.5 core + EGL 1.5 loader is generated at build time by python3-glad, offline (--reproducible
# uses the specs bundled with the package; without it glad tries the network and fails).
find_program(GLAD_EXECUTABLE glad REQUIRED)
set(GLAD_OUT ${CMAKE_BINARY_DIR}/glad)
set(GLAD_EXTENSIONS
  GL_KHR_debug GL_ARB_timer_query
  EGL_EXT_platform_base EGL_EXT_platform_device EGL_MESA_platform_surfaceless EGL_EXT_device_enumeration
  EGL_EXT_device_query EGL_KHR_create_context EGL_KHR_surfaceless_context)
list(JOIN GLAD_EXTENSIONS "," GLAD_EXTENSIONS_CSV)
add_custom_command(
  OUTPUT ${GLAD_OUT}/src/gl.c ${GLAD_OUT}/src/egl.c ${GLAD_OUT}/include/glad/gl.h ${GLAD_OUT}/include/glad/egl.h
  COMMAND ${GLAD_EXECUTABLE} --quiet --api gl:core=4.5,egl=1.5 --extensions ${GLAD_EXTENSIONS_CSV}
          --out-path ${GLAD_OUT} --reproducible c --loader
  COMMENT "Generating the GL 4.5 core / EGL 1.5 loader with glad"
  VERBATIM)
add_library(glad STATIC ${GLAD_OUT}/src/gl.c ${GLAD_OUT}/src/egl.c)
target_include_directories(glad SYSTEM PUBLIC $<BUILD_INTERFACE:${GLAD_OUT}/include>
                                             $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/relief/third_party/glad>)
target_link_libraries(glad PUBLIC ${CMAKE_DL_LIBS})
set_target_properties(glad PROPERTIES POSITION_INDEPENDENT_CODE ON)
