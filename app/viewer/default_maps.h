// SPDX-License-Identifier: MIT
#pragma once
// The maps the viewer starts with, so every technique shows relief on the first frame.
#include "maps/image.h"

namespace relief::viewer {

struct DefaultMaps {
    maps::ImageF height;  ///< 1 channel, [0,1], h = 1 at the surface
    maps::ImageF normal;  ///< 3 channels, Relief's 8-bit encoding as code/255
    const char* description;
};

/// Bricks with bevelled edges and recessed mortar, `size` x `size`, tiling.
DefaultMaps make_default_maps(int size);

}  // namespace relief::viewer
