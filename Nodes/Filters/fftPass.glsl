#version 450 core
// One radix-4 (or radix-2) Stockham stage of an FFT along x (axis 0) or y (axis 1). Each texel
// holds two complex numbers, (R + iG) and (B + iA). The stages' radices multiply to N and Ns is
// the product of the earlier ones; after the last the signal is its DFT in natural order
// (index 0 = frequency 0). Radix 4 halves the passes over the texture that radix 2 needs.
layout(location = 0) out vec4 result;
uniform sampler2D signal;
uniform int axis;
uniform int radix;      // 2 or 4
uniform int stage;      // Ns
uniform float sign;     // -1 forward, +1 inverse
uniform float scale;    // applied to this stage's output (1/N on the last inverse stage)
in vec2 texcoord;

vec2 mul(vec2 a, vec2 b) { return vec2(a.x * b.x - a.y * b.y, a.x * b.y + a.y * b.x); }

void main() {
    ivec2 p = ivec2(gl_FragCoord.xy);
    int n = textureSize(signal, 0)[axis];
    int o = p[axis];
    // Output o = block * radix * Ns + r * Ns + k gathers the inputs j + m * n / radix, where
    // j = block * Ns + k; the twiddle and the radix-point DFT together turn input m by
    // m * (o mod radix * Ns) / (radix * Ns) of a circle.
    int span = radix * stage;
    int block = o / span;
    int rem = o - block * span;
    int j = block * stage + rem % stage;
    // w^m by products: one sine and cosine a texel rather than one per input.
    float angle = sign * 6.28318530717959 * float(rem) / float(span);
    vec2 w = vec2(cos(angle), sin(angle)), wm = w;
    ivec2 q = p;
    q[axis] = j;
    vec4 sum = texelFetch(signal, q, 0);
    for (int m = 1; m < radix; ++m) {
        q[axis] = j + m * (n / radix);
        vec4 v = texelFetch(signal, q, 0);
        sum += vec4(mul(v.xy, wm), mul(v.zw, wm));
        wm = mul(wm, w);
    }
    result = scale * sum;
}
