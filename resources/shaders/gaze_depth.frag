#version 330 core
// Distance from the eye to the nearest surface, rendered from the eye along
// the gaze (scene.vert supplies world positions); scene.frag reads it to keep
// the gaze footprint on the first surface hit.
in vec3 vWorld;
in vec3 vNormal;

uniform vec3 uGazeOrigin;

out float distanceToEye;

void main() {
  distanceToEye = length(vWorld - uGazeOrigin);
}
