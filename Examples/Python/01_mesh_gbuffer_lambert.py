#!/usr/bin/env python3
"""A mesh's g-buffer (view-space normals) and a Lambert pass over it, built in Python: the
mirror of Examples/Cxx/01-MeshGBufferLambert (same picture). The light is then moved, which
re-runs the lighting pass only, and the pipeline is saved.

    python3 01_mesh_gbuffer_lambert.py MESH OUTPUT.png [SIZE]
"""
import sys

import gratin


def main(mesh_file, output, size=512):
    pipeline = gratin.Pipeline()
    pipeline.size = (size, size)

    # The geometry pass: the default shaders write view-space normals, alpha 1 on the mesh.
    mesh = pipeline.add("gratin.generic.object", "gbuffer")
    mesh.set_setting("mesh", mesh_file)
    mesh.set_ports([], ["normal"])

    # The lighting pass reads the g-buffer; its light direction is a parameter.
    lambert = pipeline.add("gratin.generic.image", "lambert")
    lambert.set_ports(["normal"], ["shaded"])
    lambert.add_parameter("light", "vec3", (-0.4, 0.5, 0.8))
    lambert.set_source("fragment", """
void main() {
    vec4 g = texture(normal, texcoord);
    vec3 n = normalize(g.xyz * 2.0 - 1.0);
    float diffuse = max(dot(n, normalize(light)), 0.0);
    shaded = g.a > 0.5 ? vec4(vec3(0.1) + vec3(0.85, 0.8, 0.7) * diffuse, 1.0)
                       : vec4(0.2, 0.22, 0.25, 1.0);
}
""")
    pipeline.connect("gbuffer.normal", "lambert.normal")
    pipeline.evaluate()

    lambert.set("light", (0.6, 0.3, 0.7))
    print(f"moving the light re-ran {pipeline.evaluate()['executed']} node(s)")

    gratin.write_image(output, pipeline.render("lambert"))
    pipeline.save(output + ".gratin")


if __name__ == "__main__":
    if len(sys.argv) < 3:
        sys.exit(__doc__)
    try:
        main(sys.argv[1], sys.argv[2], int(sys.argv[3]) if len(sys.argv) > 3 else 512)
    except gratin.Error as error:
        sys.exit(f"01_mesh_gbuffer_lambert: {error}")
