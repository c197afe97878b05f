// SPDX-License-Identifier: MIT
// libFuzzer target: the viewer's settings JSON (~/.config/relief/viewer.json), read over the defaults and
// written back; what is written must read back to the same text. relief::Error is the expected answer.
#include "app/viewer/settings.h"
#include "core/error.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    try {
        const relief::viewer::ViewerSettings settings =
            relief::viewer::settings_from_json(std::string(reinterpret_cast<const char*>(data), size));
        const std::string written = relief::viewer::settings_to_json(settings);
        if (relief::viewer::settings_to_json(relief::viewer::settings_from_json(written)) != written) __builtin_trap();
    } catch (const relief::Error&) {}
    return 0;
}
