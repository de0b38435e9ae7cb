// Colour transfer by mean and variance (Reinhard et al. 2001): each channel of the image,
// in RGB or l-alpha-beta, is shifted and scaled to the palette's mean and standard deviation.
layout(location = 0) out vec4 result;
uniform sampler2D image;
uniform sampler2D imageSum, imageSquares;      // 1x1 totals of the image
uniform sampler2D paletteSum, paletteSquares;  // 1x1 totals of the palette
uniform bool lab;
uniform float amount;
in vec2 texcoord;

// toLab() and fromLab() come from labSpace.glsl, which ColorTransferNode puts before this file.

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
