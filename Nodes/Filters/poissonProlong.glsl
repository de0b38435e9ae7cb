#version 450 core
// Coarse to fine: u + the bilinearly interpolated coarse correction, fixed pixels unchanged.
layout(location = 0) out vec4 result;
uniform sampler2D u;
uniform sampler2D correction;
uniform sampler2D mask;
in vec2 texcoord;

void main() {
    ivec2 p = ivec2(gl_FragCoord.xy);
    vec4 current = texelFetch(u, p, 0);
    if (texelFetch(mask, p, 0).a > 0.5) {
        result = current;
        return;
    }
    // Fine pixel p's centre, in the coarse texture's coordinates.
    vec2 coarse = (vec2(p) + 0.5) / (2.0 * vec2(textureSize(correction, 0)));
    result = vec4(current.rgb + texture(correction, coarse).rgb, 1.0);
}
