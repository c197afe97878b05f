// SPDX-License-Identifier: MIT
#include "mesh/mesh_io.h"

#include "core/atomic_file.h"
#include "core/error.h"
#include "mesh/tangents.h"

#include <assimp/Importer.hpp>
#include <assimp/postprocess.h>
#include <assimp/scene.h>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>
#include <glm/gtc/type_ptr.hpp>
#include <tiny_gltf.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <optional>
#include <sstream>
#include <unordered_map>

namespace relief::mesh {

namespace {

std::string lower_extension(const std::string& path) {
    std::string ext = std::filesystem::path(path).extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return char(std::tolower(c)); });
    return ext;
}

/// First line of a library's message, so errors stay one line.
std::string first_line(std::string s) {
    const size_t nl = s.find_first_of("\r\n");
    if (nl != std::string::npos) s.resize(nl);
    while (!s.empty() && (s.back() == ' ' || s.back() == '.')) s.pop_back();
    return s.empty() ? "unreadable" : s;
}

bool finite(glm::vec3 v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }
bool finite(glm::vec2 v) { return std::isfinite(v.x) && std::isfinite(v.y); }

void validate(const std::string& path, const Mesh& m, bool check_normals) {
    if (m.indices.empty()) throw file_error(path, "no triangles (the file holds no faces, or only points and lines)");
    for (size_t i = 0; i < m.vertices.size(); ++i) {
        const Vertex& v = m.vertices[i];
        if (!finite(v.position)) throw file_error(path, "vertex " + std::to_string(i) + " has a non-finite (NaN or inf) position");
        if (check_normals && !finite(v.normal)) throw file_error(path, "vertex " + std::to_string(i) + " has a non-finite normal");
        if (m.has_uvs && !finite(v.uv)) throw file_error(path, "vertex " + std::to_string(i) + " has a non-finite UV");
    }
}

// ---- glTF -------------------------------------------------------------------------------------------

/// Reads accessor element `i` as up to 4 floats (normalized integers mapped to [0,1] or [-1,1]).
class AccessorReader {
public:
    AccessorReader(const std::string& path, const tinygltf::Model& model, int accessor_index) : path_(path) {
        if (accessor_index < 0 || size_t(accessor_index) >= model.accessors.size())
            throw file_error(path, "accessor index out of range");
        acc_ = &model.accessors[size_t(accessor_index)];
        if (acc_->sparse.isSparse) throw file_error(path, "sparse accessors are not supported");
        components_ = tinygltf::GetNumComponentsInType(std::uint32_t(acc_->type));
        component_size_ = tinygltf::GetComponentSizeInBytes(std::uint32_t(acc_->componentType));
        if (components_ <= 0 || component_size_ <= 0) throw file_error(path, "accessor with an unknown type");
        if (acc_->bufferView < 0) {  // all zeros, per the spec
            zeros_ = true;
            return;
        }
        if (size_t(acc_->bufferView) >= model.bufferViews.size()) throw file_error(path, "bufferView index out of range");
        const tinygltf::BufferView& view = model.bufferViews[size_t(acc_->bufferView)];
        if (view.buffer < 0 || size_t(view.buffer) >= model.buffers.size()) throw file_error(path, "buffer index out of range");
        const std::vector<unsigned char>& data = model.buffers[size_t(view.buffer)].data;
        stride_ = size_t(acc_->ByteStride(view));
        if (stride_ == 0 || stride_ == size_t(-1)) throw file_error(path, "accessor with an invalid byte stride");
        base_ = data.data() + view.byteOffset + acc_->byteOffset;
        const size_t needed = acc_->count == 0 ? 0 : (acc_->count - 1) * stride_ + size_t(components_ * component_size_);
        if (view.byteOffset + acc_->byteOffset + needed > data.size() || acc_->byteOffset + needed > view.byteLength)
            throw file_error(path, "accessor runs past the end of its buffer (truncated file?)");
    }
    size_t count() const { return acc_->count; }
    int components() const { return components_; }
    glm::vec4 get(size_t i) const {
        glm::vec4 out(0.0f);
        if (zeros_) return out;
        const unsigned char* p = base_ + i * stride_;
        for (int c = 0; c < std::min(components_, 4); ++c) out[c] = component(p + c * component_size_);
        return out;
    }
    std::uint32_t get_index(size_t i) const {
        if (zeros_) return 0;
        const unsigned char* p = base_ + i * stride_;
        switch (acc_->componentType) {
            case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: return *p;
            case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: { std::uint16_t v; std::memcpy(&v, p, 2); return v; }
            case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT: { std::uint32_t v; std::memcpy(&v, p, 4); return v; }
            default: throw file_error(path_, "index accessor must be unsigned byte, short or int");
        }
    }

private:
    float component(const unsigned char* p) const {
        const bool norm = acc_->normalized;
        switch (acc_->componentType) {
            case TINYGLTF_COMPONENT_TYPE_FLOAT: { float v; std::memcpy(&v, p, 4); return v; }
            case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: return norm ? float(*p) / 255.0f : float(*p);
            case TINYGLTF_COMPONENT_TYPE_BYTE: { const auto v = std::int8_t(*p); return norm ? std::max(float(v) / 127.0f, -1.0f) : float(v); }
            case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: { std::uint16_t v; std::memcpy(&v, p, 2); return norm ? float(v) / 65535.0f : float(v); }
            case TINYGLTF_COMPONENT_TYPE_SHORT: { std::int16_t v; std::memcpy(&v, p, 2); return norm ? std::max(float(v) / 32767.0f, -1.0f) : float(v); }
            case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT: { std::uint32_t v; std::memcpy(&v, p, 4); return float(v); }
            default: throw file_error(path_, "accessor with an unsupported component type");
        }
    }
    std::string path_;
    const tinygltf::Accessor* acc_ = nullptr;
    const unsigned char* base_ = nullptr;
    size_t stride_ = 0;
    int components_ = 0, component_size_ = 0;
    bool zeros_ = false;
};

glm::mat4 node_matrix(const tinygltf::Node& node) {
    if (node.matrix.size() == 16) {
        glm::mat4 m;
        for (int i = 0; i < 16; ++i) glm::value_ptr(m)[i] = float(node.matrix[size_t(i)]);
        return m;
    }
    glm::mat4 m(1.0f);
    if (node.translation.size() == 3)
        m = glm::translate(m, glm::vec3(float(node.translation[0]), float(node.translation[1]), float(node.translation[2])));
    if (node.rotation.size() == 4)
        m *= glm::mat4_cast(glm::quat(float(node.rotation[3]), float(node.rotation[0]), float(node.rotation[1]), float(node.rotation[2])));
    if (node.scale.size() == 3) m = glm::scale(m, glm::vec3(float(node.scale[0]), float(node.scale[1]), float(node.scale[2])));
    return m;
}

struct GltfLoader {
    const std::string& path;
    const tinygltf::Model& model;
    Mesh out;
    MeshReport report;
    bool all_normals = true, all_uvs = true, all_tangents = true;

    void add_primitive(const tinygltf::Primitive& prim, const glm::mat4& world) {
        int mode = prim.mode < 0 ? TINYGLTF_MODE_TRIANGLES : prim.mode;
        if (mode != TINYGLTF_MODE_TRIANGLES && mode != TINYGLTF_MODE_TRIANGLE_STRIP && mode != TINYGLTF_MODE_TRIANGLE_FAN) {
            ++report.dropped_primitives;
            return;
        }
        const auto attr = [&](const char* name) {
            auto it = prim.attributes.find(name);
            return it == prim.attributes.end() ? -1 : it->second;
        };
        if (attr("POSITION") < 0) throw file_error(path, "a primitive has no POSITION attribute");
        AccessorReader pos(path, model, attr("POSITION"));
        const int ni = attr("NORMAL"), ti = attr("TEXCOORD_0"), tgi = attr("TANGENT");
        all_normals &= ni >= 0;
        all_uvs &= ti >= 0;
        all_tangents &= tgi >= 0 && ni >= 0;
        const glm::mat3 normal_m = glm::transpose(glm::inverse(glm::mat3(world)));
        const bool mirrored = glm::determinant(glm::mat3(world)) < 0.0f;
        const auto base = std::uint32_t(out.vertices.size());
        const size_t count = pos.count();
        std::optional<AccessorReader> nrm, tex, tng;
        if (ni >= 0) nrm.emplace(path, model, ni);
        if (ti >= 0) tex.emplace(path, model, ti);
        if (tgi >= 0) tng.emplace(path, model, tgi);
        for (const auto* r : {&nrm, &tex, &tng})
            if (*r && (*r)->count() != count) throw file_error(path, "vertex attributes have different counts");
        for (size_t i = 0; i < count; ++i) {
            Vertex v;
            v.position = glm::vec3(world * glm::vec4(glm::vec3(pos.get(i)), 1.0f));
            if (nrm) {
                const glm::vec3 n = normal_m * glm::vec3(nrm->get(i));
                v.normal = glm::length(n) > 0.0f ? glm::normalize(n) : glm::vec3(0, 0, 1);
            }
            if (tex) {
                const glm::vec4 t = tex->get(i);
                v.uv = glm::vec2(t.x, 1.0f - t.y);  // glTF v runs down the image; Relief's runs up
            }
            if (tng) {
                const glm::vec4 t = tng->get(i);
                const glm::vec3 tw = glm::mat3(world) * glm::vec3(t);
                // The v flip mirrors the UV layout, so the handedness sign flips too.
                v.tangent = glm::vec4(glm::length(tw) > 0.0f ? glm::normalize(tw) : glm::vec3(1, 0, 0), -t.w);
            }
            out.vertices.push_back(v);
        }
        std::vector<std::uint32_t> idx;
        if (prim.indices >= 0) {
            AccessorReader ir(path, model, prim.indices);
            idx.resize(ir.count());
            for (size_t i = 0; i < idx.size(); ++i) {
                idx[i] = ir.get_index(i);
                if (idx[i] >= count) throw file_error(path, "index " + std::to_string(idx[i]) + " is out of range");
            }
        } else {
            idx.resize(count);
            for (size_t i = 0; i < count; ++i) idx[i] = std::uint32_t(i);
        }
        const auto emit = [&](std::uint32_t a, std::uint32_t b, std::uint32_t c) {
            if (mirrored) std::swap(b, c);  // keep counter-clockwise front faces under a mirroring transform
            out.indices.insert(out.indices.end(), {base + a, base + b, base + c});
        };
        if (mode == TINYGLTF_MODE_TRIANGLES) {
            for (size_t i = 0; i + 2 < idx.size(); i += 3) emit(idx[i], idx[i + 1], idx[i + 2]);
        } else if (mode == TINYGLTF_MODE_TRIANGLE_STRIP) {
            for (size_t i = 0; i + 2 < idx.size(); ++i)
                (i % 2 == 0) ? emit(idx[i], idx[i + 1], idx[i + 2]) : emit(idx[i + 1], idx[i], idx[i + 2]);
        } else {
            for (size_t i = 1; i + 1 < idx.size(); ++i) emit(idx[0], idx[i], idx[i + 1]);
        }
        ++report.source_meshes;
    }

    void add_node(int index, const glm::mat4& parent, int depth) {
        if (index < 0 || size_t(index) >= model.nodes.size()) throw file_error(path, "node index out of range");
        if (depth > 256) throw file_error(path, "node hierarchy too deep (a cycle?)");
        const tinygltf::Node& node = model.nodes[size_t(index)];
        const glm::mat4 world = parent * node_matrix(node);
        if (node.mesh >= 0) {
            if (size_t(node.mesh) >= model.meshes.size()) throw file_error(path, "mesh index out of range");
            for (const tinygltf::Primitive& p : model.meshes[size_t(node.mesh)].primitives) add_primitive(p, world);
        }
        for (int child : node.children) add_node(child, world, depth + 1);
    }
};

LoadedMesh load_gltf(const std::string& path, bool binary) {
    tinygltf::TinyGLTF loader;
    tinygltf::Model model;
    std::string err, warn;
    const bool ok = binary ? loader.LoadBinaryFromFile(&model, &err, &warn, path)
                           : loader.LoadASCIIFromFile(&model, &err, &warn, path);
    if (!ok) throw file_error(path, first_line(err.empty() ? "not a valid glTF file" : err));
    GltfLoader g{path, model, {}, {}};
    g.report.format = binary ? "GLB" : "glTF";
    if (!model.scenes.empty()) {
        const size_t scene = model.defaultScene >= 0 && size_t(model.defaultScene) < model.scenes.size() ? size_t(model.defaultScene) : 0;
        for (int n : model.scenes[scene].nodes) g.add_node(n, glm::mat4(1.0f), 0);
    } else {
        for (size_t m = 0; m < model.meshes.size(); ++m)
            for (const tinygltf::Primitive& p : model.meshes[m].primitives) g.add_primitive(p, glm::mat4(1.0f));
    }
    LoadedMesh result{std::move(g.out), g.report};
    result.report.had_normals = g.report.source_meshes > 0 && g.all_normals;
    result.report.had_uvs = g.report.source_meshes > 0 && g.all_uvs;
    result.report.had_tangents = g.report.source_meshes > 0 && g.all_tangents && g.all_uvs;
    return result;
}

// ---- OBJ (Relief's own reader) ---------------------------------------------------------------------
// Assimp's OBJ importer needs ~12 s for a 1M-triangle file on this machine (docs/BENCHMARKS.md); this
// reader handles the subset meshes use (v, vt, vn, f with any of the four index forms, negative indices,
// polygons fanned into triangles; o/g/s/usemtl/mtllib ignored) several times faster.

const char* skip_spaces(const char* p, const char* end) {
    while (p < end && (*p == ' ' || *p == '\t')) ++p;
    return p;
}

bool parse_float(const char*& p, const char* end, float& out) {
    p = skip_spaces(p, end);
    const auto [next, ec] = std::from_chars(p, end, out);
    if (ec != std::errc()) {
        // from_chars rejects a leading '+'; accept it as OBJ writers do emit it.
        if (p < end && *p == '+') {
            ++p;
            return parse_float(p, end, out);
        }
        return false;
    }
    p = next;
    return true;
}

std::string read_whole_file(const std::string& path) {
    std::FILE* f = std::fopen(path.c_str(), "rb");
    if (!f) throw file_error(path, "cannot open for reading");
    std::error_code ec;
    const auto size = std::filesystem::file_size(path, ec);
    std::string text(ec ? 0 : size_t(size), '\0');
    const size_t got = text.empty() ? 0 : std::fread(text.data(), 1, text.size(), f);
    const bool failed = std::ferror(f) != 0;
    std::fclose(f);
    if (failed || got != text.size()) throw file_error(path, "read failed");
    return text;
}

LoadedMesh load_obj(const std::string& path) {
    const std::string text = read_whole_file(path);
    std::vector<glm::vec3> positions, normals;
    std::vector<glm::vec2> uvs;
    LoadedMesh result;
    result.report.format = "obj";
    Mesh& out = result.mesh;
    struct Corner {
        std::int64_t v, t, n;
        bool operator==(const Corner&) const = default;
    };
    struct CornerHash {
        size_t operator()(const Corner& c) const {
            return size_t(std::uint64_t(c.v) * 0x9E3779B97F4A7C15ull ^ std::uint64_t(c.t) * 0xC2B2AE3D27D4EB4Full ^ std::uint64_t(c.n) * 0x165667B19E3779F9ull);
        }
    };
    std::unordered_map<Corner, std::uint32_t, CornerHash> corner_index;
    corner_index.reserve(text.size() / 64);  // about one unique corner per 64 bytes of a typical file
    std::vector<Corner> corners;  // unique corners, in vertex order
    std::vector<std::uint32_t> face;
    bool all_uvs = true, all_normals = true;
    size_t line_number = 0;
    const char* p = text.data();
    const char* const end = p + text.size();
    const auto line_error = [&](const std::string& problem) {
        return file_error(path, "line " + std::to_string(line_number) + ": " + problem);
    };
    while (p < end) {
        const char* line_end = static_cast<const char*>(std::memchr(p, '\n', size_t(end - p)));
        if (!line_end) line_end = end;
        ++line_number;
        const char* q = skip_spaces(p, line_end);
        if (q + 1 < line_end && q[0] == 'v' && (q[1] == ' ' || q[1] == '\t')) {
            glm::vec3 v;
            q += 2;
            if (!parse_float(q, line_end, v.x) || !parse_float(q, line_end, v.y) || !parse_float(q, line_end, v.z))
                throw line_error("bad vertex position");
            positions.push_back(v);
        } else if (q + 2 < line_end && q[0] == 'v' && q[1] == 't' && (q[2] == ' ' || q[2] == '\t')) {
            glm::vec2 t(0.0f);
            q += 3;
            if (!parse_float(q, line_end, t.x)) throw line_error("bad texture coordinate");
            parse_float(q, line_end, t.y);  // 1D texture coordinates have no v
            uvs.push_back(t);
        } else if (q + 2 < line_end && q[0] == 'v' && q[1] == 'n' && (q[2] == ' ' || q[2] == '\t')) {
            glm::vec3 n;
            q += 3;
            if (!parse_float(q, line_end, n.x) || !parse_float(q, line_end, n.y) || !parse_float(q, line_end, n.z))
                throw line_error("bad normal");
            normals.push_back(n);
        } else if (q + 1 < line_end && q[0] == 'f' && (q[1] == ' ' || q[1] == '\t')) {
            q += 2;
            face.clear();
            for (;;) {
                q = skip_spaces(q, line_end);
                if (q >= line_end || *q == '\r' || *q == '#') break;
                std::int64_t idx[3] = {0, 0, 0};
                for (int k = 0; k < 3; ++k) {
                    if (k > 0) {
                        if (q >= line_end || *q != '/') break;
                        ++q;
                        if (q < line_end && *q == '/') continue;  // "a//c": no texture index
                    }
                    const auto [next, ec] = std::from_chars(q, line_end, idx[k]);
                    if (ec != std::errc()) {
                        if (k == 0) throw line_error("bad face index");
                        break;
                    }
                    q = next;
                }
                const auto resolve = [&](std::int64_t i, size_t count, const char* what) -> std::int64_t {
                    if (i == 0) return -1;
                    const std::int64_t r = i > 0 ? i - 1 : std::int64_t(count) + i;
                    if (r < 0 || r >= std::int64_t(count))
                        throw line_error(std::string(what) + " index " + std::to_string(i) + " is out of range");
                    return r;
                };
                Corner c{resolve(idx[0], positions.size(), "vertex"), resolve(idx[1], uvs.size(), "texture"),
                         resolve(idx[2], normals.size(), "normal")};
                if (c.v < 0) throw line_error("bad face index");
                all_uvs &= c.t >= 0;
                all_normals &= c.n >= 0;
                auto [it, inserted] = corner_index.try_emplace(c, std::uint32_t(corners.size()));
                if (inserted) corners.push_back(c);
                face.push_back(it->second);
                while (q < line_end && *q != ' ' && *q != '\t' && *q != '\r') ++q;  // rest of this corner
            }
            if (face.size() < 3) throw line_error("a face needs at least 3 vertices");
            for (size_t k = 1; k + 1 < face.size(); ++k) out.indices.insert(out.indices.end(), {face[0], face[k], face[k + 1]});
        } else if (q < line_end && (*q == 'l' || *q == 'p') && q + 1 < line_end && (q[1] == ' ' || q[1] == '\t')) {
            ++result.report.dropped_primitives;
        }
        p = line_end + 1;
    }
    out.vertices.resize(corners.size());
    for (size_t i = 0; i < corners.size(); ++i) {
        Vertex& v = out.vertices[i];
        v.position = positions[size_t(corners[i].v)];
        if (all_uvs) v.uv = uvs[size_t(corners[i].t)];
        if (all_normals) {
            const glm::vec3 n = normals[size_t(corners[i].n)];
            const float len = glm::length(n);
            v.normal = len > 0.0f ? n / len : n;
        }
    }
    result.report.source_meshes = out.indices.empty() ? 0 : 1;
    result.report.had_uvs = !out.indices.empty() && all_uvs;
    result.report.had_normals = !out.indices.empty() && all_normals;
    result.report.had_tangents = false;
    return result;
}

// ---- Assimp -----------------------------------------------------------------------------------------

LoadedMesh load_with_assimp(const std::string& path) {
    Assimp::Importer importer;
    // Points and lines are removed (they carry no surface); node transforms are baked into the vertices.
    importer.SetPropertyInteger(AI_CONFIG_PP_SBP_REMOVE, aiPrimitiveType_POINT | aiPrimitiveType_LINE);
    const unsigned flags = aiProcess_Triangulate | aiProcess_SortByPType | aiProcess_PreTransformVertices |
                           aiProcess_JoinIdenticalVertices;
    const aiScene* scene = importer.ReadFile(path, flags);
    if (!scene) {
        const std::string e = importer.GetErrorString();
        if (e.find("No suitable reader") != std::string::npos) throw file_error(path, "unknown mesh format");
        if (e.find("No meshes remaining") != std::string::npos || e.find("no meshes") != std::string::npos)
            throw file_error(path, "no triangles (the file holds no faces, or only points and lines)");
        throw file_error(path, first_line(e));
    }
    LoadedMesh result;
    MeshReport& report = result.report;
    report.format = lower_extension(path).substr(std::min<size_t>(1, lower_extension(path).size()));
    Mesh& out = result.mesh;
    bool all_normals = true, all_uvs = true, all_tangents = true;
    for (unsigned mi = 0; mi < scene->mNumMeshes; ++mi) {
        const aiMesh* m = scene->mMeshes[mi];
        if (!(m->mPrimitiveTypes & aiPrimitiveType_TRIANGLE)) {
            ++report.dropped_primitives;
            continue;
        }
        ++report.source_meshes;
        all_normals &= m->HasNormals();
        all_uvs &= m->HasTextureCoords(0);
        all_tangents &= m->HasTangentsAndBitangents();
        const auto base = std::uint32_t(out.vertices.size());
        for (unsigned i = 0; i < m->mNumVertices; ++i) {
            Vertex v;
            v.position = glm::vec3(m->mVertices[i].x, m->mVertices[i].y, m->mVertices[i].z);
            if (m->HasNormals()) v.normal = glm::vec3(m->mNormals[i].x, m->mNormals[i].y, m->mNormals[i].z);
            if (m->HasTextureCoords(0)) v.uv = glm::vec2(m->mTextureCoords[0][i].x, m->mTextureCoords[0][i].y);
            if (m->HasTangentsAndBitangents() && m->HasNormals()) {
                const glm::vec3 t(m->mTangents[i].x, m->mTangents[i].y, m->mTangents[i].z);
                const glm::vec3 b(m->mBitangents[i].x, m->mBitangents[i].y, m->mBitangents[i].z);
                v.tangent = glm::vec4(t, glm::dot(glm::cross(v.normal, t), b) < 0.0f ? -1.0f : 1.0f);
            }
            out.vertices.push_back(v);
        }
        for (unsigned f = 0; f < m->mNumFaces; ++f) {
            const aiFace& face = m->mFaces[f];
            if (face.mNumIndices != 3) continue;  // points/lines left in a mixed mesh
            for (unsigned k = 0; k < 3; ++k) {
                if (face.mIndices[k] >= m->mNumVertices) throw file_error(path, "face index out of range");
                out.indices.push_back(base + face.mIndices[k]);
            }
        }
    }
    report.had_normals = report.source_meshes > 0 && all_normals;
    report.had_uvs = report.source_meshes > 0 && all_uvs;
    report.had_tangents = report.source_meshes > 0 && all_tangents && all_uvs && all_normals;
    return result;
}

}  // namespace

std::string MeshReport::summary() const {
    std::ostringstream s;
    s << format << ": " << source_meshes << (source_meshes == 1 ? " mesh, " : " meshes, ") << triangles
      << " triangles, " << vertices << " vertices";
    if (!had_normals) s << "; normals computed (file had none)";
    if (!had_uvs) s << "; no UVs";
    if (!had_tangents) s << "; no tangents in file";
    if (dropped_primitives) s << "; " << dropped_primitives << " point/line parts dropped";
    return s.str();
}

LoadedMesh load_mesh(const std::string& path, const MeshLoadOptions& options) {
    std::error_code ec;
    if (!std::filesystem::exists(path, ec)) throw file_error(path, "no such file");
    if (std::filesystem::is_directory(path, ec)) throw file_error(path, "is a directory, not a mesh file");
    const std::string ext = lower_extension(path);
    LoadedMesh loaded = ext == ".gltf" ? load_gltf(path, false)
                        : ext == ".glb" ? load_gltf(path, true)
                        : ext == ".obj" && !options.assimp_for_obj ? load_obj(path)
                                                                   : load_with_assimp(path);
    Mesh& m = loaded.mesh;
    m.name = std::filesystem::path(path).stem().string();
    m.has_uvs = loaded.report.had_uvs;
    m.has_normals = true;
    m.has_tangents = loaded.report.had_tangents;
    // Positions first: normals computed from NaN positions would hide the real problem.
    validate(path, m, loaded.report.had_normals);
    if (!loaded.report.had_normals) compute_vertex_normals(m);
    loaded.report.triangles = m.triangle_count();
    loaded.report.vertices = m.vertices.size();
    return loaded;
}

void require_uvs(const LoadedMesh& loaded, const std::string& path, const std::string& purpose) {
    if (!loaded.mesh.has_uvs) throw file_error(path, "has no UVs (needed for " + purpose + ")");
}

void save_obj(const std::string& path, const Mesh& mesh) {
    write_file_atomically(path, [&](const std::string& temp) {
        std::FILE* f = std::fopen(temp.c_str(), "wb");
        if (!f) throw file_error(path, "cannot write");
        std::string buf;
        buf.reserve(1 << 20);
        char line[160];
        const auto flush = [&](bool force) {
            if (buf.size() > (1u << 20) || force) {
                std::fwrite(buf.data(), 1, buf.size(), f);
                buf.clear();
            }
        };
        buf += "# written by relief\ns 1\n";  // one smoothing group: importers keep the normals smooth
        for (const Vertex& v : mesh.vertices) {
            buf.append(line, size_t(std::snprintf(line, sizeof line, "v %.7g %.7g %.7g\n", v.position.x, v.position.y, v.position.z)));
            flush(false);
        }
        if (mesh.has_uvs)
            for (const Vertex& v : mesh.vertices) {
                buf.append(line, size_t(std::snprintf(line, sizeof line, "vt %.7g %.7g\n", v.uv.x, v.uv.y)));
                flush(false);
            }
        for (const Vertex& v : mesh.vertices) {
            buf.append(line, size_t(std::snprintf(line, sizeof line, "vn %.6g %.6g %.6g\n", v.normal.x, v.normal.y, v.normal.z)));
            flush(false);
        }
        for (size_t t = 0; t + 2 < mesh.indices.size(); t += 3) {
            const unsigned a = mesh.indices[t] + 1, b = mesh.indices[t + 1] + 1, c = mesh.indices[t + 2] + 1;
            const int n = mesh.has_uvs ? std::snprintf(line, sizeof line, "f %u/%u/%u %u/%u/%u %u/%u/%u\n", a, a, a, b, b, b, c, c, c)
                                       : std::snprintf(line, sizeof line, "f %u//%u %u//%u %u//%u\n", a, a, b, b, c, c);
            buf.append(line, size_t(n));
            flush(false);
        }
        flush(true);
        const bool ok = std::ferror(f) == 0;
        if (std::fclose(f) != 0 || !ok) throw file_error(path, "write failed");
    });
}

void save_gltf(const std::string& path, const Mesh& mesh) {
    const bool binary = lower_extension(path) == ".glb";
    tinygltf::Model model;
    tinygltf::Buffer buffer;
    const auto append = [&buffer](const void* data, size_t bytes) {
        const size_t offset = buffer.data.size();
        buffer.data.resize(offset + bytes);
        std::memcpy(buffer.data.data() + offset, data, bytes);
        while (buffer.data.size() % 4) buffer.data.push_back(0);
        return offset;
    };
    std::vector<float> positions, normals, uvs;
    positions.reserve(mesh.vertices.size() * 3);
    glm::vec3 lo(std::numeric_limits<float>::max()), hi(-std::numeric_limits<float>::max());
    for (const Vertex& v : mesh.vertices) {
        positions.insert(positions.end(), {v.position.x, v.position.y, v.position.z});
        normals.insert(normals.end(), {v.normal.x, v.normal.y, v.normal.z});
        uvs.insert(uvs.end(), {v.uv.x, 1.0f - v.uv.y});
        lo = glm::min(lo, v.position);
        hi = glm::max(hi, v.position);
    }
    struct Part {
        const void* data;
        size_t bytes;
        int type, component, target;
        size_t count;
    };
    std::vector<Part> parts = {
        {mesh.indices.data(), mesh.indices.size() * 4, TINYGLTF_TYPE_SCALAR, TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT,
         TINYGLTF_TARGET_ELEMENT_ARRAY_BUFFER, mesh.indices.size()},
        {positions.data(), positions.size() * 4, TINYGLTF_TYPE_VEC3, TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TARGET_ARRAY_BUFFER, mesh.vertices.size()},
        {normals.data(), normals.size() * 4, TINYGLTF_TYPE_VEC3, TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TARGET_ARRAY_BUFFER, mesh.vertices.size()},
    };
    if (mesh.has_uvs)
        parts.push_back({uvs.data(), uvs.size() * 4, TINYGLTF_TYPE_VEC2, TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TARGET_ARRAY_BUFFER, mesh.vertices.size()});
    for (const Part& p : parts) {
        tinygltf::BufferView view;
        view.buffer = 0;
        view.byteLength = p.bytes;
        view.byteOffset = append(p.data, p.bytes);
        view.target = p.target;
        model.bufferViews.push_back(view);
        tinygltf::Accessor acc;
        acc.bufferView = int(model.bufferViews.size() - 1);
        acc.componentType = p.component;
        acc.type = p.type;
        acc.count = p.count;
        model.accessors.push_back(acc);
    }
    model.accessors[1].minValues = {lo.x, lo.y, lo.z};
    model.accessors[1].maxValues = {hi.x, hi.y, hi.z};
    model.buffers.push_back(std::move(buffer));
    tinygltf::Primitive prim;
    prim.indices = 0;
    prim.attributes["POSITION"] = 1;
    prim.attributes["NORMAL"] = 2;
    if (mesh.has_uvs) prim.attributes["TEXCOORD_0"] = 3;
    prim.mode = TINYGLTF_MODE_TRIANGLES;
    tinygltf::Mesh gm;
    gm.name = mesh.name;
    gm.primitives.push_back(prim);
    model.meshes.push_back(gm);
    tinygltf::Node node;
    node.mesh = 0;
    model.nodes.push_back(node);
    tinygltf::Scene scene;
    scene.nodes = {0};
    model.scenes.push_back(scene);
    model.defaultScene = 0;
    model.asset.version = "2.0";
    model.asset.generator = "relief";
    std::ostringstream stream;
    tinygltf::TinyGLTF writer;
    if (!writer.WriteGltfSceneToStream(&model, stream, false, binary)) throw file_error(path, "glTF serialisation failed");
    const std::string bytes = stream.str();
    write_bytes_atomically(path, std::span<const std::uint8_t>(reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size()));
}

}  // namespace relief::mesh
