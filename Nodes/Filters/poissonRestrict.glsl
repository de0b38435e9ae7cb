#version 450 core
// Fine to coarse: a quarter of the sum of the (up to 4) fine children, the restriction that goes
// with the coarse operator of poissonCoarsen.glsl (the transpose of piecewise-constant
// prolongation, over 4).
layout(location = 0) out vec4 result;
uniform sampler2D fine;
in vec2 texcoord;

void main() {
    ivec2 p = ivec2(gl_FragCoord.xy);
    ivec2 size = textureSize(fine, 0);
    vec3 sum = vec3(0.0);
    for (int j = 0; j < 2; ++j)
        for (int i = 0; i < 2; ++i) {
            ivec2 q = 2 * p + ivec2(i, j);
            if (q.x < size.x && q.y < size.y) sum += texelFetch(fine, q, 0).rgb;
        }
    result = vec4(0.25 * sum, 0.0);
}
