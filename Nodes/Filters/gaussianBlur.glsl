#version 450 core
// One direction of a separable Gaussian blur: run once along x, once along y.
layout(location = 0) out vec4 result;
uniform sampler2D image;
uniform ivec2 direction;  // (1, 0) or (0, 1)
uniform float sigma;      // pixels
uniform int radius;       // ceil(3 sigma)
in vec2 texcoord;

void main() {
    ivec2 size = textureSize(image, 0);
    ivec2 p = ivec2(gl_FragCoord.xy);
    vec4 sum = vec4(0.0);
    float total = 0.0;
    for (int i = -radius; i <= radius; ++i) {
        float w = radius == 0 ? 1.0 : exp(-0.5 * float(i * i) / (sigma * sigma));
        // Clamped to the edge, as the textures' wrap mode does for filtered lookups.
        sum += w * texelFetch(image, clamp(p + i * direction, ivec2(0), size - 1), 0);
        total += w;
    }
    result = sum / total;
}
