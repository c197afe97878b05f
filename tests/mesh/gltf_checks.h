// SPDX-License-Identifier: MIT
#pragma once
// A glTF 2.0 file's structure, checked the way the Khronos validator checks what Relief writes: every index
// in range, every accessor inside its bufferView and every bufferView inside the buffer (aligned), the
// attribute set and types, POSITION's min/max equal to its data, unit normals and tangents, tangent.w = +-1.
#include <gtest/gtest.h>
#include <tiny_gltf.h>

#include <cmath>
#include <cstring>
#include <string>
#include <vector>

namespace relief::test {

/// Parses a .glb or .gltf file with tinygltf (which also checks the JSON and the buffer's byteLength).
inline tinygltf::Model parse_gltf(const std::string& path) {
    tinygltf::Model model;
    tinygltf::TinyGLTF loader;
    std::string err, warn;
    const bool glb = path.size() > 4 && path.substr(path.size() - 4) == ".glb";
    const bool ok = glb ? loader.LoadBinaryFromFile(&model, &err, &warn, path)
                        : loader.LoadASCIIFromFile(&model, &err, &warn, path);
    EXPECT_TRUE(ok) << path << ": " << err;
    EXPECT_EQ(warn, "") << path;
    return model;
}

/// An accessor's floats (tightly packed: what Relief writes), after checking that it lies inside its
/// bufferView and the bufferView inside buffer 0.
inline std::vector<float> accessor_floats(const tinygltf::Model& m, int index, int type, int components) {
    EXPECT_GE(index, 0);
    if (index < 0 || size_t(index) >= m.accessors.size()) return {};
    const tinygltf::Accessor& a = m.accessors[size_t(index)];
    EXPECT_EQ(a.componentType, TINYGLTF_COMPONENT_TYPE_FLOAT);
    EXPECT_EQ(a.type, type);
    EXPECT_FALSE(a.normalized);
    const tinygltf::BufferView& v = m.bufferViews.at(size_t(a.bufferView));
    const tinygltf::Buffer& b = m.buffers.at(size_t(v.buffer));
    EXPECT_EQ(v.byteStride, 0u) << "tightly packed";
    EXPECT_EQ(v.target, TINYGLTF_TARGET_ARRAY_BUFFER);
    EXPECT_EQ((v.byteOffset + a.byteOffset) % 4, 0u) << "aligned to the component size";
    EXPECT_LE(v.byteOffset + v.byteLength, b.data.size()) << "bufferView inside the buffer";
    const size_t bytes = a.count * size_t(components) * 4;
    EXPECT_LE(a.byteOffset + bytes, v.byteLength) << "accessor inside its bufferView";
    if (a.byteOffset + bytes > v.byteLength || v.byteOffset + v.byteLength > b.data.size()) return {};
    std::vector<float> out(a.count * size_t(components));
    std::memcpy(out.data(), b.data.data() + v.byteOffset + a.byteOffset, bytes);
    return out;
}

/// Checks the structure of a file Relief wrote for a mesh of `vertices` vertices and `triangles` triangles.
inline void expect_valid_relief_gltf(const std::string& path, size_t vertices, size_t triangles) {
    const tinygltf::Model m = parse_gltf(path);
    EXPECT_EQ(m.asset.version, "2.0");
    ASSERT_EQ(m.buffers.size(), 1u);
    ASSERT_EQ(m.meshes.size(), 1u);
    ASSERT_EQ(m.meshes[0].primitives.size(), 1u);
    ASSERT_EQ(m.scenes.size(), 1u);
    EXPECT_EQ(m.defaultScene, 0);
    for (int n : m.scenes[0].nodes) EXPECT_LT(size_t(n), m.nodes.size());
    ASSERT_EQ(m.nodes.size(), 1u);
    EXPECT_EQ(m.nodes[0].mesh, 0);
    const tinygltf::Primitive& p = m.meshes[0].primitives[0];
    EXPECT_EQ(p.mode, TINYGLTF_MODE_TRIANGLES);
    std::vector<std::string> names;
    for (const auto& [name, index] : p.attributes) names.push_back(name);
    EXPECT_EQ(names, (std::vector<std::string>{"NORMAL", "POSITION", "TANGENT", "TEXCOORD_0"}));
    for (const auto& [name, index] : p.attributes) EXPECT_EQ(m.accessors.at(size_t(index)).count, vertices) << name;

    // Indices: unsigned int, a whole number of triangles, each below the vertex count.
    const tinygltf::Accessor& ia = m.accessors.at(size_t(p.indices));
    EXPECT_EQ(ia.componentType, TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT);
    EXPECT_EQ(ia.type, TINYGLTF_TYPE_SCALAR);
    EXPECT_EQ(ia.count, 3 * triangles);
    const tinygltf::BufferView& iv = m.bufferViews.at(size_t(ia.bufferView));
    EXPECT_EQ(iv.target, TINYGLTF_TARGET_ELEMENT_ARRAY_BUFFER);
    ASSERT_LE(iv.byteOffset + ia.byteOffset + ia.count * 4, m.buffers[0].data.size());
    ASSERT_LE(ia.byteOffset + ia.count * 4, iv.byteLength);
    std::vector<std::uint32_t> idx(ia.count);
    std::memcpy(idx.data(), m.buffers[0].data.data() + iv.byteOffset + ia.byteOffset, ia.count * 4);
    for (std::uint32_t i : idx) ASSERT_LT(i, vertices);

    // POSITION: min and max present and equal to the data's (the validator requires both, exactly).
    const int pi = p.attributes.at("POSITION");
    const std::vector<float> pos = accessor_floats(m, pi, TINYGLTF_TYPE_VEC3, 3);
    const tinygltf::Accessor& pa = m.accessors[size_t(pi)];
    ASSERT_EQ(pa.minValues.size(), 3u);
    ASSERT_EQ(pa.maxValues.size(), 3u);
    for (int c = 0; c < 3; ++c) {
        float lo = INFINITY, hi = -INFINITY;
        for (size_t i = size_t(c); i < pos.size(); i += 3) lo = std::min(lo, pos[i]), hi = std::max(hi, pos[i]);
        EXPECT_EQ(float(pa.minValues[size_t(c)]), lo) << "component " << c;
        EXPECT_EQ(float(pa.maxValues[size_t(c)]), hi) << "component " << c;
    }
    // NORMAL unit; TANGENT unit xyz perpendicular to the normal, w exactly +1 or -1; TEXCOORD_0 finite.
    const std::vector<float> nrm = accessor_floats(m, p.attributes.at("NORMAL"), TINYGLTF_TYPE_VEC3, 3);
    const std::vector<float> tan = accessor_floats(m, p.attributes.at("TANGENT"), TINYGLTF_TYPE_VEC4, 4);
    const std::vector<float> uv = accessor_floats(m, p.attributes.at("TEXCOORD_0"), TINYGLTF_TYPE_VEC2, 2);
    ASSERT_EQ(nrm.size(), 3 * vertices);
    ASSERT_EQ(tan.size(), 4 * vertices);
    for (size_t i = 0; i < vertices; ++i) {
        const float* n = &nrm[3 * i];
        const float* t = &tan[4 * i];
        EXPECT_NEAR(std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]), 1.0f, 1e-5f) << "normal " << i;
        EXPECT_NEAR(std::sqrt(t[0] * t[0] + t[1] * t[1] + t[2] * t[2]), 1.0f, 1e-5f) << "tangent " << i;
        EXPECT_NEAR(n[0] * t[0] + n[1] * t[1] + n[2] * t[2], 0.0f, 1e-4f)
            << "tangent " << i << " in the normal's plane";
        EXPECT_TRUE(t[3] == 1.0f || t[3] == -1.0f) << "tangent " << i << " w = " << t[3];
        EXPECT_TRUE(std::isfinite(uv[2 * i]) && std::isfinite(uv[2 * i + 1]));
    }
}

}  // namespace relief::test
