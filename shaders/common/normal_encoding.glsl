// Decodes Relief's 8-bit normal encoding (maps/normal_encoding.h): code = round(128 + 127*n), so the flat
// normal (128,128,255) decodes to exactly (0,0,1). `c` is the texture value in [0,1] (UNORM8 = code/255).
vec3 decode_normal(vec3 c) {
    return max(vec3(-1.0), (c * 255.0 - 128.0) / 127.0);
}
