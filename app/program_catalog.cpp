// SPDX-License-Identifier: MIT
#include "app/program_catalog.h"

#include "app/viewer/viewer_programs.h"
#include "renderer/basic_scene.h"
#include "renderer/basis_angle.h"
#include "renderer/depth_height_map.h"
#include "renderer/fetch_view.h"
#include "renderer/techniques/registry.h"

namespace relief::app {

std::vector<renderer::ProgramDesc> all_programs() {
    using namespace renderer;
    std::vector<ProgramDesc> all;
    auto add = [&all](std::vector<ProgramDesc> more) { all.insert(all.end(), more.begin(), more.end()); };
    add(basic_scene_programs());
    add(depth_height_programs());
    add(technique_programs());
    add(fetch_view_programs());
    add(viewer::viewer_programs());
    all.push_back(BasisAngleView::program());
    return all;
}

}  // namespace relief::app
