// A relief map (Examples/pipelines/relief-map.gratin) with a legend drawn by VTK: a scalar bar
// whose colours are the map's own tint ramp over the DEM's range, rendered by the VTK scene
// node and composited over the map in Gratin.
//   03-SceneNodeWithScalarBar RELIEF-MAP.gratin OUTPUT.png
#include <gratin/Pipeline.h>
#include <gratin/engine/generic/GenericImageNode.h>
#include <gratin/engine/io/ImageFile.h>
#include <gratin/vtk/VtkSceneNode.h>
#include <vtkColorTransferFunction.h>
#include <vtkNew.h>
#include <vtkRenderer.h>
#include <vtkScalarBarActor.h>
#include <vtkTextProperty.h>

#include <iostream>
#include <string>

int main(int argc, char* argv[]) {
    if (argc != 3) {
        std::cerr << "usage: 03-SceneNodeWithScalarBar RELIEF-MAP.gratin OUTPUT.png\n";
        return 2;
    }
    try {
        gratin::Pipeline pipeline(argv[1]);
        pipeline.evaluate();  // reads the DEM: its range and the map's size are known now
        const gratin::RasterMetadata& dem = *pipeline.node("dem").outputMetadata(0);
        pipeline.setSize(pipeline.node("relief").outputSize());

        // The tint node's five stops (linear) as VTK colours (display values: sRGB).
        vtkNew<vtkColorTransferFunction> ramp;
        const gratin::Node& tint = pipeline.node("tint");
        for (int i = 0; i < 5; ++i) {
            const gratin::Parameter& stop = tint.parameters().at("stop" + std::to_string(i));
            ramp->AddRGBPoint(dem.minValue + (dem.maxValue - dem.minValue) * i / 4.0,
                              gratin::linearToSrgb(float(stop.component(0))),
                              gratin::linearToSrgb(float(stop.component(1))),
                              gratin::linearToSrgb(float(stop.component(2))));
        }
        vtkNew<vtkScalarBarActor> legend;
        legend->SetLookupTable(ramp);
        legend->SetTitle(("elevation (" + dem.valueUnit + ")").c_str());
        legend->SetNumberOfLabels(5);
        legend->SetLabelFormat("%.0f");
        legend->GetTitleTextProperty()->ItalicOff();
        legend->GetLabelTextProperty()->ItalicOff();
        legend->SetPosition(0.74, 0.05);
        legend->SetWidth(0.24);
        legend->SetHeight(0.4);

        pipeline.addType(gratin::VtkSceneNode::makeHandle());
        auto& scene = pipeline.add<gratin::VtkSceneNode>("legend");
        scene.renderer()->AddActor2D(legend);

        // Premultiplied VTK colour over the map.
        auto& over = pipeline.add<gratin::GenericImageNode>("over");
        over.setPortNames({"scene", "map"}, {"composited"});
        over.setSource(gratin::gl::ShaderStage::Fragment, R"(
void main() {
    vec4 s = texture(scene, texcoord);
    composited = s + (1.0 - s.a) * texture(map, texcoord);
}
)");
        pipeline.connect("legend", "over.scene");
        pipeline.connect("relief", "over.map");
        gratin::writeImage(argv[2], pipeline.render("over"));
    } catch (const std::exception& e) {
        std::cerr << "03-SceneNodeWithScalarBar: " << e.what() << '\n';
        return 1;
    }
    return 0;
}
