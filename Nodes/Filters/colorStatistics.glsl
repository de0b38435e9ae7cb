// One step of a GPU reduction to the mean and variance of an image: each output texel sums a
// 4x4 block of the level below. The first step reads the image (in RGB or in Reinhard's
// l-alpha-beta space), later steps read the sums of the previous one.
layout(location = 0) out vec4 sum;         // rgb: sum of values, a: number of pixels
layout(location = 1) out vec4 sumSquares;  // rgb: sum of squared values
uniform sampler2D values;
uniform sampler2D squares;
uniform bool firstStep;
uniform bool lab;
in vec2 texcoord;

// toLab() comes from labSpace.glsl, which ColorTransferNode puts before this file.

void main() {
    ivec2 size = textureSize(values, 0);
    ivec2 base = 4 * ivec2(gl_FragCoord.xy);
    sum = vec4(0.0);
    sumSquares = vec4(0.0);
    for (int j = 0; j < 4; ++j)
        for (int i = 0; i < 4; ++i) {
            ivec2 q = base + ivec2(i, j);
            if (q.x >= size.x || q.y >= size.y) continue;
            if (firstStep) {
                vec3 c = texelFetch(values, q, 0).rgb;
                if (lab) c = toLab(c);
                sum += vec4(c, 1.0);
                sumSquares += vec4(c * c, 0.0);
            } else {
                sum += texelFetch(values, q, 0);
                sumSquares += texelFetch(squares, q, 0);
            }
        }
}
