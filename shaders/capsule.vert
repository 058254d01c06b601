// One quad per polyline segment ("capsule": round caps make round joins). Positions arrive in
// GL pixels (bottom-left origin); the quad is the segment's box grown by the half width + 0.5 px,
// exactly where the coverage ramp (half width + 0.5 - distance) is above zero.
layout(location = 0) in vec4 a_ends;    // px: a.xy, b.xy
layout(location = 1) in vec4 a_color0;  // straight sRGB at a
layout(location = 2) in vec4 a_color1;  // straight sRGB at b
layout(location = 3) in vec4 a_style;   // px: arc length at a, half width, dash length, -

uniform vec2 u_size;  // px: image size

out vec2 v_local;     // px: along the segment from a, across it
flat out float v_length;
flat out vec4 v_style;
flat out vec4 v_color0;
flat out vec4 v_color1;

void main() {
  vec2 a = a_ends.xy, b = a_ends.zw;
  float len = length(b - a);
  vec2 t = len > 1e-6 ? (b - a) / len : vec2(1.0, 0.0);
  vec2 n = vec2(-t.y, t.x);

  // corner of the grown box for this strip vertex
  float grow = a_style.y + 0.5;
  vec2 corner = vec2(gl_VertexID & 1, gl_VertexID >> 1);
  float along = mix(-grow, len + grow, corner.x);
  float across = mix(-grow, grow, corner.y);
  vec2 p = a + t * along + n * across;

  v_local = vec2(along, across);
  v_length = len;
  v_style = a_style;
  v_color0 = a_color0;
  v_color1 = a_color1;
  gl_Position = vec4(p / u_size * 2.0 - 1.0, 0.0, 1.0);
}
