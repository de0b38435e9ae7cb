// Reinhard et al.'s l-alpha-beta space, shared by the colour statistics and the transfer
// (each shader's #version comes before this, see ColorTransferNode::init).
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
