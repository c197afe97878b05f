// SPDX-License-Identifier: MIT
#include "app/viewer/scene_jobs.h"

#include "core/error.h"
#include "mesh/isolated_load.h"
#include "mesh/tangents.h"
#include "renderer/technique.h"
#include "renderer/techniques/registry.h"

namespace relief::viewer {

void SceneJobs::load_model(const std::string& path) {
    // One load at a time: a request while one runs waits for it (the latest request wins).
    if (model_job_.running() || model_job_.done()) queued_model_ = path;
    else start_model(path);
}

void SceneJobs::start_model(const std::string& path) {
    model_path_ = path;
    const std::function<void(const std::string&)> hook = context_.job_hook;
    mesh::MeshLoadOptions load_options;
    load_options.allow_files_outside_folder = context_.allow_files_outside_folder;
    model_job_.start("model", [path, hook, load_options, loader = context_.mesh_loader](JobControl&) {
        if (hook) hook("model");
        // throws "path: problem"; in a child process when the viewer has a loader (a crash there is an error here)
        mesh::LoadedMesh loaded = mesh::load_mesh_isolated(path, load_options, loader);
        if (loaded.mesh.has_uvs && !loaded.mesh.has_tangents) mesh::compute_tangents(loaded.mesh);
        return loaded;
    });
    if (context_.wait) model_job_.wait();
}

std::optional<SceneJobs::ModelLoad> SceneJobs::take_model() {
    if (!model_job_.done()) return std::nullopt;
    ModelLoad load;
    load.path = model_path_;
    load.loaded = model_job_.take_result(&load.error);
    if (!load.loaded && load.error.empty()) load.error = model_path_ + ": loading stopped";
    if (queued_model_) {
        const std::string next = std::move(*queued_model_);
        queued_model_.reset();
        start_model(next);
    }
    return load;
}

namespace {

// A technique scene from `in`, with the shown panes' own meshes (on the job's thread).
renderer::TechniqueSceneData prepare_scene(const SceneJobs::SceneInputs& in, JobControl& control) {
    renderer::TechniqueSceneData data =
        in.model ? renderer::prepare_technique_scene(*in.model, in.scene_params, in.maps, in.maps_ahead)
                 : renderer::prepare_technique_scene(in.builtin_name, in.scene_params, in.maps, in.maps_ahead);
    for (const auto& [id, values] : in.pane_values) {
        if (control.cancelled()) throw Cancelled{};
        const std::unique_ptr<renderer::Technique> technique = renderer::make_technique(id);
        // Once per mesh: two panes may draw one (the truth pane and the heat map's reference).
        if (const std::optional<std::string> key = technique->prepared_mesh_key(data, values);
            key && data.prepared_meshes.count(*key))
            continue;
        std::optional<renderer::Technique::PreparedMesh> m = technique->prepare_mesh(data, values);
        if (m) data.prepared_meshes[m->key] = std::move(m->mesh);
    }
    return data;
}

}  // namespace

void SceneJobs::start_scene(SceneInputs inputs) {
    // Everything is copied in: the job (tangents, maps, the object-space bake, the panes' own meshes) runs on its
    // own thread. The panes' meshes are made by a fresh instance of each technique (the viewer's own may be
    // rebuilt by hot reload meanwhile).
    auto in = std::make_shared<const SceneInputs>(std::move(inputs));
    const std::function<void(const std::string&)> hook = context_.job_hook;
    scene_job_.start("scene", [in, hook](JobControl& control) {
        if (hook) hook("scene");
        return prepare_scene(*in, control);
    });
    if (context_.wait) scene_job_.wait();
}

void SceneJobs::start_variant_scenes(std::vector<std::pair<std::string, SceneInputs>> inputs) {
    auto in = std::make_shared<const std::vector<std::pair<std::string, SceneInputs>>>(std::move(inputs));
    const std::function<void(const std::string&)> hook = context_.job_hook;
    variant_job_.start("pane scenes", [in, hook](JobControl& control) {
        if (hook) hook("scene");
        VariantScenes out;
        for (const auto& [key, inputs] : *in) out.scenes.emplace_back(key, prepare_scene(inputs, control));
        return out;
    });
    if (context_.wait) variant_job_.wait();
}

void SceneJobs::start_pane_mesh(const renderer::TechniqueSceneData& scene, const std::string& id,
                                const ParamValues& values) {
    // A copy of the scene's CPU data without what the mesh hooks never read (prepared meshes, object normals).
    auto data = std::make_shared<renderer::TechniqueSceneData>();
    data->mesh_info = scene.mesh_info;
    data->builtin = scene.builtin;
    data->cpu_mesh = scene.cpu_mesh;
    data->view = scene.view;
    data->encoding = scene.encoding;
    data->heights = scene.heights;
    data->cache_key = scene.cache_key;
    const std::function<void(const std::string&)> hook = context_.job_hook;
    pane_mesh_job_.start("mesh for " + id, [data, id, values, hook](JobControl&) {
        if (hook) hook("pane mesh");
        std::optional<renderer::Technique::PreparedMesh> m = renderer::make_technique(id)->prepare_mesh(*data, values);
        if (!m) throw Error(id + ": has no mesh of its own to prepare");
        return PaneMesh{id, std::move(m->key), values, std::move(m->mesh)};
    });
    if (context_.wait) pane_mesh_job_.wait();
}

}  // namespace relief::viewer
