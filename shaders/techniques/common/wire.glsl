// The wire pass of pipelines with a geometry or tessellation stage (renderer::DrawInputs::wire_color): their
// triangles are drawn filled, each corner with its own unit barycentric coordinate, and the fragment stage
// (techniques/common/wire.frag) keeps only the pixels within a pixel of an edge. Not polygon line mode: llvmpipe
// (Mesa 22.3) rasterises the triangles a geometry or tessellation stage makes, in line mode, as lines across the
// whole pane. Not line primitives either: the same triangles filled have exactly their picture's depth, so the
// lines pass the depth test against their own surface without any bias, and hidden edges stay hidden.
#ifdef WIRE_GEOMETRY_STAGE
out WireData {
    vec3 barycentric;  // (1,0,0), (0,1,0), (0,0,1) at the corners: min() is 0 on the edges
    vec2 uv;
} wire_out;

/// Emits one corner of a triangle whose corners are numbered 0, 1, 2 (a triangle strip's k-th vertex: k mod 3,
/// so every triangle of the strip gets all three).
void emit_wire_corner(vec4 clip_position, vec2 uv, int corner) {
    gl_Position = clip_position;
    wire_out.barycentric = vec3(corner == 0, corner == 1, corner == 2);
    wire_out.uv = uv;
    EmitVertex();
}
#else
in WireData {
    vec3 barycentric;
    vec2 uv;
} wire_in;

/// Whether the pixel is within 0.6 pixels of its triangle's edge (distance from the barycentric coordinate and its
/// screen-space gradient): an edge two triangles share is 1.2 pixels wide, wide enough to leave no gaps at any slope.
bool on_wire_edge() {
    vec3 gradient = sqrt(dFdx(wire_in.barycentric) * dFdx(wire_in.barycentric) +
                         dFdy(wire_in.barycentric) * dFdy(wire_in.barycentric));
    vec3 pixels = wire_in.barycentric / max(gradient, vec3(1e-6));
    return min(pixels.x, min(pixels.y, pixels.z)) < 0.6;
}
#endif
