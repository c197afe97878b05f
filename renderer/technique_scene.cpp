// SPDX-License-Identifier: MIT
#include "renderer/technique_scene.h"

#include "core/error.h"
#include "maps/normal_encoding.h"
#include "mesh/primitives.h"
#include "mesh/tangents.h"
#include "renderer/technique_maps.h"
#include "shaders/common/shared_layout.h"

#include <algorithm>
#include <cmath>

namespace relief::renderer {

const TechniqueInfo& scene_param_info() {
    static const TechniqueInfo info = [] {
        TechniqueInfo i;
        i.id = "scene";
        i.display_name = "Scene";
        i.short_name = "scene";
        i.explanation = "Settings shared by every pane: the height map's storage, the height scale s and the lighting model.";
        i.params = {
            {"height_bits", "Height bits", ParamType::Choice, 1, 0, 3, 1,
             "bits per height sample: 8 (R8), 16 (R16), 24 (RGB8 packed) or 32 (RGBA8 packed, seed 3.2)", "", {"8", "16", "24", "32"}},
            {"height_scale", "Height scale s", ParamType::Float, 0.06, 0.0, 0.25, 0.005,
             "depth of the relief in world units: p' = p + n*s*(h-1)", "", {}},
            {"map_size", "Map size", ParamType::Int, 512, 64, 2048, 64, "height map resolution (square, one tile)", "", {}},
            {"heightmap", "Height map", ParamType::Choice, 0, 0, 1, 1,
             "bricks (running bond, bevelled) or flat (h = 1 everywhere: every technique must equal Phong)", "",
             {"bricks", "flat"}},
            {"specular", "Specular", ParamType::Choice, 0, 0, 1, 1, "Blinn-Phong (half vector) or classic Phong (reflected vector)",
             "", {"blinn-phong", "phong"}},
        };
        return i;
    }();
    return info;
}

namespace {

struct BuiltMesh {
    SceneMeshInfo info;
    mesh::Mesh mesh;
    float uv_world_scale = 1.0f;  ///< world units per uv unit (average), for the tangent-space normal map's strength
};

/// Mirrors u on every triangle right of x = 0 (duplicating its vertices), so the right half has tangent.w = -1.
mesh::Mesh mirror_right_half(const mesh::Mesh& plane) {
    mesh::Mesh out;
    out.name = "mirrored-plane";
    out.has_normals = out.has_uvs = true;
    for (size_t t = 0; t + 2 < plane.indices.size(); t += 3) {
        const mesh::Vertex* v[3] = {&plane.vertices[plane.indices[t]], &plane.vertices[plane.indices[t + 1]],
                                    &plane.vertices[plane.indices[t + 2]]};
        const bool right = (v[0]->position.x + v[1]->position.x + v[2]->position.x) > 0.0f;
        for (const mesh::Vertex* src : v) {
            mesh::Vertex copy = *src;
            if (right) copy.uv.x = 2.0f * 1.0f - copy.uv.x;  // the plane's u spans [0,2]; mirror about u = 1 (x = 0)
            out.indices.push_back(std::uint32_t(out.vertices.size()));
            out.vertices.push_back(copy);
        }
    }
    mesh::compute_tangents(out);
    return out;
}

BuiltMesh build_mesh(const std::string& name, int density) {
    BuiltMesh b;
    b.info.name = name;
    if (name == "mirrored-plane") {
        b.mesh = mirror_right_half(mesh::make_builtin("plane", density));
        b.info.uv_tiles = {2.0f, 2.0f};
        return b;
    }
    b.mesh = mesh::make_builtin(name, density);  // throws listing the valid names
    // UV repeat counts and world scales of mesh::make_builtin's meshes (mesh/primitives.cpp).
    if (name == "plane") b.info.uv_tiles = {2.0f, 2.0f}, b.uv_world_scale = 1.0f;
    else if (name == "sphere") b.info.uv_tiles = {4.0f, 2.0f}, b.uv_world_scale = 1.5708f;
    else if (name == "cube") b.info.uv_tiles = {1.0f, 1.0f}, b.uv_world_scale = 1.4f;
    else if (name == "torus") b.info.uv_tiles = {6.0f, 2.0f}, b.uv_world_scale = 0.95f;
    return b;
}

float quantise(float h, int bits) {
    const double levels = std::ldexp(1.0, bits) - 1.0;
    return float(std::round(std::clamp(double(h), 0.0, 1.0) * levels) / levels);
}

gl::Texture upload_rgba8(const maps::Image8& img, std::string_view label, GLenum filter) {
    gl::Texture t = gl::create_texture(GL_TEXTURE_2D, label);
    glTextureStorage2D(t.id(), 1, GL_RGBA8, img.width, img.height);
    // Image rows are top first; GL rows are bottom first: upload bottom row first so v = 1 is the top row.
    for (int y = 0; y < img.height; ++y)
        glTextureSubImage2D(t.id(), 0, 0, img.height - 1 - y, img.width, 1, img.channels == 4 ? GL_RGBA : GL_RGB,
                            GL_UNSIGNED_BYTE, &img.pixels[img.index(0, y)]);
    glTextureParameteri(t.id(), GL_TEXTURE_MIN_FILTER, int(filter));
    glTextureParameteri(t.id(), GL_TEXTURE_MAG_FILTER, int(filter));
    glTextureParameteri(t.id(), GL_TEXTURE_WRAP_S, GL_REPEAT);
    glTextureParameteri(t.id(), GL_TEXTURE_WRAP_T, GL_REPEAT);
    return t;
}

gl::Texture upload_height(const maps::ImageF& h, int bits) {
    gl::Texture t = gl::create_texture(GL_TEXTURE_2D, "height_map");
    const int w = h.width, ht = h.height;
    if (bits <= 16) {
        glTextureStorage2D(t.id(), 1, bits == 8 ? GL_R8 : GL_R16, w, ht);
        std::vector<std::uint16_t> row16(static_cast<size_t>(w));
        std::vector<std::uint8_t> row8(static_cast<size_t>(w));
        for (int y = 0; y < ht; ++y) {
            for (int x = 0; x < w; ++x) {
                const float v = h.at(x, y);
                row8[size_t(x)] = std::uint8_t(std::lround(v * 255.0f));
                row16[size_t(x)] = std::uint16_t(std::lround(v * 65535.0f));
            }
            if (bits == 8) glTextureSubImage2D(t.id(), 0, 0, ht - 1 - y, w, 1, GL_RED, GL_UNSIGNED_BYTE, row8.data());
            else glTextureSubImage2D(t.id(), 0, 0, ht - 1 - y, w, 1, GL_RED, GL_UNSIGNED_SHORT, row16.data());
        }
        glTextureParameteri(t.id(), GL_TEXTURE_MIN_FILTER, GL_LINEAR);
        glTextureParameteri(t.id(), GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    } else {
        // Seed 3.2: the integer level spread over bytes, most significant in R. Filtering bytes separately
        // would be wrong, so these are fetched texel by texel and filtered in the shader.
        glTextureStorage2D(t.id(), 1, GL_RGBA8, w, ht);
        std::vector<std::uint8_t> row(static_cast<size_t>(w) * 4);
        const double levels = std::ldexp(1.0, bits) - 1.0;
        for (int y = 0; y < ht; ++y) {
            for (int x = 0; x < w; ++x) {
                const std::uint64_t level = std::uint64_t(std::llround(double(h.at(x, y)) * levels));
                std::uint8_t* px = &row[size_t(x) * 4];
                if (bits == 24) {
                    px[0] = std::uint8_t(level >> 16), px[1] = std::uint8_t(level >> 8), px[2] = std::uint8_t(level), px[3] = 255;
                } else {
                    px[0] = std::uint8_t(level >> 24), px[1] = std::uint8_t(level >> 16), px[2] = std::uint8_t(level >> 8),
                    px[3] = std::uint8_t(level);
                }
            }
            glTextureSubImage2D(t.id(), 0, 0, ht - 1 - y, w, 1, GL_RGBA, GL_UNSIGNED_BYTE, row.data());
        }
        glTextureParameteri(t.id(), GL_TEXTURE_MIN_FILTER, GL_NEAREST);
        glTextureParameteri(t.id(), GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    }
    glTextureParameteri(t.id(), GL_TEXTURE_WRAP_S, GL_REPEAT);
    glTextureParameteri(t.id(), GL_TEXTURE_WRAP_T, GL_REPEAT);
    return t;
}

}  // namespace

TechniqueScene::TechniqueScene(const std::string& mesh_name, const ParamValues& scene_params) {
    if (scene_params.owner_id() != "scene") throw Error("TechniqueScene: parameters must be the scene's");
    BuiltMesh built = build_mesh(mesh_name, 1);
    mesh_info_ = built.info;
    cpu_mesh_ = std::move(built.mesh);
    gpu_mesh_ = GpuMesh(cpu_mesh_);
    view_ = builtin_view(mesh_name == "mirrored-plane" ? "plane" : mesh_name);
    view_.height_scale = scene_params.get_float("height_scale");
    view_.material.phong_specular = scene_params.get_choice("specular") == "phong";
    encoding_.bits = std::stoi(scene_params.get_choice("height_bits"));

    const int size = scene_params.get_int("map_size");
    heights_ = scene_params.get_choice("heightmap") == "flat" ? maps::ImageF(size, size, 1, 1.0f) : make_brick_heights(size);
    for (float& h : heights_.pixels) h = quantise(h, encoding_.bits);
    tangent_normals_ = tangent_normals_from_heights(heights_, view_.height_scale / built.uv_world_scale);
    object_normals_ = bake_object_normals(cpu_mesh_, tangent_normals_, mesh_info_.uv_tiles);

    cache_key_ = mesh_name + "|" + scene_params.to_string();
    height_texture_ = upload_height(heights_, encoding_.bits);
    tangent_normal_texture_ = upload_rgba8(tangent_normals_, "tangent_normal_map", GL_LINEAR);
    object_normal_texture_ = upload_rgba8(object_normals_, "object_normal_map", GL_LINEAR);
}

mesh::Mesh TechniqueScene::make_mesh(int density) const { return build_mesh(mesh_info_.name, density).mesh; }

float TechniqueScene::sample_height(glm::vec2 uv) const {
    // GL_LINEAR + GL_REPEAT on a texture whose row 0 (GL) is the image's last row.
    const int w = heights_.width, h = heights_.height;
    const float x = uv.x * float(w) - 0.5f;
    const float y_gl = uv.y * float(h) - 0.5f;
    const float x0f = std::floor(x), y0f = std::floor(y_gl);
    const float fx = x - x0f, fy = y_gl - y0f;
    auto at = [&](int xi, int yi_gl) {
        xi = ((xi % w) + w) % w;
        yi_gl = ((yi_gl % h) + h) % h;
        return heights_.at(xi, h - 1 - yi_gl);
    };
    const int x0 = int(x0f), y0 = int(y0f);
    const float a = at(x0, y0) * (1 - fx) + at(x0 + 1, y0) * fx;
    const float b = at(x0, y0 + 1) * (1 - fx) + at(x0 + 1, y0 + 1) * fx;
    return a * (1 - fy) + b * fy;
}

void TechniqueScene::bind_maps(GLuint program, unsigned needs) const {
    if (needs & kNeedsHeight) glBindTextureUnit(RELIEF_TEX_HEIGHT, height_texture_.id());
    if (needs & kNeedsTangentNormal) glBindTextureUnit(RELIEF_TEX_NORMAL, tangent_normal_texture_.id());
    if (needs & kNeedsObjectNormal) glBindTextureUnit(RELIEF_TEX_OBJECT_NORMAL, object_normal_texture_.id());
    auto set_int = [program](const char* name, int v) {
        const GLint loc = glGetUniformLocation(program, name);
        if (loc >= 0) glProgramUniform1i(program, loc, v);
    };
    auto set_vec2 = [program](const char* name, glm::vec2 v) {
        const GLint loc = glGetUniformLocation(program, name);
        if (loc >= 0) glProgramUniform2f(program, loc, v.x, v.y);
    };
    set_int("u_height_bits", encoding_.bits);
    set_vec2("u_height_size", glm::vec2(float(heights_.width), float(heights_.height)));
    set_vec2("u_uv_tiles", mesh_info_.uv_tiles);
    const GLint loc = glGetUniformLocation(program, "u_height_scale");
    if (loc >= 0) glProgramUniform1f(program, loc, view_.height_scale);
}

void TechniqueScene::bind_uniforms(int width, int height) const {
    uniforms_.upload(make_frame_uniforms(view_, width, height), make_object_uniforms(view_, false));
    uniforms_.bind();
}

}  // namespace relief::renderer
