#version 450 core
// One radix-2 Stockham stage of an FFT along x (axis 0) or y (axis 1). Each texel holds two
// complex numbers, (R + iG) and (B + iA). After the stages Ns = 1, 2, ..., N/2 the signal is
// its DFT in natural order (index 0 = frequency 0).
layout(location = 0) out vec4 result;
uniform sampler2D signal;
uniform int axis;
uniform int stage;      // Ns
uniform float sign;     // -1 forward, +1 inverse
uniform float scale;    // applied to this stage's output (1/N on the last inverse stage)
in vec2 texcoord;

vec2 mul(vec2 a, vec2 b) { return vec2(a.x * b.x - a.y * b.y, a.x * b.y + a.y * b.x); }

void main() {
    ivec2 p = ivec2(gl_FragCoord.xy);
    int n = textureSize(signal, 0)[axis];
    int o = p[axis];
    int block = o / (2 * stage);
    int r = o - block * 2 * stage;
    int k = r < stage ? r : r - stage;
    int j = block * stage + k;
    ivec2 q0 = p, q1 = p;
    q0[axis] = j;
    q1[axis] = j + n / 2;
    vec4 a = texelFetch(signal, q0, 0);
    vec4 b = texelFetch(signal, q1, 0);
    float angle = sign * 3.14159265358979 * float(k) / float(stage);
    vec2 w = vec2(cos(angle), sin(angle));
    vec4 v = vec4(mul(b.xy, w), mul(b.zw, w));
    result = scale * (r < stage ? a + v : a - v);
}
