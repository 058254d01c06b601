// A textured rectangle (colour bars, heat maps). GL pixels, bottom-left origin.
uniform vec2 u_size;  // px: image size
uniform vec4 u_rect;  // px: left, bottom, right, top

out vec2 v_uv;

void main() {
  vec2 corner = vec2(gl_VertexID & 1, gl_VertexID >> 1);
  // texel row 0 is the top, so v runs downwards
  v_uv = vec2(corner.x, 1.0 - corner.y);
  vec2 p = mix(u_rect.xy, u_rect.zw, corner);
  gl_Position = vec4(p / u_size * 2.0 - 1.0, 0.0, 1.0);
}
