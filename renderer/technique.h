// SPDX-License-Identifier: MIT
#pragma once
// The technique interface: what every surface-detail technique declares about itself (TechniqueInfo, as
// data), the parameter values a caller sets (ParamValues, parsed from `--set id.key=value` or set by a
// viewer's widgets), and the object that draws it (Technique).
//
// One technique = one folder renderer/techniques/<id>/ (its TechniqueInfo and draw code) plus
// shaders/techniques/<id>/. renderer/techniques/registry.cpp lists them all in one table. The viewer, the
// `relief render`/`relief bench` commands and the tests read the same declarations.
//
// Drawing: Technique::draw() draws the scene's mesh into the CURRENTLY BOUND framebuffer (the caller binds a
// RenderTarget or a window's default framebuffer, sets the viewport and clears). It sets all the GL state it
// needs (PipelineState) and leaves the program unbound.
//
// Height convention (all techniques, the ground truth included): shaders/common/height_convention.h.
#include "mesh/mesh.h"
#include "renderer/gl/objects.h"
#include "renderer/scene.h"
#include "renderer/shader_loader.h"

#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace relief::renderer {

class TechniqueScene;        // renderer/technique_scene.h
struct TechniqueSceneData;   // renderer/technique_scene.h

// ---------------------------------------------------------------------------------------------------------
// Declarations (plain data)

enum class ParamType { Float, Int, Bool, Choice };

/// One parameter, declared once. Values are held as double; Int and Choice values are whole numbers (a
/// Choice's value is the index into `choices`), Bool is 0 or 1.
struct ParamSpec {
    ParamSpec() = default;
    /// All fields in order; the trailing ones may be left out: {key, label, type, default, min, max, step, help,
    /// uniform, choices, define}.
    ParamSpec(std::string key_, std::string label_, ParamType type_, double default_value_, double min_, double max_,
              double step_, std::string help_, std::string uniform_ = "", std::vector<std::string> choices_ = {},
              std::string define_ = "")
        : key(std::move(key_)), label(std::move(label_)), type(type_), default_value(default_value_), min(min_), max(max_),
          step(step_), help(std::move(help_)), uniform(std::move(uniform_)), choices(std::move(choices_)),
          define(std::move(define_)) {}

    std::string key;      ///< "steps": set as `--set pom.steps=32`
    std::string label;    ///< "Max steps": for UI widgets
    ParamType type = ParamType::Float;
    double default_value = 0;
    double min = 0, max = 1;   ///< inclusive range (Bool: 0..1, Choice: 0..choices.size()-1)
    double step = 0;      ///< UI step (0 = continuous)
    std::string help;     ///< one sentence
    std::string uniform;  ///< the GLSL uniform it sets ("" = used on the CPU side only); float uniform for
                          ///< Float, int uniform for Int/Bool/Choice
    std::vector<std::string> choices;  ///< Choice only: names accepted by --set (or the index)
    /// Bool/Choice only, instead of `uniform`: a compile-time variant. Every value gets its own program built
    /// with `#define <define> <value index>` (the program catalog lists them all); no run-time switch.
    std::string define;
};

/// Maps a technique samples (bit flags).
enum MapNeed : unsigned {
    kNeedsNoMaps = 0,
    kNeedsHeight = 1u << 0,               ///< height map, h in [0,1] (quantised as the scene says)
    kNeedsTangentNormal = 1u << 1,        ///< tangent-space normal map (OpenGL style, +Y = +v)
    kNeedsObjectNormal = 1u << 2,         ///< object-space normal map
    kNeedsConeMap = 1u << 3,              ///< cone ratios (Dummer), made from the heights on first use
    kNeedsRelaxedConeMap = 1u << 4,       ///< relaxed cone ratios (Policarpo), made from the heights on first use
};

/// The geometry a technique draws.
enum class MeshForm {
    Triangles,    ///< the scene mesh as it is
    Dense,        ///< a densely subdivided version of it (vertex-shader displacement)
    Patches,      ///< the scene mesh as 3-vertex patches (tessellation)
    GroundTruth,  ///< finely tessellated and displaced on the CPU
};

struct TechniqueInfo {
    std::string id;            ///< "pom": lower case, used in --techniques and --set
    std::string display_name;  ///< "Parallax occlusion mapping"
    std::string short_name;    ///< pane label, <= 12 characters ("POM")
    std::string explanation;   ///< 3-6 sentences for students: what it does, what it cannot do, what it costs
    std::vector<ParamSpec> params;
    unsigned maps = kNeedsNoMaps;  ///< MapNeed flags
    MeshForm mesh_form = MeshForm::Triangles;
    bool is_ground_truth = false;  ///< the reference every other pane's error is measured against

    const ParamSpec* find_param(const std::string& key) const;
};

/// "steps (int 4..256, default 32), shadows (bool), basis (choice: vertex|triangle)": for error messages.
std::string describe_params(const TechniqueInfo& info);

// ---------------------------------------------------------------------------------------------------------
// Values

/// The current values of one technique's (or the scene's) parameters; starts at the declared defaults.
class ParamValues {
public:
    ParamValues() = default;
    explicit ParamValues(const TechniqueInfo& info);

    const std::string& owner_id() const { return owner_id_; }
    const std::vector<ParamSpec>& specs() const { return specs_; }

    /// Parses `text` for `key` ("32", "0.5", "true"/"false"/"on"/"off"/"1"/"0", or a choice name) and
    /// range-checks it. Throws relief::Error with one line: an unknown key lists the valid keys with their
    /// ranges; a bad or out-of-range value names the range.
    void set_text(const std::string& key, const std::string& text);
    /// Sets a numeric value (UI widgets); throws like set_text when out of range or unknown.
    void set(const std::string& key, double value);

    double get(const std::string& key) const;  ///< throws relief::Error for an unknown key
    float get_float(const std::string& key) const { return float(get(key)); }
    int get_int(const std::string& key) const { return int(get(key)); }
    bool get_bool(const std::string& key) const { return get(key) != 0.0; }
    /// A Choice parameter's current name.
    const std::string& get_choice(const std::string& key) const;

    /// "steps=32 shadows=off": every value, for labels and benchmark records.
    std::string to_string() const;
    /// Sets every spec's uniform on `program` (glProgramUniform*); uniforms the program lacks are skipped.
    void apply_uniforms(GLuint program) const;

private:
    const ParamSpec& spec(const std::string& key) const;
    std::string owner_id_;
    std::vector<ParamSpec> specs_;
    std::map<std::string, double> values_;
};

/// Parses repeated `--set id.key=value` arguments into `values` (keyed by owner id: technique ids and
/// "scene"). Throws relief::Error "--set id.key=value: problem"; an unknown id lists the valid ids.
void apply_set_arguments(const std::vector<std::string>& set_arguments, std::map<std::string, ParamValues>& values);

// ---------------------------------------------------------------------------------------------------------
// Drawing

/// What one draw produced (for the cost column).
struct DrawStats {
    std::uint64_t triangles_submitted = 0;  ///< triangles sent to the GPU (before GS/tessellation amplification)
    std::uint64_t triangles_drawn = 0;      ///< triangles rasterised (after amplification; estimated for
                                            ///< adaptive tessellation: upper bound from the max level)
};

/// Everything one draw reads. `scene` owns the meshes, maps (GPU textures) and the view.
struct DrawInputs {
    const TechniqueScene& scene;
    const ParamValues& params;   ///< this technique's values
    int width = 0, height = 0;   ///< target size in pixels (for the aspect ratio and screen-space metrics)
};

/// A technique ready to draw: programs built, per-technique GPU data (dense or displaced meshes) made on
/// demand and cached. Not copyable; needs the GL context it was made in.
class Technique {
public:
    virtual ~Technique() = default;
    virtual const TechniqueInfo& info() const = 0;
    /// Every program and variant this technique can use (the program catalog lists them; the shader test
    /// links them all).
    virtual std::vector<ProgramDesc> programs() const = 0;
    /// Builds the programs; call once after creation. Throws ShaderError.
    virtual void build(const ShaderLibrary& shaders) = 0;
    /// Draws into the currently bound framebuffer (see the top of this file).
    virtual DrawStats draw(const DrawInputs& inputs) = 0;

    /// A mesh this technique draws instead of the scene's (dense, displaced), made ahead of draw().
    struct PreparedMesh {
        std::string key;  ///< put it in TechniqueSceneData::prepared_meshes under this key
        mesh::Mesh mesh;
    };
    /// The CPU part of drawing `scene` with `values`, done ahead on any thread (it reads only its arguments,
    /// no GL): draw() then finds the mesh in the scene's prepared meshes and only uploads it. Nothing for
    /// techniques that draw the scene's mesh.
    virtual std::optional<PreparedMesh> prepare_mesh(const TechniqueSceneData& scene, const ParamValues& values) const {
        (void)scene;
        (void)values;
        return std::nullopt;
    }
    /// The key prepare_mesh would file its mesh under, without making the mesh (cheap); nullopt for
    /// techniques that draw the scene's mesh. Two values with the same key draw the same mesh.
    virtual std::optional<std::string> prepared_mesh_key(const TechniqueSceneData& scene, const ParamValues& values) const {
        (void)scene;
        (void)values;
        return std::nullopt;
    }
};

}  // namespace relief::renderer
