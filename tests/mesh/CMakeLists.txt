# tests/mesh: tangents, mesh loading.
relief_add_test(test_mesh_tangents SOURCES test_tangents.cpp DEPS relief_mesh LABELS "mesh;cpu")
relief_add_test(test_mesh_io SOURCES test_mesh_io.cpp DEPS relief_mesh LABELS "mesh;cpu")
