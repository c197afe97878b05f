# mesh/: CPU meshes, tangents, procedural shapes. Never includes a GL header.
relief_add_library(relief_mesh
  SOURCES mesh.cpp tangents.cpp primitives.cpp mesh_io.cpp
  DEPS relief_core glm::glm assimp::assimp TinyGLTF::TinyGLTF)
