// The varyings of scene/mesh.vert, as a fragment-stage input block.
in VertexData {
    vec3 world_position;
    vec3 normal;
    vec2 uv;
    vec4 tangent;
} fs_in;
