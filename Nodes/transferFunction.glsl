#version 450 core
// A piecewise-linear transfer function: texel i holds the ramp at i / (width - 1), the ramp's
// [0, 1] placed at [window.x, window.y].
layout(location = 0) out vec4 ramp;
uniform int count;  // 2 to 64 points
uniform float positions[64];
uniform vec4 colors[64];
uniform vec2 window;
uniform float opacity;
uniform float width;

void main() {
    float v = floor(gl_FragCoord.x) / max(width - 1.0, 1.0);
    float span = window.y - window.x;
    float u = abs(span) > 1e-12 ? (v - window.x) / span : (v < window.x ? 0.0 : 1.0);
    vec4 c = colors[0];
    if (u >= positions[count - 1]) {
        c = colors[count - 1];
    } else if (u > positions[0]) {
        for (int i = 1; i < count; ++i) {
            if (u > positions[i]) continue;
            float d = positions[i] - positions[i - 1];
            c = mix(colors[i - 1], colors[i], d > 0.0 ? (u - positions[i - 1]) / d : 1.0);
            break;
        }
    }
    ramp = vec4(c.rgb, clamp(c.a * opacity, 0.0, 1.0));
}
