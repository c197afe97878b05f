// SPDX-License-Identifier: MIT
// libFuzzer target: maps::load_image on one format (RELIEF_FUZZ_EXTENSION: ".png", ".jpg", ".tif", ".exr",
// ".hdr", ".hgt"). A relief::Error is the expected answer to a bad file; a crash, a sanitizer report, a hang
// (-timeout) or any other exception is a finding.
#include "core/error.h"
#include "fuzz/fuzz_file.h"
#include "maps/image_io.h"

#ifndef RELIEF_FUZZ_EXTENSION
#error "RELIEF_FUZZ_EXTENSION must name the format's file extension"
#endif

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    static const std::string path = relief::fuzz::temp_path(RELIEF_FUZZ_EXTENSION);
    relief::fuzz::write_file(path, data, size);
    try {
        const relief::maps::LoadedImage img = relief::maps::load_image(path);
        // A loaded image holds what it says it holds.
        if (img.image.pixels.size() != size_t(img.image.width) * size_t(img.image.height) * size_t(img.image.channels))
            __builtin_trap();
    } catch (const relief::Error&) {}
    return 0;
}
