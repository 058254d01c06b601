// One quad per arrow, in a frame along its direction. GL pixels, bottom-left origin.
layout(location = 0) in vec4 a_frame;   // px: base.xy; unit direction.xy (pixel frame)
layout(location = 1) in vec4 a_size;    // px: total length, half shaft width, head length, head half width
layout(location = 2) in vec4 a_color;   // straight sRGB

uniform vec2 u_size;  // px: image size

out vec2 v_local;     // px: along from the base, across
flat out vec4 v_dims;
flat out vec4 v_color;

void main() {
  vec2 t = a_frame.zw;
  vec2 n = vec2(-t.y, t.x);
  float half_width = max(a_size.y, a_size.w) + 1.0;
  vec2 corner = vec2(gl_VertexID & 1, gl_VertexID >> 1);
  float along = mix(-1.0, a_size.x + 1.0, corner.x);
  float across = mix(-half_width, half_width, corner.y);

  v_local = vec2(along, across);
  v_dims = a_size;
  v_color = a_color;
  gl_Position = vec4((a_frame.xy + t * along + n * across) / u_size * 2.0 - 1.0, 0.0, 1.0);
}
