#version 450 core
// One level's 5-point operator L e = (sum_q w_pq e_q - (sum_q w_pq + g_p) e_p) / h2, either as
// half a red-black Gauss-Seidel sweep of L e = f (the cells of one colour are relaxed, over-
// relaxed by omega, and the others copied) or as the residual f - L e. Neighbours outside the
// image do not count (Neumann borders).
// - The finest level: 'level' is the mask (a > 0.5: fixed, rgb: its value); every neighbour has
//   weight 1 and u holds the fixed values, so they enter through the sum.
// - Coarser levels solve for a correction: 'level' holds the coarsened coefficients (r, g: the
//   weights to the right and upper neighbours; b: g_p, the grounding by fixed cells; a > 0.5:
//   every child fixed; poissonCoarsen.glsl), and a fixed cell's correction is 0.
layout(location = 0) out vec4 result;
uniform sampler2D u;
uniform sampler2D f;
uniform sampler2D level;
uniform float h2;
uniform float omega;
uniform bool finest;
uniform bool residual;
uniform int colour;  // relaxed cells: (x + y) % 2 == colour; -1: all (a copy when omega is 0)
in vec2 texcoord;

void main() {
    ivec2 p = ivec2(gl_FragCoord.xy);
    ivec2 size = textureSize(u, 0);
    vec4 here = texelFetch(level, p, 0);
    vec3 centre = texelFetch(u, p, 0).rgb;
    if (!residual && colour >= 0 && (p.x + p.y) % 2 != colour) {
        result = vec4(centre, 1.0);
        return;
    }
    if (here.a > 0.5) {
        result = residual ? vec4(0.0) : vec4(finest ? here.rgb : vec3(0.0), 1.0);
        return;
    }
    const ivec2 offsets[4] = ivec2[](ivec2(1, 0), ivec2(-1, 0), ivec2(0, 1), ivec2(0, -1));
    vec3 sum = vec3(0.0);
    float diagonal = finest ? 0.0 : here.b;
    for (int i = 0; i < 4; ++i) {
        ivec2 q = p + offsets[i];
        if (any(lessThan(q, ivec2(0))) || any(greaterThanEqual(q, size))) continue;
        // A cell stores the weights of its edges to the right and up; the others are its
        // neighbours'.
        float w = 1.0;
        if (!finest) w = i == 0 ? here.r : i == 1 ? texelFetch(level, q, 0).r
                       : i == 2 ? here.g : texelFetch(level, q, 0).g;
        sum += w * texelFetch(u, q, 0).rgb;
        diagonal += w;
    }
    vec3 rhs = texelFetch(f, p, 0).rgb;
    if (residual) {
        result = vec4(rhs - (sum - diagonal * centre) / h2, 0.0);
        return;
    }
    vec3 jacobi = diagonal > 0.0 ? (sum - h2 * rhs) / diagonal : centre;
    result = vec4(mix(centre, jacobi, omega), 1.0);
}
