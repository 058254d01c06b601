// An arrow as the union of a shaft box and a triangular head, each a convex shape whose
// signed distance is approximated by the largest distance to its edges (exact inside).
in vec2 v_local;
flat in vec4 v_dims;   // px: total length, half shaft width, head length, head half width
flat in vec4 v_color;

out vec4 frag;

void main() {
  float len = v_dims.x, shaft = v_dims.y, head = v_dims.z, half_head = v_dims.w;
  float x = v_local.x, y = abs(v_local.y);
  float neck = len - head;

  // shaft: from the base to half-way into the head, so the union has no seam
  float d_shaft = max(max(-x, x - (neck + 0.5 * head)), y - shaft);

  // head: base edge at the neck, slanted edges meeting at the tip
  vec2 slant = normalize(vec2(half_head, head));   // outward normal of the upper edge
  float d_slant = dot(vec2(x - len, y), slant);
  float d_head = max(neck - x, d_slant);

  float coverage = clamp(0.5 - min(d_shaft, d_head), 0.0, 1.0);
  if (coverage <= 0.0) discard;
  float alpha = v_color.a * coverage;
  frag = vec4(v_color.rgb * alpha, alpha);
}
