#version 450 core
// The finest level's operator as coefficients (see poissonStencil.glsl): a free pixel's weight to
// a free neighbour is 1, and each fixed neighbour grounds it by 1 on its side (a wall one pixel
// away, where the value is known).
layout(location = 0) out vec4 coefficients;  // weight right, weight up, grounding, fixed
layout(location = 1) out vec4 grounding;     // by side: +x, -x, +y, -y
uniform sampler2D mask;
in vec2 texcoord;

void main() {
    ivec2 p = ivec2(gl_FragCoord.xy);
    ivec2 size = textureSize(mask, 0);
    coefficients = vec4(0.0, 0.0, 0.0, 1.0);
    grounding = vec4(0.0);
    if (texelFetch(mask, p, 0).a > 0.5) return;
    const ivec2 offsets[4] = ivec2[](ivec2(1, 0), ivec2(-1, 0), ivec2(0, 1), ivec2(0, -1));
    vec2 weights = vec2(0.0);
    for (int i = 0; i < 4; ++i) {
        ivec2 q = p + offsets[i];
        if (any(lessThan(q, ivec2(0))) || any(greaterThanEqual(q, size))) continue;
        if (texelFetch(mask, q, 0).a > 0.5) grounding[i] = 1.0;
        else if (i == 0) weights.x = 1.0;
        else if (i == 2) weights.y = 1.0;
    }
    coefficients = vec4(weights, dot(grounding, vec4(1.0)), 0.0);
}
