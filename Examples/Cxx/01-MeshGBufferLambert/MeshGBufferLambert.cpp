// A mesh's g-buffer (view-space normals) and a Lambert pass over it, built in code; the
// light is then moved, which re-runs the lighting pass only, and the pipeline is saved.
//   01-MeshGBufferLambert MESH OUTPUT.png [SIZE]
#include <gratin/Pipeline.h>
#include <gratin/engine/generic/GenericImageNode.h>
#include <gratin/engine/io/ImageFile.h>
#include <gratin/nodes/GenericObjectNode.h>

#include <iostream>
#include <string>

int main(int argc, char* argv[]) {
    if (argc < 3) {
        std::cerr << "usage: 01-MeshGBufferLambert MESH OUTPUT.png [SIZE]\n";
        return 2;
    }
    const int size = argc > 3 ? std::stoi(argv[3]) : 512;
    try {
        gratin::Pipeline pipeline;
        pipeline.setSize({size, size});

        // The geometry pass: the default shaders write view-space normals, alpha 1 on the mesh.
        auto& mesh = pipeline.add<gratin::nodes::GenericObjectNode>("gbuffer");
        mesh.setMeshFile(argv[1]);
        mesh.setPortNames({}, {"normal"});

        // The lighting pass reads the g-buffer; its light direction is a parameter.
        auto& lambert = pipeline.add<gratin::GenericImageNode>("lambert");
        lambert.setPortNames({"normal"}, {"shaded"});
        gratin::Parameter light("light", gratin::ParameterType::Vec3);
        light.setDefault({-0.4, 0.5, 0.8});
        lambert.addUserParameter(light);
        lambert.setSource(gratin::gl::ShaderStage::Fragment, R"(
void main() {
    vec4 g = texture(normal, texcoord);
    vec3 n = normalize(g.xyz * 2.0 - 1.0);
    float diffuse = max(dot(n, normalize(light)), 0.0);
    shaded = g.a > 0.5 ? vec4(vec3(0.1) + vec3(0.85, 0.8, 0.7) * diffuse, 1.0)
                       : vec4(0.2, 0.22, 0.25, 1.0);
}
)");
        pipeline.connect("gbuffer.normal", "lambert.normal");
        pipeline.evaluate();

        pipeline.set("lambert.light", "0.6 0.3 0.7");
        const gratin::EvaluationStats stats = pipeline.evaluate();
        std::cout << "moving the light re-ran " << stats.executed << " node(s)\n";

        gratin::writeImage(argv[2], pipeline.render("lambert"));
        pipeline.save(std::string(argv[2]) + ".gratin");
    } catch (const std::exception& e) {
        std::cerr << "01-MeshGBufferLambert: " << e.what() << '\n';
        return 1;
    }
    return 0;
}
