// SPDX-License-Identifier: MIT
#pragma once
// 8-bit normal-map encoding, the one used everywhere in Relief (generators, baker, renderer).
//
// The seed (5.1) encodes c = 255*n/2 + 128, so n = 0 lands between codes 127 and 128 and many maps store the
// flat normal as (127,127,255): "the 127/128 problem". Relief uses code = round(128 + 127*n): the flat normal
// is exactly (128,128,255), n = +1 is 255, n = -1 is 1, and the decode n = (code - 128)/127 gives exactly 0
// for 128. Code 0 decodes to -128/127 and is clamped to -1. The GLSL twin is shaders/common/normal_encoding.glsl.
#include <algorithm>
#include <cmath>
#include <cstdint>

namespace relief::maps {

// round(x) for x >= 0.5 is (int)(x + 0.5f) exactly (x + 0.5 is exact in float, or rounds only where it
// crosses a power of two, which no integer lies just below): the same codes as lround, and it vectorises.
inline std::uint8_t encode_normal_component(float n) {
    return std::uint8_t(std::clamp(128.0f + 127.0f * n, 1.0f, 255.0f) + 0.5f);
}
inline float decode_normal_component(std::uint8_t code) {
    return std::max(-1.0f, (float(code) - 128.0f) / 127.0f);
}

/// 16-bit twin: code = round(32768 + 32767*n), so 32768 decodes to exactly 0.
inline std::uint16_t encode_normal_component16(float n) {
    return std::uint16_t(std::clamp(32768.0f + 32767.0f * n, 1.0f, 65535.0f) + 0.5f);
}
inline float decode_normal_component16(std::uint16_t code) {
    return std::max(-1.0f, (float(code) - 32768.0f) / 32767.0f);
}

}  // namespace relief::maps
