// SPDX-License-Identifier: MIT
#pragma once
// The map panel, in the spirit of the seed's Normal Maker (section 6): an original (a loaded image or one of
// the height generators with its parameters), a non-destructive stack of operations over it (grayscale,
// blur, median, normal-from-height methods, ... every 1-input operation of maps/operations.h, with its
// declared parameters as controls), and three views: original, working (the output of the selected step)
// and result. Restore original empties the stack; the result saves to PNG and goes to the scene's maps.
// The stack runs in a background thread with progress and cancel; an edit cancels the running evaluation
// and starts a new one (the latest edit wins), so the UI never waits.
#include "app/viewer/background_job.h"
#include "maps/operations.h"
#include "maps/pipeline.h"
#include "renderer/gl/objects.h"

#include <map>
#include <optional>
#include <string>
#include <vector>

namespace relief::viewer {

struct MapStep {
    std::string operation;
    std::map<std::string, std::string> params;  ///< text values, as `relief gen` takes them
    bool enabled = true;
};

/// The stack as data: what to evaluate. Pure CPU (tests run it without GL).
struct MapRecipe {
    std::string generator = "bricks";            ///< a 0-input operation; ignored when `loaded` is set
    std::map<std::string, std::string> generator_params;
    std::optional<maps::Map> loaded;             ///< an image loaded as the original
    std::string loaded_path;
    std::vector<MapStep> steps;
};

struct MapStackOutput {
    maps::Map original;
    std::vector<maps::Map> after_step;  ///< one per step (a disabled step passes its input on)
    std::vector<std::string> report;
};

/// Runs the recipe; `progress` as in maps/progress.h (return false to cancel → Cancelled). Save steps of a
/// loaded stack file pass their input on (the viewer writes no files while editing).
MapStackOutput evaluate_recipe(const MapRecipe& recipe, const maps::ProgressFn& progress);

/// The recipe as the steps of a stack file (maps/pipeline.h), which `relief gen --stack` runs: the generator
/// first unless an image is loaded (gen takes that as --in), then every step, disabled ones kept as such.
std::vector<maps::PipelineStep> recipe_steps(const MapRecipe& recipe);
/// Takes a stack file's steps into the recipe: a first step that creates an image becomes the generator (and
/// unloads a loaded image); otherwise the original stays and every step becomes a stack step.
void apply_stack(MapRecipe& recipe, const std::vector<maps::PipelineStep>& steps,
                 const std::vector<maps::OperationSpec>& ops);

/// A map as 8-bit RGB for display: heights grey, normals with Relief's encoding, colour as stored.
maps::Image8 display_image(const maps::Map& map);

class MapGeneratorPanel {
public:
    MapGeneratorPanel();

    /// Each frame: starts an evaluation when the recipe changed, collects a finished one.
    /// Returns true when a new result arrived this frame.
    bool update();
    /// Draws the window (when *open). Needs a current ImGui frame.
    void draw(bool* open);

    bool running() const { return job_.running(); }
    float progress() const { return job_.progress(); }
    const std::optional<MapStackOutput>& output() const { return output_; }
    /// The stack's final map (nullptr before the first evaluation).
    const maps::Map* result() const;
    MapRecipe& recipe() { return recipe_; }
    void mark_changed() { dirty_ = true; }
    /// Blocks until the current evaluation ends (tests, shutdown).
    void wait();
    bool send_to_scene = true;  ///< each new result replaces the scene's height or normal map (by kind)
    const std::string& last_error() const { return error_; }
    /// Counts results that arrived (update() or wait()); the viewer applies each new one once.
    int result_serial() const { return result_serial_; }

private:
    void upload_views();
    bool draw_params(const maps::OperationSpec& spec, std::map<std::string, std::string>& values);

    std::vector<maps::OperationSpec> ops_;
    MapRecipe recipe_;
    bool dirty_ = true;
    BackgroundJob<MapStackOutput> job_;
    std::optional<MapStackOutput> output_;
    std::string error_;
    int view_ = 2;          ///< 0 original, 1 working, 2 result
    int selected_step_ = -1;
    renderer::gl::Texture original_texture_, working_texture_, result_texture_;
    int texture_size_[3][2] = {};
    char load_path_[512] = {};
    char save_path_[512] = "relief-map.png";
    char stack_path_[512] = "relief-stack.json";
    int add_choice_ = 0;
    int result_serial_ = 0;
    std::string status_;
};

}  // namespace relief::viewer
