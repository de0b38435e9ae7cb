#version 450 core
// The viewer's and the thumbnails' display of an engine texture: pan/zoom window, channel,
// exposure, tone operator and display transfer, or false colour. Mirrors toneMap() in
// ViewSettings.cpp, which the pixel probe uses: change both together.
uniform sampler2D image;
uniform sampler2D imageB;  // the second output of an A/B wipe
uniform bool hasB;
uniform float wipeX;       // framebuffer x from which imageB is shown
uniform vec4 viewport;     // x, y, width, height of the drawn rectangle, framebuffer pixels
uniform vec2 centre;       // level-0 texel at the rectangle's centre
uniform float zoom;        // framebuffer pixels per level-0 texel
uniform int level;
uniform int channel;       // 0 RGB, 1 R, 2 G, 3 B, 4 A, 5 luminance
uniform int toneOperator;  // 0 clamp, 1 Reinhard, 2 ACES fit
uniform float exposure;
uniform bool srgb;
uniform float gamma;
uniform bool falseColour;
uniform vec2 range;
uniform vec3 stops[5];
uniform vec3 background;
out vec4 colour;

float luminance(vec4 c) { return dot(c.rgb, vec3(0.2126, 0.7152, 0.0722)); }

float applyOperator(float x) {
    x = max(x, 0.0);
    if (toneOperator == 1) return x / (1.0 + x);
    if (toneOperator == 2) return clamp((x * (2.51 * x + 0.03)) / (x * (2.43 * x + 0.59) + 0.14), 0.0, 1.0);
    return min(x, 1.0);
}

float applyTransfer(float x) {
    if (srgb) return x <= 0.0031308 ? 12.92 * x : 1.055 * pow(x, 1.0 / 2.4) - 0.055;
    return pow(x, 1.0 / max(gamma, 1e-3));
}

vec3 colourMap(float t) {
    t = clamp(t, 0.0, 1.0) * 4.0;
    int i = min(int(t), 3);
    return mix(stops[i], stops[i + 1], t - float(i));
}

vec4 fetch(sampler2D s, vec2 uv) {
    int lod = min(level, textureQueryLevels(s) - 1);
    ivec2 size = textureSize(s, lod);
    // Magnified: the exact texel (what the probe reads); minified: the texture's own filter.
    if (zoom * float(1 << lod) >= 1.0)
        return texelFetch(s, clamp(ivec2(floor(uv * vec2(size))), ivec2(0), size - 1), lod);
    return textureLod(s, uv, float(lod));
}

void main() {
    vec2 texel = centre + (gl_FragCoord.xy - viewport.xy - 0.5 * viewport.zw) / zoom;
    vec2 uv = texel / vec2(textureSize(image, 0));
    if (any(lessThan(uv, vec2(0.0))) || any(greaterThanEqual(uv, vec2(1.0)))) {
        colour = vec4(background, 1.0);
        return;
    }
    vec4 t = hasB && gl_FragCoord.x >= wipeX ? fetch(imageB, uv) : fetch(image, uv);
    float value = channel == 1 ? t.r : channel == 2 ? t.g : channel == 3 ? t.b
                : channel == 4 ? t.a : luminance(t);
    if (falseColour) {
        colour = vec4(colourMap((value - range.x) / max(range.y - range.x, 1e-20)), 1.0);
        return;
    }
    float scale = exp2(exposure);
    vec3 v = channel == 0 ? t.rgb : vec3(value);
    colour = vec4(applyTransfer(applyOperator(v.r * scale)), applyTransfer(applyOperator(v.g * scale)),
                  applyTransfer(applyOperator(v.b * scale)), 1.0);
}
