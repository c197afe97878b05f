# mesh/: CPU meshes, tangents, procedural shapes. Never includes a GL header.
relief_add_library(relief_mesh
  SOURCES mesh.cpp tangents.cpp primitives.cpp mesh_io.cpp gltf_write.cpp isolated_load.cpp displacement.cpp uv_coverage.cpp subdivision.cpp edge_refine.cpp
  DEPS relief_core glm::glm TinyGLTF::TinyGLTF assimp::assimp TBB::tbb)
# Order matters: assimp's target links libdraco, which exports its own, binary-incompatible copy of
# tinygltf's symbols. libtinygltf must come first in NEEDED so the dynamic linker binds to it
# (tests/mesh/test_mesh_io.cpp's glTF round trip crashes otherwise).
