// SPDX-License-Identifier: MIT
// libFuzzer target: maps::load_image on one format (RELIEF_FUZZ_EXTENSION: ".png", ".jpg", ".tif", ".exr",
// ".hdr", ".hgt"). A relief::Error is the expected answer to a bad file; a crash, a sanitizer report, a hang
// (-timeout) or any other exception is a finding.
// Images over kFuzzMaxPixels are refused at their header (maps/image_limits.h), as an oversized file is: a
// JPEG of 48 KB may rightly declare 25 Mpx (a flat block codes in a bit), and decoding such an input each
// time (about 100 MB of samples under ASan) made fuzz_jpeg run about 8 inputs a second. Real files keep
// the product's limit (kMaxImageDimension per side).
#include "core/error.h"
#include "fuzz/fuzz_file.h"
#include "maps/image_io.h"
#include "maps/image_limits.h"

namespace {
constexpr std::uint64_t kFuzzMaxPixels = std::uint64_t(1) << 18;  // 512 x 512
}

extern "C" int LLVMFuzzerInitialize(int*, char***) {
    relief::maps::set_max_image_pixels(kFuzzMaxPixels);
    return 0;
}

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
