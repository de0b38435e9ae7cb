#version 450 core
// r = f - lap(u) on free pixels, 0 on fixed ones (same stencil as the smoother).
layout(location = 0) out vec4 result;
uniform sampler2D u;
uniform sampler2D f;
uniform sampler2D mask;
uniform float h2;
in vec2 texcoord;

void main() {
    ivec2 p = ivec2(gl_FragCoord.xy);
    ivec2 size = textureSize(u, 0);
    if (texelFetch(mask, p, 0).a > 0.5) {
        result = vec4(0.0);
        return;
    }
    vec3 centre = texelFetch(u, p, 0).rgb;
    vec3 lap = vec3(0.0);
    const ivec2 offsets[4] = ivec2[](ivec2(1, 0), ivec2(-1, 0), ivec2(0, 1), ivec2(0, -1));
    for (int i = 0; i < 4; ++i) {
        ivec2 q = p + offsets[i];
        if (any(lessThan(q, ivec2(0))) || any(greaterThanEqual(q, size))) continue;
        lap += texelFetch(u, q, 0).rgb - centre;
    }
    result = vec4(texelFetch(f, p, 0).rgb - lap / h2, 0.0);
}
