// One quad per disc, grown by 1 px for the anti-aliasing ramp. GL pixels, bottom-left origin.
layout(location = 0) in vec4 a_shape;    // px: centre.xy, radius, outline width
layout(location = 1) in vec4 a_fill;     // straight sRGB
layout(location = 2) in vec4 a_outline;  // straight sRGB

uniform vec2 u_size;  // px: image size

out vec2 v_local;     // px from the centre
flat out vec2 v_radii;
flat out vec4 v_fill;
flat out vec4 v_outline;

void main() {
  float grow = a_shape.z + 1.0;
  vec2 corner = vec2(gl_VertexID & 1, gl_VertexID >> 1) * 2.0 - 1.0;
  v_local = corner * grow;
  v_radii = a_shape.zw;
  v_fill = a_fill;
  v_outline = a_outline;
  gl_Position = vec4((a_shape.xy + v_local) / u_size * 2.0 - 1.0, 0.0, 1.0);
}
