// SPDX-License-Identifier: MIT
#pragma once
// The one scene every technique pane draws: a mesh, its view (camera, light, material, height scale s) and
// the maps made from one height map (height at the chosen quantisation, tangent-space normal map,
// object-space normal map), on the CPU and uploaded to GL. Techniques only read it.
#include "maps/image.h"
#include "mesh/mesh.h"
#include "renderer/gpu_mesh.h"
#include "renderer/scene.h"
#include "renderer/technique.h"

#include <map>
#include <optional>
#include <string>

namespace relief::renderer {

/// The scene's own parameters (`--set scene.key=value`): quantisation, height scale, map size, specular model.
const TechniqueInfo& scene_param_info();

/// GLSL uniform names every technique program may declare (shaders/techniques/common/surface.glsl); the
/// scene sets them on each program with bind_maps().
struct HeightEncoding {
    int bits = 16;  ///< 8: R8, 16: R16 (hardware-filtered); 24: RGB8, 32: RGBA8 packed (seed 3.2), filtered in the shader
};

/// How the scene's meshes carry UVs: the height map repeats `uv_tiles` times over the mesh's UV range
/// [0, uv_tiles]; the object-space map covers the whole range once.
struct SceneMeshInfo {
    std::string name;
    glm::vec2 uv_tiles{1.0f};
};

/// Maps given to a scene instead of its own (scene.heightmap): `heights` one channel in [0,1] (channel 0
/// is used if it has more), row 0 = top; `tangent_normals` encoded as maps::to_float of the 8-bit codes
/// (maps/normal_encoding.h), 3 or more channels. An empty `heights` means the scene's own; an empty
/// `tangent_normals` is derived from the heights. Both repeat `uv_tiles` times over the mesh (see SceneMeshInfo).
struct SceneMaps {
    maps::ImageF heights{};
    maps::ImageF tangent_normals{};
    /// An object-space normal map (an object-space bake), encoded like tangent_normals, covering the mesh's
    /// UV range [0, uv_tiles] once. Empty: baked from the tangent-space map when a technique needs it.
    maps::ImageF object_normals{};
    /// A colour map, samples as stored in the file (sRGB-encoded, [0,1]; 1 channel = grey, 3 or 4 = RGB),
    /// repeating like the heights. Empty: the material's base colour.
    maps::ImageF albedo{};
};

/// Everything a TechniqueScene holds on the CPU: the mesh with its tangents, the view, the quantised heights
/// and the normal maps. Made by prepare_technique_scene with no GL call, so a caller may make it on any
/// thread (the viewer does it in the background) and upload it with TechniqueScene(data) on the GL thread.
struct TechniqueSceneData {
    SceneMeshInfo mesh_info;
    bool builtin = true;
    mesh::Mesh cpu_mesh;
    SceneView view;
    HeightEncoding encoding;
    maps::ImageF heights;
    maps::Image8 tangent_normals;
    maps::Image8 object_normals;  ///< empty unless asked for (else baked on first use, on the GL thread)
    maps::Image8 albedo;          ///< sRGB codes, RGB; empty = the material's base colour
    std::string cache_key;
    /// Meshes techniques draw instead of cpu_mesh (Technique::prepare_mesh), by key; each is uploaded and
    /// dropped on its technique's first draw.
    std::map<std::string, mesh::Mesh> prepared_meshes;

    /// The mesh at `density` times the subdivision (same UV layout), with its displacement data
    /// (mesh/displacement.h); density 1 = cpu_mesh. See TechniqueScene.
    mesh::Mesh make_mesh(int density) const;
    /// One displacement normal per position and agreed heights on UV seams, for these heights.
    std::vector<mesh::DisplacementVertex> displacement_frames(const mesh::Mesh& m) const;
    /// The height a vertex is displaced by: the map's, or on a seam the agreed one (as the shaders do).
    float displacement_height(const mesh::Vertex& v, const mesh::DisplacementVertex& d) const;
    /// Bilinear sample of `heights` with GL_REPEAT/GL_LINEAR semantics (the GPU's sampling of the height map).
    float sample_height(glm::vec2 uv) const;
    float height_scale() const { return view.height_scale; }
};

/// The CPU part of the TechniqueScene constructors below (same arguments, same errors), plus the
/// object-space normal map when `object_normals` is set.
TechniqueSceneData prepare_technique_scene(const std::string& mesh_name, const ParamValues& scene_params,
                                           const SceneMaps& maps = {}, bool object_normals = false);
TechniqueSceneData prepare_technique_scene(mesh::Mesh mesh, const ParamValues& scene_params, const SceneMaps& maps = {},
                                           bool object_normals = false);

class TechniqueScene {
public:
    /// Uploads prepared data (the mesh and the maps). Needs a current context.
    explicit TechniqueScene(TechniqueSceneData data);
    /// `mesh_name`: a built-in mesh (plane, sphere, cube, torus) or "mirrored-plane" (right half's u mirrored,
    /// for the handedness test). `scene_params` must come from scene_param_info(). Needs a current context.
    TechniqueScene(const std::string& mesh_name, const ParamValues& scene_params, const SceneMaps& maps = {});
    /// Any mesh with UVs (throws relief::Error otherwise); normals and tangents are computed when missing.
    /// The maps repeat over its UVs (uv_tiles: ceil of the largest uv, at least 1; the object-space map covers
    /// [0, uv_tiles], so UVs below 0 get no object-space normals); make_mesh(density) subdivides each triangle
    /// into density² (capped so the result stays under kMaxDenseTriangles).
    TechniqueScene(mesh::Mesh mesh, const ParamValues& scene_params, const SceneMaps& maps = {});
    static constexpr size_t kMaxDenseTriangles = 2'000'000;

    /// The CPU side: everything but the GL objects (techniques' mesh hooks read it).
    const TechniqueSceneData& data() const { return data_; }
    const std::string& mesh_name() const { return data_.mesh_info.name; }
    const SceneMeshInfo& mesh_info() const { return data_.mesh_info; }
    const mesh::Mesh& cpu_mesh() const { return data_.cpu_mesh; }
    /// The scene mesh at `density` times the subdivision (same UV layout); density 1 = cpu_mesh().
    mesh::Mesh make_mesh(int density) const { return data_.make_mesh(density); }
    const GpuMesh& gpu_mesh() const { return gpu_mesh_; }

    SceneView& view() { return data_.view; }
    const SceneView& view() const { return data_.view; }
    float height_scale() const { return data_.view.height_scale; }

    /// The heights every technique and the ground truth use, already quantised to height_bits (single
    /// channel, row 0 = top = v 1, repeating).
    const maps::ImageF& heights() const { return data_.heights; }
    int height_bits() const { return data_.encoding.bits; }
    /// Bilinear sample with GL_REPEAT/GL_LINEAR semantics (matches the GPU's sampling of the height map).
    float sample_height(glm::vec2 uv) const { return data_.sample_height(uv); }

    /// Hands over (and forgets) a mesh prepared under `key`; nullopt if there is none.
    std::optional<mesh::Mesh> take_prepared_mesh(const std::string& key) const;
    /// Files a mesh made ahead (Technique::prepare_mesh, e.g. on a viewer job) for its technique's next draw.
    void add_prepared_mesh(std::string key, mesh::Mesh mesh) const { data_.prepared_meshes[std::move(key)] = std::move(mesh); }
    bool has_prepared_mesh(const std::string& key) const { return data_.prepared_meshes.count(key) != 0; }
    /// Forgets the prepared meshes whose keys start with `prefix` (ones made for values no longer wanted).
    void drop_prepared_meshes(const std::string& prefix) const {
        std::erase_if(data_.prepared_meshes, [&](const auto& entry) { return entry.first.rfind(prefix, 0) == 0; });
    }
    size_t prepared_mesh_count() const { return data_.prepared_meshes.size(); }

    const maps::Image8& tangent_normal_map() const { return data_.tangent_normals; }
    /// Baked on first use (bake_object_normals costs ~0.7 s at 512²): only techniques that need it pay.
    const maps::Image8& object_normal_map() const;

    /// The cone ratios of the heights (maps::cone_ratio_map, tiling), Dummer's or the relaxed ones; made on first
    /// use (bind_maps with kNeedsConeMap / kNeedsRelaxedConeMap, or here) and kept, with the time it took.
    const maps::ImageF& cone_ratios(bool relaxed) const;
    double cone_build_ms(bool relaxed) const { return cone_ms_[relaxed ? 1 : 0]; }
    static constexpr int kConeRadius = 16;  ///< texels searched around each texel for its cone

    /// Binds the maps `needs` asks for (and the albedo map, if any) at the units of shared_layout.h and sets the surface uniforms
    /// (u_height_bits, u_height_size, u_uv_tiles, u_height_scale) on `program`.
    void bind_maps(GLuint program, unsigned needs) const;
    /// Changes whenever anything a technique may have derived from the scene changes (mesh, heights, s).
    const std::string& cache_key() const { return data_.cache_key; }
    /// Uploads the frame/object uniform blocks for a width x height target and binds them.
    void bind_uniforms(int width, int height) const;

private:
    void ensure_object_normals() const;

    mutable TechniqueSceneData data_;  ///< mutable: object_normals is baked on first use, prepared meshes are taken
    GpuMesh gpu_mesh_;
    gl::Texture height_texture_, tangent_normal_texture_, albedo_texture_;
    mutable gl::Texture object_normal_texture_;
    mutable maps::ImageF cone_ratios_[2];  ///< [0] Dummer, [1] relaxed; empty until first use
    mutable gl::Texture cone_texture_[2];
    mutable double cone_ms_[2] = {0.0, 0.0};
    void ensure_cone_map(bool relaxed) const;
    SceneUniforms uniforms_;
};

}  // namespace relief::renderer
