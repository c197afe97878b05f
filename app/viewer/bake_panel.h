// SPDX-License-Identifier: MIT
#pragma once
// The Bake panel: a high-poly -> low-poly normal bake onto the current scene mesh (bake::bake_maps) and the
// seed's Height Maker on the current model, both as background jobs (bake_jobs.h) with a progress bar and
// Cancel. The panel owns the request it edits, the job and the last result; the viewer collects a finished
// bake each frame and puts its maps in its slots. Save writes the maps to PNG, all or none.
#include "app/viewer/background_job.h"
#include "app/viewer/bake_jobs.h"
#include "app/viewer/messages.h"
#include "mesh/mesh.h"

#include <functional>
#include <memory>
#include <string>

namespace relief::viewer {

class BakePanel {
public:
    /// What the panel needs from the viewer. The references outlive the panel (they are the viewer's members).
    struct Context {
        const mesh::Mesh& low_poly;        ///< the current scene mesh: what a bake goes onto
        const std::string& low_poly_name;  ///< its built-in name or path (settings().mesh)
        MessageLog& messages;
        std::string mesh_loader;  ///< ViewerOptions::mesh_loader: loads the high-poly in a child process
        bool allow_files_outside_folder = false;
        std::function<void(const std::string& job)> job_hook;  ///< ViewerOptions::job_hook, called with "bake"
    };
    explicit BakePanel(Context context);

    /// The settings the panel edits (tests may too).
    BakeRequest& request() { return request_; }
    /// Sets the high-poly model path (the request and the panel's text box).
    void set_high_poly(const std::string& path);
    /// What the panel's Bake buttons do: starts `request` on the current scene mesh in the background.
    /// A request that cannot work (no high-poly path, a mesh without UVs, a bake already running) only
    /// gives an error message; so do a missing or broken file and a failing bake, when the job ends.
    void start(const BakeRequest& request);
    void cancel() { job_.cancel(); }
    /// From start until the frame that collects the result (or the cancellation / error).
    bool in_progress() const { return job_.running() || job_.done(); }
    bool running() const { return job_.running(); }
    float progress() const { return job_.progress(); }
    /// Once the job ended: reports it and keeps its result as last(), which it returns (null when it was
    /// cancelled or failed, and while it runs). The viewer puts the returned bake's maps in its slots.
    const BakeOutput* collect();
    /// The last bake that finished (null before).
    const BakeOutput* last() const { return last_.get(); }
    /// Writes the last bake's map to PNG (normals 8-bit; heights 16-bit; a normal bake's height goes to
    /// PATH_height.png, written together with the normals: both appear or neither). Errors become a message;
    /// returns false then.
    bool save(const std::string& path);

    /// Opens the side panel's Bake section and scrolls the panel to it (--bake-high does it at start).
    void open_section() { open_section_ = true; }
    /// The panel's "drop sets the high-poly" box: while armed, the next model dropped on the window becomes
    /// the bake's high-poly (and the box clears) instead of replacing the scene mesh.
    void arm_high_poly_drop(bool armed) { drop_sets_high_poly_ = armed; }
    /// A file dropped on the window: true when the armed drop took it as the high-poly (the viewer then does
    /// not open it).
    bool take_dropped_file(const std::string& path);
    /// Draws the side panel's Bake section (a collapsing header). Needs a current ImGui frame.
    void draw();

private:
    Context context_;
    BakeRequest request_;
    BackgroundJob<BakeOutput> job_;
    std::unique_ptr<BakeOutput> last_;
    bool drop_sets_high_poly_ = false;
    bool open_section_ = false;
    char high_input_[512] = {};
    char save_input_[512] = "relief-bake.png";
};

}  // namespace relief::viewer
