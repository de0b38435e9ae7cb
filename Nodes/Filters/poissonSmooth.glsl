#version 450 core
// One weighted-Jacobi sweep of lap(u) = f with spacing^2 = h2; fixed pixels keep their value
// (the constraint's value on the finest level, a zero correction below it). Neumann borders:
// a neighbour outside the image does not count.
layout(location = 0) out vec4 result;
uniform sampler2D u;
uniform sampler2D f;
uniform sampler2D mask;  // a > 0.5: fixed, rgb: the value on the finest level
uniform float h2;
uniform float omega;
uniform bool finest;
in vec2 texcoord;

void main() {
    ivec2 p = ivec2(gl_FragCoord.xy);
    ivec2 size = textureSize(u, 0);
    vec4 m = texelFetch(mask, p, 0);
    if (m.a > 0.5) {
        result = vec4(finest ? m.rgb : vec3(0.0), 1.0);
        return;
    }
    vec3 sum = vec3(0.0);
    float n = 0.0;
    const ivec2 offsets[4] = ivec2[](ivec2(1, 0), ivec2(-1, 0), ivec2(0, 1), ivec2(0, -1));
    for (int i = 0; i < 4; ++i) {
        ivec2 q = p + offsets[i];
        if (any(lessThan(q, ivec2(0))) || any(greaterThanEqual(q, size))) continue;
        sum += texelFetch(u, q, 0).rgb;
        n += 1.0;
    }
    vec3 current = texelFetch(u, p, 0).rgb;
    vec3 jacobi = (sum - h2 * texelFetch(f, p, 0).rgb) / max(n, 1.0);
    result = vec4(mix(current, jacobi, omega), 1.0);
}
