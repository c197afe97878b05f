// SPDX-License-Identifier: MIT
#pragma once
// The viewer's background work on what the panes show, each a BackgroundJob of its own so the UI never waits:
// loading a model file (Assimp and tangents, in a child process when there is a loader), preparing a technique
// scene (its maps, programs' inputs and the shown panes' own meshes) and a pane's own mesh for changed
// parameters. One job of each kind at a time. The viewer hands in copies of what a job needs and takes the
// result once it is done; the state the panes show stays the viewer's.
//
// Waiting runs (deterministic, --wait-for-scene: scripted runs and goldens) wait for each job as it starts,
// so the frame that asked for it shows it whatever the machine's speed.
#include "app/viewer/background_job.h"
#include "core/params.h"
#include "mesh/mesh_io.h"
#include "renderer/technique_scene.h"

#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace relief::viewer {

class SceneJobs {
public:
    struct Context {
        std::string mesh_loader;  ///< ViewerOptions::mesh_loader (empty: load in this process)
        bool allow_files_outside_folder = false;
        std::function<void(const std::string& job)> job_hook;  ///< called with "model", "scene", "pane mesh"
        bool wait = false;                                     ///< wait for each job as it starts (see above)
    };
    explicit SceneJobs(Context context) : context_(std::move(context)) {}

    /// True when every job is waited for as it starts: the caller takes its result at once.
    bool waits() const { return context_.wait; }
    /// True while any job runs.
    bool busy() const {
        return model_job_.running() || scene_job_.running() || variant_job_.running() || pane_mesh_job_.running();
    }

    // --- model files
    /// Starts loading `path`, or, while another load has not been taken, remembers it to start next (the
    /// latest request wins).
    void load_model(const std::string& path);
    /// From load_model until the last requested load is taken.
    bool model_loading() const { return model_job_.running() || model_job_.done() || queued_model_.has_value(); }
    /// The file loading now (for labels).
    const std::string& model_path() const { return model_path_; }
    struct ModelLoad {
        std::string path;
        std::unique_ptr<mesh::LoadedMesh> loaded;  ///< null when it failed or stopped
        std::string error;                         ///< "path: problem" when it failed
    };
    /// Once a load ended: its result; a queued request starts then. Empty while it runs (or none was asked).
    std::optional<ModelLoad> take_model();

    // --- technique scenes
    /// What a scene preparation starts from, copied for the job's thread.
    struct SceneInputs {
        std::shared_ptr<const mesh::Mesh> model;  ///< a loaded model; null: the built-in mesh `builtin_name`
        std::string builtin_name;
        ParamValues scene_params;
        renderer::SceneMaps maps;
        unsigned maps_ahead = 0;  ///< lazy map kinds a shown pane needs: made with the rest
        std::vector<std::pair<std::string, ParamValues>> pane_values;  ///< the shown panes, for their own meshes
    };
    /// Starts a preparation (one at a time: the caller starts the next once this one is taken).
    void start_scene(SceneInputs inputs);
    bool scene_running() const { return scene_job_.running(); }
    bool scene_done() const { return scene_job_.done(); }
    /// Once done: the prepared data (null when it failed or stopped; see `error`).
    std::unique_ptr<renderer::TechniqueSceneData> take_scene(std::string* error) {
        return scene_job_.take_result(error);
    }

    // --- the panes' own scenes (variant panes with scene values of their own: `--pane pom:height_bits=8`)
    /// Scenes made from the base scene's inputs with other scene values, keyed by those values' text.
    struct VariantScenes {
        std::vector<std::pair<std::string, renderer::TechniqueSceneData>> scenes;
    };
    /// Starts preparing one scene per entry (key, inputs), one batch at a time, beside a base preparation.
    void start_variant_scenes(std::vector<std::pair<std::string, SceneInputs>> inputs);
    bool variants_running() const { return variant_job_.running(); }
    bool variants_done() const { return variant_job_.done(); }
    std::unique_ptr<VariantScenes> take_variant_scenes(std::string* error) { return variant_job_.take_result(error); }

    // --- a pane's own mesh (ground truth, dense meshes) for changed parameters
    struct PaneMesh {
        std::string id, key;  ///< the technique, and the scene's key for the mesh (its cache key first)
        ParamValues values;
        mesh::Mesh mesh;
    };
    /// Starts making technique `id`'s mesh for `values` on a copy of `scene`'s CPU data (one at a time).
    void start_pane_mesh(const renderer::TechniqueSceneData& scene, const std::string& id, const ParamValues& values);
    bool pane_mesh_running() const { return pane_mesh_job_.running(); }
    /// From start_pane_mesh until its result is taken.
    bool pane_mesh_preparing() const { return pane_mesh_job_.running() || pane_mesh_job_.done(); }
    bool pane_mesh_done() const { return pane_mesh_job_.done(); }
    std::unique_ptr<PaneMesh> take_pane_mesh(std::string* error) { return pane_mesh_job_.take_result(error); }

private:
    void start_model(const std::string& path);

    Context context_;
    BackgroundJob<mesh::LoadedMesh> model_job_;
    std::string model_path_;
    std::optional<std::string> queued_model_;  ///< asked for while another loaded: loaded next
    BackgroundJob<renderer::TechniqueSceneData> scene_job_;
    BackgroundJob<VariantScenes> variant_job_;
    BackgroundJob<PaneMesh> pane_mesh_job_;
};

}  // namespace relief::viewer
