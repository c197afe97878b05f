// SPDX-License-Identifier: MIT
#pragma once
// What the panes show: the mesh (built-in or a model file loaded in the background), its GPU copy, and the
// technique scene made from it with the map slots and the scene parameters (prepared in the background by
// SceneJobs, uploaded on the UI thread), plus the panes' own meshes (the ground truth's displaced mesh, dense
// meshes) made when their parameters change. Deterministic and scripted runs wait for each job instead.
#include "app/viewer/map_slots.h"
#include "app/viewer/messages.h"
#include "app/viewer/pane_source.h"
#include "app/viewer/scene_jobs.h"
#include "app/viewer/view_cameras.h"
#include "core/params.h"
#include "mesh/mesh.h"
#include "renderer/gpu_mesh.h"
#include "renderer/technique_scene.h"

#include <map>
#include <memory>
#include <string>
#include <vector>

namespace relief::viewer {

/// A shown pane as the scene sees it: its technique, the values it is to draw with, and its scene.
struct ShownPane {
    TechniquePane* technique = nullptr;
    std::string values_key;  ///< the technique id, or "id#2", ... for a copy with its own values
    /// What it draws with: Context::values at values_key, except that the ground truth's min_triangles is raised
    /// to the finest displacement pane's triangles (renderer::truth_values_at_least, as relief render does).
    ParamValues values;
    /// False while `values` wait on what is not known yet: the truth's raise before every other pane's triangle
    /// estimate is (at start-up: no scene to estimate in, programs not built). Its own mesh is not made for
    /// them, neither with the scene nor alone; the pane waits for the values it will keep.
    bool values_settled = true;
    /// "": the base scene (the "scene" values). Else the text of the pane's own scene values (`scene_values`):
    /// it draws in a scene of its own, made from the base scene's mesh and maps, shared by every pane whose scene
    /// values are the same (as renderer::VariantPaneSet does).
    std::string scene_key;
    ParamValues scene_values;
    /// The key of its drawn values (ViewerScene::drawn_values): values_key, "@scene_key" after it for a pane of
    /// its own scene.
    std::string drawn_key() const { return pane_drawn_key(values_key, scene_key); }
    static std::string pane_drawn_key(const std::string& values_key, const std::string& scene_key) {
        return scene_key.empty() ? values_key : values_key + "@" + scene_key;
    }
};

class ViewerScene {
public:
    struct Context {
        MessageLog& messages;
        MapSlots& maps;
        ViewCameras& cameras;                              ///< fitted to each new mesh
        const std::map<std::string, ParamValues>& values;  ///< per pane values key (technique id, "id#2"), and "scene"
        std::string& mesh_name;  ///< the settings' mesh: the built-in name or the model path shown
        SceneJobs::Context jobs;
    };
    explicit ViewerScene(Context context);

    /// A built-in mesh by name, or a model file (in the background; the current mesh stays meanwhile). An
    /// unknown name, or a model that fails while no mesh is shown, gives a message and the sphere.
    void load_mesh(const std::string& name_or_path);
    /// Takes a model that finished loading (each frame).
    void update_model();
    /// Marks the technique scene for remaking (new maps, scene parameters), and the panes' own scenes with it.
    void invalidate() {
        dirty_ = true;
        ++generation_;
    }
    /// Takes a finished preparation and starts the next one when something changed; `shown`: the panes'
    /// techniques, whose lazy maps and own meshes are made with the scene.
    void update(const std::vector<ShownPane>& shown);
    /// Takes a finished pane mesh and starts the next one that `shown` needs for its current values.
    void update_pane_meshes(const std::vector<ShownPane>& shown);

    const mesh::Mesh& mesh() const { return mesh_; }
    const renderer::GpuMesh& gpu_mesh() const { return gpu_mesh_; }
    glm::vec2 mesh_y_range() const { return mesh_y_range_; }  ///< min and max y (the RecolorFromY debug view)
    /// Null before the first preparation ends and for a model without UVs.
    const renderer::TechniqueScene* technique_scene() const { return technique_scene_.get(); }
    renderer::TechniqueScene* technique_scene() {
        return technique_scene_.get();
    }  ///< the panes draw (and cache) with it
    /// The scene a pane of ShownPane::scene_key draws in: the base scene for "", else the pane's own (null
    /// until it is first made, or when it failed).
    renderer::TechniqueScene* scene_for(const std::string& scene_key) const;
    /// That scene has not been made yet (scene_for null for now; after a failed preparation it is null for good).
    bool scene_pending(const std::string& scene_key) const {
        return scene_key.empty() ? !ready_ : !variants_.count(scene_key);
    }
    /// The panes' own scenes now held (the base scene not counted).
    size_t variant_scene_count() const { return variants_.size(); }
    /// A scene of a pane's own is being made.
    bool variants_preparing() const { return jobs_.variants_running() || jobs_.variants_done(); }
    /// Gives every scene of a pane's own the base view's camera and light (each keeps its own height scale).
    void share_view(const renderer::SceneView& view);
    /// A preparation has ended once: the panes draw (before: "preparing").
    bool ready() const { return ready_; }
    /// From a change that needs a new technique scene until the update that puts it in place.
    bool preparing() const { return dirty_ || jobs_.scene_running() || jobs_.scene_done(); }
    /// Per ShownPane::drawn_key, the values its pane draws with (they lag values while the pane's own mesh is made).
    const std::map<std::string, ParamValues>& drawn_values() const { return drawn_values_; }
    const SceneJobs& jobs() const { return jobs_; }

private:
    void set_mesh(mesh::Mesh m, const std::string& name_or_path);
    void take_scene_result();
    void take_variant_result();
    void start_variant_scenes(const std::vector<ShownPane>& shown);
    SceneJobs::SceneInputs scene_inputs(const ParamValues& scene_values, const std::vector<ShownPane>& panes) const;

    Context ctx_;
    SceneJobs jobs_;
    mesh::Mesh mesh_;
    renderer::GpuMesh gpu_mesh_;
    bool mesh_is_builtin_ = true;
    glm::vec2 mesh_y_range_{0.0f, 1.0f};
    bool dirty_ = true;
    bool ready_ = false;
    std::unique_ptr<renderer::TechniqueScene> technique_scene_;
    std::map<std::string, ParamValues> drawn_values_;
    /// The panes' own scenes by scene values text; `generation`: of the inputs they were made from (generation_).
    struct VariantScene {
        std::unique_ptr<renderer::TechniqueScene> scene;  ///< null when its preparation failed
        int generation = 0;
    };
    std::map<std::string, VariantScene> variants_;
    int generation_ = 0;          ///< counts the changes of the base scene's inputs (mesh, maps, scene values)
    int variant_generation_ = 0;  ///< of the variant batch being made
};

}  // namespace relief::viewer
