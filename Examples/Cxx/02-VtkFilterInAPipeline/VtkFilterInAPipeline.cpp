// A Gratin filter inside a VTK pipeline, shown in a VTK window: reader -> vtkGratinImageFilter
// (the node library's unsharp mask, its amount set by name) -> vtkImageViewer2. No context
// handling and no conversion in sight: the filter does both.
//   02-VtkFilterInAPipeline IMAGE.png WINDOW.png
#include <gratin/Pipeline.h>
#include <gratin/vtk/vtkGratinImageFilter.h>
#include <vtkImageData.h>
#include <vtkImageViewer2.h>
#include <vtkNew.h>
#include <vtkPNGReader.h>
#include <vtkPNGWriter.h>
#include <vtkRenderWindow.h>
#include <vtkWindowToImageFilter.h>

#include <cstdlib>
#include <iostream>

int main(int argc, char* argv[]) {
    if (argc != 3) {
        std::cerr << "usage: 02-VtkFilterInAPipeline IMAGE.png WINDOW.png\n";
        return 2;
    }
    if (!std::getenv("DISPLAY")) {
        std::cerr << "02-VtkFilterInAPipeline: VTK's window needs X (try xvfb-run -a)\n";
        return 2;
    }
    vtkNew<vtkPNGReader> reader;
    reader->SetFileName(argv[1]);

    vtkNew<vtkGratinImageFilter> sharpen;
    sharpen->SetInputConnection(sharpen->AddInputImage("photo"), reader->GetOutputPort());
    gratin::Pipeline& pipeline = sharpen->GetPipeline();
    pipeline.add("gratin.filter.sharpen", "sharpen");
    pipeline.connect("photo", "sharpen");
    sharpen->SetParameter("sharpen/unsharp.amount", 3.0);
    sharpen->Update();
    if (sharpen->GetOutput()->GetNumberOfPoints() == 0) return 1;  // its VTK error said why

    vtkNew<vtkImageViewer2> viewer;
    viewer->SetInputConnection(sharpen->GetOutputPort());
    viewer->SetColorWindow(255);  // 8-bit sRGB out, shown as it is
    viewer->SetColorLevel(127.5);
    viewer->SetSize(240, 240);
    viewer->GetRenderWindow()->SetOffScreenRendering(1);
    viewer->Render();

    vtkNew<vtkWindowToImageFilter> grab;
    grab->SetInput(viewer->GetRenderWindow());
    vtkNew<vtkPNGWriter> writer;
    writer->SetFileName(argv[2]);
    writer->SetInputConnection(grab->GetOutputPort());
    writer->Write();
    return 0;
}
