// A mesh shaded by Gratin (g-buffer + Lambert) in a VTK window: VTK's trackball turns the
// Gratin camera (each drag re-runs the two passes the camera reaches), and VTK's axes are drawn
// over the render at the same camera, so both stay aligned.
//   04-InteractiveCamera MESH [WINDOW.png TURNS]   (without a picture to write: interactive)
#include <gratin/Pipeline.h>
#include <gratin/engine/generic/GenericImageNode.h>
#include <gratin/nodes/GenericObjectNode.h>
#include <gratin/vtk/VtkCameraLink.h>
#include <gratin/vtk/vtkGratinImageFilter.h>
#include <vtkAxesActor.h>
#include <vtkCamera.h>
#include <vtkImageActor.h>
#include <vtkImageMapper3D.h>
#include <vtkInteractorStyleTrackballCamera.h>
#include <vtkNew.h>
#include <vtkPNGWriter.h>
#include <vtkRenderWindow.h>
#include <vtkRenderWindowInteractor.h>
#include <vtkRenderer.h>
#include <vtkWindowToImageFilter.h>

#include <cstdlib>
#include <iostream>
#include <string>

int main(int argc, char* argv[]) {
    if (argc != 2 && argc != 4) {
        std::cerr << "usage: 04-InteractiveCamera MESH [WINDOW.png TURNS]\n";
        return 2;
    }
    if (!std::getenv("DISPLAY")) {
        std::cerr << "04-InteractiveCamera: VTK's window needs X (try xvfb-run -a)\n";
        return 2;
    }
    const int size = 320;
    vtkNew<vtkGratinImageFilter> gratin;
    gratin::Pipeline& pipeline = gratin.Get()->GetPipeline();
    pipeline.setSize({size, size});
    auto& mesh = pipeline.add<gratin::nodes::GenericObjectNode>("gbuffer");
    mesh.setMeshFile(argv[1]);
    mesh.setPortNames({}, {"normal"});
    auto& lambert = pipeline.add<gratin::GenericImageNode>("lambert");
    lambert.setPortNames({"normal"}, {"shaded"});
    lambert.setSource(gratin::gl::ShaderStage::Fragment, R"(
void main() {
    vec4 g = texture(normal, texcoord);
    float d = max(dot(normalize(g.xyz * 2.0 - 1.0), normalize(vec3(-0.4, 0.5, 0.8))), 0.0);
    shaded = g.a > 0.5 ? vec4(vec3(0.1) + vec3(0.85, 0.8, 0.7) * d, 1.0) : vec4(0.2, 0.22, 0.25, 1.0);
}
)");
    pipeline.connect("gbuffer.normal", "lambert.normal");
    gratin->Update();                                             // frames the mesh
    if (gratin->GetOutput()->GetNumberOfPoints() == 0) return 1;  // its VTK error said why

    // Layer 0: the Gratin render, filling the window. Layer 1: VTK's props and the trackball.
    vtkNew<vtkImageActor> image;
    image->GetMapper()->SetInputConnection(gratin->GetOutputPort());
    vtkNew<vtkRenderer> background;
    background->AddActor(image);
    background->InteractiveOff();
    background->ResetCamera();
    background->GetActiveCamera()->ParallelProjectionOn();
    background->GetActiveCamera()->SetParallelScale(0.5 * size);
    vtkNew<vtkRenderer> scene;
    scene->SetLayer(1);
    vtkNew<vtkAxesActor> axes;
    axes->SetTotalLength(100, 100, 100);
    scene->AddActor(axes);

    vtkNew<vtkRenderWindow> window;
    window->SetNumberOfLayers(2);
    window->AddRenderer(background);
    window->AddRenderer(scene);
    window->SetSize(size, size);
    window->SetWindowName("Gratin in VTK: drag to turn");

    gratin::VtkCameraLink link(scene->GetActiveCamera(), gratin, "gbuffer");
    link.pullFromGratin();
    scene->ResetCameraClippingRange();

    if (argc == 2) {
        vtkNew<vtkRenderWindowInteractor> interactor;
        vtkNew<vtkInteractorStyleTrackballCamera> style;
        interactor->SetInteractorStyle(style);
        interactor->SetRenderWindow(window);
        window->Render();
        interactor->Start();
        return 0;
    }
    // Without a user: what a drag does, a few times, then the window as a picture.
    window->SetOffScreenRendering(1);
    const int turns = std::stoi(argv[3]);
    for (int i = 0; i < turns; ++i) {
        scene->GetActiveCamera()->Azimuth(25.0);
        scene->ResetCameraClippingRange();
        window->Render();
    }
    vtkNew<vtkWindowToImageFilter> grab;
    grab->SetInput(window);
    vtkNew<vtkPNGWriter> writer;
    writer->SetFileName(argv[2]);
    writer->SetInputConnection(grab->GetOutputPort());
    writer->Write();
    return 0;
}
