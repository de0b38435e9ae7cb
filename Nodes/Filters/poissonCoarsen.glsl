#version 450 core
// The next coarser level's coefficients from a level's (see poissonStencil.glsl), for 2x2 cells.
// - A cell's weight to its right (upper) neighbour is half the sum of the two fine edges crossing
//   between them: the same 5-point Laplacian at twice the spacing where nothing is fixed.
// - Grounding is kept by side as a wall at a distance: a child grounded by g on a side sees a
//   wall 1/g of its spacing away, and the coarse centre is half a child spacing farther from it
//   or nearer to it; the coarse cell's grounding adds 1 / that distance over its children (a
//   wall's conductance). So a fixed pixel or border keeps pinning the coarse levels at the place
//   it really is, whether or not it lines up with the coarse cells (fixing every coarse cell with
//   a fixed child instead converged at about x0.75 a cycle).
// - A cell is fixed only when all its children are.
layout(location = 0) out vec4 coefficients;  // weight right, weight up, grounding, fixed
layout(location = 1) out vec4 grounding;     // by side: +x, -x, +y, -y
uniform sampler2D fineCoefficients;
uniform sampler2D fineGrounding;
in vec2 texcoord;

float wall(float g, bool nearer) {
    if (g <= 0.0) return 0.0;
    float distance = 1.0 / g + (nearer ? -0.5 : 0.5);  // in child spacings
    return 1.0 / max(distance, 1.0 / 16.0);
}

void main() {
    ivec2 p = ivec2(gl_FragCoord.xy);
    ivec2 size = textureSize(fineCoefficients, 0);
    bool allFixed = true;
    vec2 weights = vec2(0.0);
    vec4 sides = vec4(0.0);
    for (int j = 0; j < 2; ++j)
        for (int i = 0; i < 2; ++i) {
            ivec2 q = 2 * p + ivec2(i, j);
            if (q.x >= size.x || q.y >= size.y) continue;
            vec4 c = texelFetch(fineCoefficients, q, 0);
            if (c.a > 0.5) continue;
            allFixed = false;
            vec4 g = texelFetch(fineGrounding, q, 0);
            weights += vec2(i == 1 ? c.r : 0.0, j == 1 ? c.g : 0.0);
            // A child on the left half is nearer than the coarse centre to a wall on its right.
            sides += vec4(wall(g.x, i == 0), wall(g.y, i == 1), wall(g.z, j == 0), wall(g.w, j == 1));
        }
    if (allFixed) {
        coefficients = vec4(0.0, 0.0, 0.0, 1.0);
        grounding = vec4(0.0);
        return;
    }
    coefficients = vec4(0.5 * weights, dot(sides, vec4(1.0)), 0.0);
    grounding = sides;
}
