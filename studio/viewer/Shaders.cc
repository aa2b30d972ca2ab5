#include "Shaders.hh"

namespace studio::shaders {

const char* const meshVertex = R"(#version 330 core
layout(location = 0) in vec3 aPos;
layout(location = 1) in vec3 aNormal;
layout(location = 2) in vec4 aColor;
layout(location = 3) in uint aPrim;
uniform mat4 uView;
uniform mat4 uProj;
out vec3 vPosEye;
out vec3 vNormalEye;
out vec4 vColor;
flat out uint vPrim;
void main() {
  vec4 e = uView * vec4(aPos, 1.0);
  vPosEye = e.xyz;
  vNormalEye = mat3(uView) * aNormal;
  vColor = aColor;
  vPrim = aPrim;
  gl_Position = uProj * e;
}
)";

// The instance matrices have orthogonal columns (a scaled rotation for balls; two radius
// columns and the strut vector for struts), so the normal matrix is M · diag(1/|c_i|²): no
// inverse per vertex.
const char* const instanceVertex = R"(#version 330 core
layout(location = 0) in vec3 aPos;
layout(location = 1) in vec3 aNormal;
layout(location = 2) in vec4 iM0;
layout(location = 3) in vec4 iM1;
layout(location = 4) in vec4 iM2;
layout(location = 5) in vec4 iM3;
layout(location = 6) in vec4 iColor;
uniform mat4 uView;
uniform mat4 uProj;
out vec3 vPosEye;
out vec3 vNormalEye;
out vec4 vColor;
flat out uint vPrim;
void main() {
  mat4 M = mat4(iM0, iM1, iM2, iM3);
  vec4 e = uView * (M * vec4(aPos, 1.0));
  vec3 s = vec3(dot(iM0.xyz, iM0.xyz), dot(iM1.xyz, iM1.xyz), dot(iM2.xyz, iM2.xyz));
  vec3 n = mat3(M) * (aNormal / max(s, vec3(1e-30)));
  vPosEye = e.xyz;
  vNormalEye = mat3(uView) * n;
  vColor = iColor;
  vPrim = uint(gl_InstanceID);
  gl_Position = uProj * e;
}
)";

const char* const shadeFragment = R"(#version 330 core
in vec3 vPosEye;
in vec3 vNormalEye;
in vec4 vColor;
out vec4 oColor;
void main() {
  vec3 n = normalize(vNormalEye);
  vec3 v = normalize(-vPosEye);
  float d = dot(n, v);
  if (d < 0.0) d = -d;  // two-sided: the head light shines on whichever side faces the eye
  float spec = pow(d, 40.0);
  oColor = vec4(vColor.rgb * (0.30 + 0.70 * d) + vec3(0.12 * spec), vColor.a);
}
)";

const char* const pickFragment = R"(#version 330 core
flat in uint vPrim;
uniform uint uSlot;
uniform bool uUsePrimitiveId;
layout(location = 0) out uvec2 oId;
void main() {
  oId = uvec2(uSlot, uUsePrimitiveId ? uint(gl_PrimitiveID) : vPrim);
}
)";

const char* const flatVertex = R"(#version 330 core
layout(location = 0) in vec3 aPos;
layout(location = 1) in vec4 aColor;
layout(location = 2) in float aSize;
uniform mat4 uView;
uniform mat4 uProj;
uniform float uDepthOffset;
out vec4 vColor;
void main() {
  gl_Position = uProj * uView * vec4(aPos, 1.0);
  gl_Position.z -= uDepthOffset * gl_Position.w;
  gl_PointSize = aSize;
  vColor = aColor;
}
)";

// A segment is a quad of `aWidth` pixels around the projected line: each of its six vertices
// knows both ends, which end it sits at and on which side.
const char* const segmentVertex = R"(#version 330 core
layout(location = 0) in vec3 aFrom;
layout(location = 1) in vec3 aTo;
layout(location = 2) in vec4 aColor;
layout(location = 3) in vec3 aWidthEndSide;
uniform mat4 uView;
uniform mat4 uProj;
uniform vec2 uViewport;
uniform float uDepthOffset;
out vec4 vColor;
void main() {
  vec4 a = uProj * uView * vec4(aFrom, 1.0);
  vec4 b = uProj * uView * vec4(aTo, 1.0);
  vec2 halfViewport = 0.5 * uViewport;
  vec2 d = (b.xy / b.w - a.xy / a.w) * halfViewport;
  if (dot(d, d) < 1e-12) d = vec2(1.0, 0.0);
  vec2 n = normalize(vec2(-d.y, d.x));
  vec4 p = aWidthEndSide.y < 0.5 ? a : b;
  p.xy += n * (aWidthEndSide.z * 0.5 * aWidthEndSide.x) / halfViewport * p.w;
  p.z -= uDepthOffset * p.w;
  gl_Position = p;
  vColor = aColor;
}
)";

const char* const flatFragment = R"(#version 330 core
in vec4 vColor;
uniform bool uRoundPoints;
out vec4 oColor;
void main() {
  if (uRoundPoints && length(gl_PointCoord - vec2(0.5)) > 0.5) discard;
  oColor = vColor;
}
)";

const char* const backgroundVertex = R"(#version 330 core
out float vT;
void main() {
  vec2 p = vec2(gl_VertexID == 1 ? 3.0 : -1.0, gl_VertexID == 2 ? 3.0 : -1.0);
  vT = 0.5 * p.y + 0.5;
  gl_Position = vec4(p, 0.0, 1.0);
}
)";

const char* const backgroundFragment = R"(#version 330 core
in float vT;
uniform vec3 uTop;
uniform vec3 uBottom;
out vec4 oColor;
void main() {
  oColor = vec4(mix(uBottom, uTop, clamp(vT, 0.0, 1.0)), 1.0);
}
)";

}  // namespace studio::shaders
