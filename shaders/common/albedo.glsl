// The surface colour every technique shades with: the albedo map where the scene has one (object.maps.x
// = 1; an sRGB texture, so the sampler returns linear colour; it repeats like the height map), else the
// material's base colour.
#include "shared_layout.h"

layout(binding = RELIEF_TEX_ALBEDO) uniform sampler2D albedo_map;

vec3 surface_albedo(vec2 uv) { return object.maps.x > 0.5 ? texture(albedo_map, uv).rgb : object.base_color.rgb; }
