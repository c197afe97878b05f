// SPDX-License-Identifier: MIT
// Writes the normal map of a height ramp with an installed Relief::maps and checks its codes.
#include "maps/image_io.h"
#include "maps/normal_maps.h"

#include <cstdio>

int main(int argc, char** argv) {
    if (argc != 2) return 2;
    relief::maps::ImageF height(32, 32, 1, 0.5f);
    for (int y = 0; y < 32; ++y)
        for (int x = 16; x < 32; ++x) height.at(x, y) = 0.5f + 0.02f * float(x - 16);  // rising to the right
    const relief::maps::Image8 normals = relief::maps::height_to_normal_map8(height, {});
    relief::maps::save_png(argv[1], normals);
    const int flat_r = normals.at(4, 16, 0), ramp_r = normals.at(24, 16, 0);
    std::printf("flat %d,%d,%d ramp red %d\n", flat_r, normals.at(4, 16, 1), normals.at(4, 16, 2), ramp_r);
    // Flat is exactly (128,128,255); a surface rising to the right tilts its normal to -x (red below 128).
    return (flat_r == 128 && normals.at(4, 16, 1) == 128 && normals.at(4, 16, 2) == 255 && ramp_r < 128) ? 0 : 1;
}
