#version 450 core
// Colour transfer by mean and variance (Reinhard et al. 2001): each channel of the image,
// in RGB or l-alpha-beta, is shifted and scaled to the palette's mean and standard deviation.
layout(location = 0) out vec4 result;
uniform sampler2D image;
uniform sampler2D imageSum, imageSquares;      // 1x1 totals of the image
uniform sampler2D paletteSum, paletteSquares;  // 1x1 totals of the palette
uniform bool lab;
uniform float amount;
in vec2 texcoord;

const mat3 rgbToLms = transpose(mat3(0.3811, 0.5783, 0.0402, 0.1967, 0.7244, 0.0782,
                                     0.0241, 0.1288, 0.8444));
const mat3 toOpponent = transpose(mat3(1.0, 1.0, 1.0, 1.0, 1.0, -2.0, 1.0, -1.0, 0.0));
const mat3 fromOpponent = transpose(mat3(1.0, 1.0, 1.0, 1.0, 1.0, -1.0, 1.0, -2.0, 0.0));

vec3 toLab(vec3 rgb) {
    vec3 lms = log(max(rgbToLms * rgb, vec3(1e-4))) / log(10.0);
    return vec3(1.0 / sqrt(3.0), 1.0 / sqrt(6.0), 1.0 / sqrt(2.0)) * (toOpponent * lms);
}

vec3 fromLab(vec3 lab) {
    vec3 lms = fromOpponent * (vec3(sqrt(3.0) / 3.0, sqrt(6.0) / 6.0, sqrt(2.0) / 2.0) * lab);
    // The exact inverse, not the paper's rounded one, so that there and back is the identity.
    return inverse(rgbToLms) * pow(vec3(10.0), lms);
}

void stats(sampler2D sums, sampler2D squares, out vec3 mean, out vec3 deviation) {
    vec4 s = texelFetch(sums, ivec2(0), 0);
    mean = s.rgb / s.a;
    deviation = sqrt(max(texelFetch(squares, ivec2(0), 0).rgb / s.a - mean * mean, vec3(0.0)));
}

void main() {
    vec4 c = texelFetch(image, ivec2(gl_FragCoord.xy), 0);  // the output has the image's size
    vec3 meanI, devI, meanP, devP;
    stats(imageSum, imageSquares, meanI, devI);
    stats(paletteSum, paletteSquares, meanP, devP);
    vec3 v = lab ? toLab(c.rgb) : c.rgb;
    // A flat channel (deviation 0) only moves to the palette's mean.
    vec3 scale = mix(vec3(1.0), devP / max(devI, vec3(1e-8)), step(vec3(1e-8), devI));
    vec3 moved = (v - meanI) * scale + meanP;
    vec3 rgb = lab ? fromLab(moved) : moved;
    result = vec4(mix(c.rgb, rgb, amount), c.a);
}
