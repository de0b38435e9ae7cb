#version 450 core
// The finest level's mask (fixed value, flag) and right-hand side, from the node's inputs.
layout(location = 0) out vec4 mask;
layout(location = 1) out vec4 rhs;
layout(location = 2) out vec4 start;
uniform sampler2D constraints;
uniform sampler2D laplacian;
uniform bool hasLaplacian;
in vec2 texcoord;

void main() {
    ivec2 p = ivec2(gl_FragCoord.xy);
    vec4 c = texelFetch(constraints, p, 0);
    bool fixedPixel = c.a > 0.5;
    mask = vec4(fixedPixel ? c.rgb : vec3(0.0), fixedPixel ? 1.0 : 0.0);
    rhs = vec4(hasLaplacian ? texelFetch(laplacian, p, 0).rgb : vec3(0.0), 0.0);
    start = vec4(fixedPixel ? c.rgb : vec3(0.0), 1.0);
}
