// Solid colour; the polygon's edge is anti-aliased by a separate feather pass.
flat in vec4 v_color;

out vec4 frag;

void main() {
  frag = vec4(v_color.rgb * v_color.a, v_color.a);
}
