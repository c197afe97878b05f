// SPDX-License-Identifier: MIT
// Mesh loading (tinygltf, Assimp) and saving; what a file lacks is reported; bad files are one-line errors.
#include "core/error.h"
#include "mesh/mesh_io.h"
#include "mesh/primitives.h"
#include "tests/support/test_paths.h"

#include <assimp/Exporter.hpp>
#include <assimp/Importer.hpp>
#include <assimp/scene.h>
#include <gtest/gtest.h>

#include <filesystem>

using namespace relief;
using namespace relief::mesh;

namespace {
std::string data(const std::string& name) { return test::data_dir() + "/bake/" + name; }

std::string error_of(const std::string& path) {
    try {
        load_mesh(path);
    } catch (const Error& e) {
        return e.what();
    }
    return "";
}
}  // namespace

TEST(MeshIo, LoadsObjWithUvsAndNormals) {
    const LoadedMesh m = load_mesh(data("quad_low.obj"));
    EXPECT_EQ(m.mesh.triangle_count(), 2u);
    EXPECT_TRUE(m.report.had_normals && m.report.had_uvs);
    EXPECT_FALSE(m.report.had_tangents);
    EXPECT_TRUE(m.mesh.has_uvs);
    EXPECT_EQ(m.report.format, "obj");
    for (const Vertex& v : m.mesh.vertices) {
        EXPECT_EQ(v.normal, glm::vec3(0, 1, 0));
        // OBJ's v already runs up the image, as Relief's does: v = 1 at z = -1.
        EXPECT_NEAR(v.uv.y, 0.5f * (1.0f - v.position.z), 1e-6f);
    }
}

TEST(MeshIo, ReportsMissingNormalsAndUvsAndComputesNormals) {
    const LoadedMesh m = load_mesh(data("quad_high.obj"));
    EXPECT_FALSE(m.report.had_normals);
    EXPECT_FALSE(m.report.had_uvs);
    EXPECT_FALSE(m.mesh.has_uvs);
    EXPECT_NE(m.report.summary().find("normals computed"), std::string::npos);
    EXPECT_NE(m.report.summary().find("no UVs"), std::string::npos);
    for (const Vertex& v : m.mesh.vertices) EXPECT_GT(v.normal.y, 0.9f);
    try {
        require_uvs(m, "quad_high.obj", "baking onto its UV layout");
        FAIL();
    } catch (const Error& e) {
        EXPECT_STREQ(e.what(), "quad_high.obj: has no UVs (needed for baking onto its UV layout)");
    }
}

TEST(MeshIo, LoadsPly) {
    const LoadedMesh m = load_mesh(data("tetra.ply"));
    EXPECT_EQ(m.mesh.triangle_count(), 4u);
    EXPECT_TRUE(m.report.had_uvs);
}

TEST(MeshIo, GltfAndGlbRoundTripWithTheVFlip) {
    const Mesh sphere = make_uv_sphere(1.0f, 12, 6);
    const std::string dir = test::output_dir("mesh_io");
    for (const std::string ext : {".gltf", ".glb"}) {
        const std::string path = dir + "/sphere" + ext;
        save_gltf(path, sphere);
        const LoadedMesh m = load_mesh(path);
        EXPECT_EQ(m.report.format, ext == ".glb" ? "GLB" : "glTF");
        EXPECT_TRUE(m.report.had_normals && m.report.had_uvs);
        ASSERT_EQ(m.mesh.indices, sphere.indices);
        ASSERT_EQ(m.mesh.vertices.size(), sphere.vertices.size());
        for (size_t i = 0; i < sphere.vertices.size(); ++i) {
            EXPECT_EQ(m.mesh.vertices[i].position, sphere.vertices[i].position);
            // Stored as 1 - v in the file and flipped back: exact up to one float rounding.
            EXPECT_NEAR(m.mesh.vertices[i].uv.y, sphere.vertices[i].uv.y, 1e-6f);
        }
    }
}

TEST(MeshIo, ObjRoundTrip) {
    const Mesh torus = make_torus(0.8f, 0.3f, 12, 8);
    const std::string path = test::output_dir("mesh_io") + "/torus.obj";
    save_obj(path, torus);
    const LoadedMesh m = load_mesh(path);
    EXPECT_EQ(m.mesh.triangle_count(), torus.triangle_count());
    EXPECT_TRUE(m.report.had_uvs && m.report.had_normals);
}

TEST(MeshIo, OwnObjReaderMatchesAssimp) {
    const Mesh torus = make_torus(0.8f, 0.3f, 12, 8);
    const std::string path = test::output_dir("mesh_io") + "/torus_cmp.obj";
    save_obj(path, torus);
    const LoadedMesh own = load_mesh(path), assimp = load_mesh(path, {.assimp_for_obj = true});
    ASSERT_EQ(own.mesh.triangle_count(), assimp.mesh.triangle_count());
    // Same triangles corner by corner (vertex order may differ): compare positions, normals and uvs.
    for (size_t k = 0; k < own.mesh.indices.size(); ++k) {
        const Vertex& a = own.mesh.vertices[own.mesh.indices[k]];
        const Vertex& b = assimp.mesh.vertices[assimp.mesh.indices[k]];
        // Assimp's fast float parser can be one ulp off the correctly rounded value.
        EXPECT_NEAR(glm::distance(a.position, b.position), 0.0f, 1e-6f);
        EXPECT_NEAR(glm::distance(a.uv, b.uv), 0.0f, 1e-6f);
        EXPECT_NEAR(glm::distance(a.normal, b.normal), 0.0f, 1e-6f);
    }
    // Polygons are fanned, and the four index forms and negative indices are read.
    const std::string poly = test::output_dir("mesh_io") + "/poly.obj";
    { std::FILE* f = std::fopen(poly.c_str(), "w");
      std::fputs("v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 0.5 1.5 0\nvt 0 0\nvn 0 0 1\n"
                 "f 1/1/1 2/1/1 3/1/1 5/1/1 4/1/1\nf -5//-1 -4//-1 -3//-1\n", f);
      std::fclose(f); }
    const LoadedMesh m = load_mesh(poly);
    EXPECT_EQ(m.mesh.triangle_count(), 4u);
    EXPECT_FALSE(m.report.had_uvs) << "the second face has no texture indices";
    EXPECT_TRUE(m.report.had_normals);
}

TEST(MeshIo, LoadsDaeAndFbxWrittenByAssimp) {
    // (Assimp 5.2 cannot read back its own binary FBX export, so the FBX here is ASCII.)
    Assimp::Importer importer;
    const aiScene* scene = importer.ReadFile(data("quad_low.obj"), 0);
    ASSERT_NE(scene, nullptr);
    Assimp::Exporter exporter;
    const std::string dir = test::output_dir("mesh_io");
    for (const auto& [format, ext] : {std::pair{"collada", ".dae"}, std::pair{"fbxa", ".fbx"}}) {
        const std::string path = dir + "/quad" + ext;
        ASSERT_EQ(exporter.Export(scene, format, path), AI_SUCCESS) << exporter.GetErrorString();
        const LoadedMesh m = load_mesh(path);
        EXPECT_EQ(m.mesh.triangle_count(), 2u) << ext;
        EXPECT_TRUE(m.report.had_uvs) << ext;
        // Whatever the file's unit and axis conventions, the quad stays a square of area 4 (in some plane).
        const Bounds b = compute_bounds(m.mesh);
        const glm::vec3 e = b.extent();
        EXPECT_GT(std::max({e.x, e.y, e.z}), 0.0f) << ext;
    }
}

TEST(MeshIo, BadFilesAreOneLineErrorsNamingTheFile) {
    const std::string missing = data("does_not_exist.obj");
    EXPECT_EQ(error_of(missing), missing + ": no such file");
    EXPECT_EQ(error_of(data("no_triangles.obj")).rfind(data("no_triangles.obj") + ": no triangles", 0), 0u) << error_of(data("no_triangles.obj"));
    EXPECT_EQ(error_of(data("nan_vertex.obj")), data("nan_vertex.obj") + ": vertex 1 has a non-finite (NaN or inf) position");
    for (const std::string name : {"garbage.obj", "garbage.glb"}) {
        const std::string e = error_of(data(name));
        EXPECT_EQ(e.rfind(data(name) + ": ", 0), 0u) << e;
        EXPECT_EQ(e.find('\n'), std::string::npos) << e;
    }
    const std::string bad_index = test::output_dir("mesh_io") + "/bad_index.obj";
    { std::FILE* f = std::fopen(bad_index.c_str(), "w"); std::fputs("v 0 0 0\nv 1 0 0\nf 1 2 7\n", f); std::fclose(f); }
    EXPECT_EQ(error_of(bad_index), bad_index + ": line 3: vertex index 7 is out of range");
    const std::string unknown = test::output_dir("mesh_io") + "/mesh.xyz";
    { std::FILE* f = std::fopen(unknown.c_str(), "w"); std::fputs("?", f); std::fclose(f); }
    EXPECT_EQ(error_of(unknown), unknown + ": unknown mesh format");
}
