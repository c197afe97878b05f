# tests/mesh: tangents, mesh loading.
relief_add_test(test_mesh_tangents SOURCES test_tangents.cpp DEPS relief_mesh LABELS "mesh;cpu")
relief_add_test(test_mesh_io SOURCES test_mesh_io.cpp DEPS relief_mesh LABELS "mesh;cpu")
relief_add_test(test_gltf_write SOURCES test_gltf_write.cpp DEPS relief_mesh LABELS "mesh;cpu")
relief_add_test(test_edge_refine SOURCES test_edge_refine.cpp DEPS relief_mesh LABELS "mesh;cpu")
# `relief mesh` end to end (and terrain exports' TANGENT): the binary, read back with the mesh library.
relief_add_test(test_mesh_cli SOURCES test_mesh_cli.cpp DEPS relief_mesh relief_maps LABELS "mesh;cli")
add_dependencies(test_mesh_cli relief)
