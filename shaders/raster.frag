// Samples the straight-alpha texture and outputs premultiplied colour.
in vec2 v_uv;

uniform sampler2D u_texture;

out vec4 frag;

void main() {
  vec4 c = texture(u_texture, v_uv);
  frag = vec4(c.rgb * c.a, c.a);
}
