// Plain triangles (polygon fills, panel backgrounds). GL pixels, bottom-left origin.
layout(location = 0) in vec2 a_pos;    // px
layout(location = 1) in vec4 a_color;  // straight sRGB

uniform vec2 u_size;  // px: image size

flat out vec4 v_color;

void main() {
  v_color = a_color;
  gl_Position = vec4(a_pos / u_size * 2.0 - 1.0, 0.0, 1.0);
}
