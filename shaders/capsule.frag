// Coverage of a capsule from the distance to its segment, with a 1 px ramp centred on the
// edge; colour interpolated along the segment; dashes from the arc length.
in vec2 v_local;
flat in float v_length;
flat in vec4 v_style;
flat in vec4 v_color0;
flat in vec4 v_color1;

out vec4 frag;

void main() {
  // distance to the segment [0, length] on the local x axis
  float x = clamp(v_local.x, 0.0, v_length);
  float d = length(vec2(v_local.x - x, v_local.y));
  float coverage = clamp(v_style.y + 0.5 - d, 0.0, 1.0);

  // dashes: on for dash px, off for dash px, continuing along the polyline
  if (v_style.z > 0.0) {
    float s = v_style.x + x;
    if (mod(s, 2.0 * v_style.z) > v_style.z) coverage = 0.0;
  }
  // discarding keeps empty fragments out of the stencil
  if (coverage <= 0.0) discard;

  vec4 c = mix(v_color0, v_color1, v_length > 0.0 ? x / v_length : 0.0);
  float alpha = c.a * coverage;
  frag = vec4(c.rgb * alpha, alpha);
}
