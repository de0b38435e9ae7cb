#version 450 core
// Fine to coarse: the mean of the (up to 4) fine children; alpha is their max, so a coarse
// pixel with a fixed child is fixed (its correction stays 0).
layout(location = 0) out vec4 result;
uniform sampler2D fine;
in vec2 texcoord;

void main() {
    ivec2 p = ivec2(gl_FragCoord.xy);
    ivec2 size = textureSize(fine, 0);
    vec3 sum = vec3(0.0);
    float alpha = 0.0, n = 0.0;
    for (int j = 0; j < 2; ++j)
        for (int i = 0; i < 2; ++i) {
            ivec2 q = 2 * p + ivec2(i, j);
            if (q.x >= size.x || q.y >= size.y) continue;
            vec4 c = texelFetch(fine, q, 0);
            sum += c.rgb;
            alpha = max(alpha, c.a);
            n += 1.0;
        }
    result = vec4(sum / max(n, 1.0), alpha);
}
