#include "editor/viewport_shaders.h"

namespace kinema::editor::shaders {

const char* const kMeshVertex = R"(#version 330 core
layout(location = 0) in vec3 aPosition;
layout(location = 1) in vec3 aNormal;
layout(location = 2) in vec2 aUv;
layout(location = 3) in vec4 aJoints;
layout(location = 4) in vec4 aWeights;
uniform mat4 uModel;
uniform mat4 uViewProjection;
uniform bool uSkinned;
uniform sampler2D uJointTexture;  // width 4, one row per joint: the matrix's columns
out vec3 vWorld;
out vec3 vNormal;
out vec2 vUv;

mat4 jointMatrix(float index)
{
    int row = int(index + 0.5);
    return mat4(texelFetch(uJointTexture, ivec2(0, row), 0), texelFetch(uJointTexture, ivec2(1, row), 0),
                texelFetch(uJointTexture, ivec2(2, row), 0), texelFetch(uJointTexture, ivec2(3, row), 0));
}

void main()
{
    mat4 m = uModel;
    if (uSkinned) {
        m = aWeights.x * jointMatrix(aJoints.x) + aWeights.y * jointMatrix(aJoints.y) +
            aWeights.z * jointMatrix(aJoints.z) + aWeights.w * jointMatrix(aJoints.w);
    }
    vec4 world = m * vec4(aPosition, 1.0);
    vWorld = world.xyz;
    vNormal = mat3(m) * aNormal;
    vUv = aUv;
    gl_Position = uViewProjection * world;
}
)";

const char* const kMeshFragment = R"(#version 330 core
in vec3 vWorld;
in vec3 vNormal;
in vec2 vUv;
uniform vec4 uBaseColor;
uniform bool uTextured;
uniform sampler2D uBaseTexture;
uniform vec3 uEye;
uniform bool uPick;       // draw uBaseColor as it is: the pick pass's node id
uniform bool uHighlight;  // the node is selected
out vec4 fragColor;

void main()
{
    if (uPick) {
        fragColor = uBaseColor;
        return;
    }
    vec4 base = uBaseColor;
    if (uTextured) base *= texture(uBaseTexture, vUv);
    vec3 n = normalize(vNormal);
    vec3 toEye = normalize(uEye - vWorld);
    if (dot(n, toEye) < 0.0) n = -n;  // two-sided: glTF's doubleSided is not tracked here
    vec3 key = normalize(toEye + vec3(0.3, 0.6, 0.2));
    float diffuse = max(dot(n, key), 0.0);
    float fill = max(dot(n, vec3(-0.4, -0.3, -0.5)), 0.0) * 0.25;
    float sky = 0.5 + 0.5 * n.y;
    vec3 ambient = mix(vec3(0.10, 0.09, 0.08), vec3(0.22, 0.24, 0.28), sky);
    vec3 h = normalize(key + toEye);
    float spec = pow(max(dot(n, h), 0.0), 48.0) * 0.15;
    vec3 linear = base.rgb * (ambient + 0.85 * diffuse + fill) + vec3(spec);
    if (uHighlight) linear = mix(linear, vec3(1.0, 0.55, 0.0), 0.25);
    fragColor = vec4(pow(clamp(linear, 0.0, 1.0), vec3(1.0 / 2.2)), 1.0);
}
)";

const char* const kLineVertex = R"(#version 330 core
layout(location = 0) in vec3 aPosition;
layout(location = 1) in vec3 aColour;
uniform mat4 uViewProjection;
out vec3 vColour;
void main()
{
    vColour = aColour;
    gl_Position = uViewProjection * vec4(aPosition, 1.0);
}
)";

// Line colours are given as they should appear on screen (no gamma step), so a test can
// look for exactly kSelectedColour's pixels.
const char* const kLineFragment = R"(#version 330 core
in vec3 vColour;
out vec4 fragColor;
void main() { fragColor = vec4(vColour, 1.0); }
)";

}  // namespace kinema::editor::shaders
