#version 330 core
// Lit solids (or flat ribbons and lines when uLit is false) with the gaze's
// 1-degree footprint painted on the first surface the gaze cone meets: a
// fragment is in the footprint when its direction from the eye is within
// uFootprintCos of the gaze and nothing lies nearer the eye along that
// direction (uGazeDistance holds the distance to the first surface, rendered
// from the eye by gaze_depth.frag).
in vec3 vWorld;
in vec3 vNormal;

uniform vec4 uColor;
uniform bool uLit;
uniform vec3 uCameraPosition;
uniform vec3 uLightDirection;  // towards the light, unit

uniform bool uGazeValid;
uniform vec3 uGazeOrigin;
uniform vec3 uGazeDirection;   // unit
uniform float uFootprintCos;
uniform mat4 uGazeViewProjection;
uniform sampler2D uGazeDistance;
uniform vec4 uFootprintColor;

out vec4 fragColor;

void main() {
  vec3 color = uColor.rgb;
  if (uLit) {
    vec3 n = normalize(vNormal);
    if (!gl_FrontFacing) n = -n;
    vec3 toCamera = normalize(uCameraPosition - vWorld);
    float diffuse = max(dot(n, uLightDirection), 0.0);
    float fill = max(dot(n, normalize(vec3(-0.4, -0.6, 0.3))), 0.0);
    vec3 halfway = normalize(uLightDirection + toCamera);
    float specular = pow(max(dot(n, halfway), 0.0), 32.0);
    color = color * (0.30 + 0.60 * diffuse + 0.15 * fill) + vec3(0.18 * specular);
  }
  if (uGazeValid) {
    vec3 fromEye = vWorld - uGazeOrigin;
    float distance = length(fromEye);
    if (distance > 1e-4 && dot(fromEye / distance, uGazeDirection) > uFootprintCos) {
      vec4 clip = uGazeViewProjection * vec4(vWorld, 1.0);
      vec2 uv = clip.xy / clip.w * 0.5 + 0.5;
      float nearest = texture(uGazeDistance, uv).r;
      if (distance <= nearest + 0.004) color = mix(color, uFootprintColor.rgb, uFootprintColor.a);
    }
  }
  fragColor = vec4(color, uColor.a);
}
