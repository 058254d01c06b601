// A circle from its distance field: fill inside, an outline ring just inside the edge.
in vec2 v_local;
flat in vec2 v_radii;   // px: radius, outline width
flat in vec4 v_fill;
flat in vec4 v_outline;

out vec4 frag;

void main() {
  float d = length(v_local);
  float outer = clamp(v_radii.x + 0.5 - d, 0.0, 1.0);
  if (outer <= 0.0) discard;

  // blend fill and ring in premultiplied space, then apply the edge coverage
  vec4 fill = vec4(v_fill.rgb * v_fill.a, v_fill.a);
  vec4 ring = vec4(v_outline.rgb * v_outline.a, v_outline.a);
  float inner = v_radii.y > 0.0 ? clamp(v_radii.x - v_radii.y + 0.5 - d, 0.0, 1.0) : 1.0;
  frag = mix(ring, fill, inner) * outer;
}
