// The VTK bridge as a VTK user meets it: conversions, vtkGratinImageFilter in a VTK pipeline,
// and in a VTK render window (under Xvfb: the GLX/EGL switch inside the filter).
#include <gtest/gtest.h>
#include <vtkCallbackCommand.h>
#include <vtkCamera.h>
#include <vtkCommand.h>
#include <vtkDoubleArray.h>
#include <vtkImageCanvasSource2D.h>
#include <vtkImageData.h>
#include <vtkImageViewer2.h>
#include <vtkLookupTable.h>
#include <vtkNew.h>
#include <vtkPNGReader.h>
#include <vtkPointData.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkScalarBarActor.h>
#include <vtkSphereSource.h>
#include <vtkUnsignedCharArray.h>
#include <vtkWindowToImageFilter.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <glm/geometric.hpp>
#include <map>

#include "gratin/Pipeline.h"
#include "gratin/engine/generic/GenericImageNode.h"
#include "gratin/engine/generic/GenericMeshNode.h"
#include "gratin/engine/io/ImageFile.h"
#include "gratin/vtk/ImageConversion.h"
#include "gratin/vtk/MeshConversion.h"
#include "gratin/vtk/VtkCameraLink.h"
#include "gratin/vtk/VtkSceneNode.h"
#include "gratin/vtk/vtkGratinImageFilter.h"

using namespace gratin;
namespace fs = std::filesystem;

namespace {

const std::string kData = GRATIN_TEST_DATA_DIR;

Image ramp(int w, int h) {
    Image image(w, h);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            float* p = image.pixel(x, y);
            p[0] = float(x) / float(w - 1);
            p[1] = float(y) / float(h - 1);
            p[2] = 2.5f;  // HDR: kept by float, clamped by 8-bit
            p[3] = 0.5f;
        }
    return image;
}

/** Collects the VTK errors an object reports. */
struct ErrorLog {
    std::string text;
    vtkNew<vtkCallbackCommand> callback;
    explicit ErrorLog(vtkObject* object) {
        callback->SetClientData(this);
        callback->SetCallback([](vtkObject*, unsigned long, void* self, void* message) {
            static_cast<ErrorLog*>(self)->text += static_cast<const char*>(message);
        });
        object->AddObserver(vtkCommand::ErrorEvent, callback);
    }
};

/** An inverting shading with a gain: out = (1 - in) * gain, alpha 1. */
void buildInvert(Pipeline& p, const std::string& input) {
    auto& invert = p.add<GenericImageNode>("invert");
    invert.setPortNames({"img"}, {"inverted"});
    Parameter gain("gain", ParameterType::Float);
    gain.setDefault({1.0});
    invert.addUserParameter(gain);
    invert.setSource(gl::ShaderStage::Fragment,
                     "void main() { inverted = vec4((1.0 - texture(img, texcoord).rgb) * gain, "
                     "1.0); }\n");
    p.connect(input, "invert.img");
}

TEST(VtkImageConversion, FloatKeepsEveryValueAndVtkRowsStartAtTheBottom) {
    const Image image = ramp(5, 3);
    vtkSmartPointer<vtkImageData> converted = toVtkImage(image);
    int dims[3];
    converted->GetDimensions(dims);
    EXPECT_EQ(dims[0], 5);
    EXPECT_EQ(dims[1], 3);
    EXPECT_EQ(dims[2], 1);
    vtkDataArray* scalars = converted->GetPointData()->GetScalars();
    ASSERT_EQ(scalars->GetNumberOfComponents(), 4);
    ASSERT_EQ(scalars->GetDataType(), VTK_FLOAT);
    // VTK's point (x, 0) is the image's bottom row.
    EXPECT_FLOAT_EQ(float(scalars->GetComponent(vtkIdType(0 * 5 + 4), 0)), image.pixel(4, 2)[0]);
    EXPECT_FLOAT_EQ(float(scalars->GetComponent(vtkIdType(0 * 5 + 4), 1)), image.pixel(4, 2)[1]);
    EXPECT_FLOAT_EQ(float(scalars->GetComponent(0, 2)), 2.5f) << "HDR kept";
    const Image back = fromVtkImage(converted);
    EXPECT_EQ(back.pixels, image.pixels);
}

TEST(VtkImageConversion, EightBitIsSrgbBothWays) {
    const Image image = ramp(4, 4);
    vtkSmartPointer<vtkImageData> converted = toVtkImage(image, VtkPixelEncoding::Srgb8);
    vtkDataArray* scalars = converted->GetPointData()->GetScalars();
    ASSERT_EQ(scalars->GetDataType(), VTK_UNSIGNED_CHAR);
    const float* p = image.pixel(2, 3);  // VTK row 0
    EXPECT_EQ(scalars->GetComponent(2, 0), std::lround(linearToSrgb(p[0]) * 255.f));
    EXPECT_EQ(scalars->GetComponent(2, 2), 255) << "2.5 clamped";
    EXPECT_EQ(scalars->GetComponent(2, 3), 128) << "alpha stays linear";
    const Image back = fromVtkImage(converted);
    EXPECT_NEAR(back.pixel(2, 3)[0], p[0], 0.01f);
    EXPECT_NEAR(back.pixel(2, 3)[3], 128.f / 255.f, 1e-6f);
}

TEST(VtkImageConversion, OneComponentValuesAreGreyAndVolumesAreRefused) {
    vtkNew<vtkImageData> dem;
    dem->SetDimensions(2, 2, 1);
    vtkNew<vtkDoubleArray> heights;
    heights->SetNumberOfTuples(4);
    for (int i = 0; i < 4; ++i) heights->SetValue(i, 1000.0 + i);
    dem->GetPointData()->SetScalars(heights);
    const Image image = fromVtkImage(dem);
    EXPECT_FLOAT_EQ(image.pixel(1, 0)[0], 1003.f) << "VTK's last row is the image's top row";
    EXPECT_FLOAT_EQ(image.pixel(1, 0)[2], 1003.f);
    EXPECT_FLOAT_EQ(image.pixel(1, 0)[3], 1.f);

    vtkNew<vtkImageData> volume;
    volume->SetDimensions(2, 2, 3);
    volume->AllocateScalars(VTK_FLOAT, 1);
    EXPECT_THROW(fromVtkImage(volume), Error);
}

TEST(VtkMeshConversion, APolyDataSourceBecomesADrawableMesh) {
    vtkNew<vtkSphereSource> sphere;
    sphere->SetThetaResolution(16);
    sphere->SetPhiResolution(8);
    sphere->Update();
    const MeshData mesh = meshFromVtkPolyData(sphere->GetOutput());
    EXPECT_EQ(mesh.positions.size(), std::size_t(sphere->GetOutput()->GetNumberOfPoints()));
    EXPECT_EQ(mesh.indices.size() / 3, std::size_t(sphere->GetOutput()->GetNumberOfPolys()));
    EXPECT_EQ(mesh.normals.size(), mesh.positions.size());
    EXPECT_NO_THROW(checkMesh(mesh));
}

TEST(VtkGratinImageFilter, ShadesAVtkReadersImageAndReRunsOnAParameterChange) {
    vtkNew<vtkPNGReader> reader;
    reader->SetFileName((kData + "/chelsea-48.png").c_str());
    vtkNew<vtkGratinImageFilter> filter;
    const int port = filter->AddInputImage("photo");
    buildInvert(filter->GetPipeline(), "photo");
    filter->SetOutputScalarTypeToFloat();
    filter->SetInputConnection(port, reader->GetOutputPort());
    ErrorLog errors(filter);
    filter->Update();
    ASSERT_EQ(errors.text, "");
    const Image photo = fromVtkImage(reader->GetOutput());
    Image out = fromVtkImage(filter->GetOutput());
    ASSERT_EQ(out.width, photo.width);
    ASSERT_EQ(out.height, photo.height);
    for (int y = 0; y < out.height; y += 7)
        for (int x = 0; x < out.width; x += 5)
            for (int c = 0; c < 3; ++c)
                ASSERT_NEAR(out.pixel(x, y)[c], 1.f - photo.pixel(x, y)[c], 1e-5f)
                    << x << "," << y << " channel " << c;

    filter->SetParameter("invert.gain", 0.5);
    filter->Update();
    out = fromVtkImage(filter->GetOutput());
    EXPECT_NEAR(out.pixel(10, 10)[1], 0.5f * (1.f - photo.pixel(10, 10)[1]), 1e-5f);
    EXPECT_EQ(filter->GetPipeline().evaluate().executed, 0) << "up to date after Update()";
}

TEST(VtkGratinImageFilter, APipelineFileGivesItsInputPortsAndErrorsAreVtkErrors) {
    const fs::path dir = fs::temp_directory_path() / ("gratin-vtk-" + std::to_string(::getpid()));
    fs::create_directories(dir);
    const std::string file = (dir / "invert.gratin").string();
    {
        Pipeline p;
        p.addImage("photo", ramp(2, 2));
        buildInvert(p, "photo");
        p.save(file);
    }
    vtkNew<vtkPNGReader> reader;
    reader->SetFileName((kData + "/chelsea-48.png").c_str());
    vtkNew<vtkGratinImageFilter> filter;
    filter->SetFileName(file.c_str());
    ASSERT_EQ(filter->GetNumberOfInputPorts(), 1);
    EXPECT_EQ(filter->GetInputNodeName(0), "photo");
    filter->SetInputConnection(0, reader->GetOutputPort());
    filter->Update();
    vtkImageData* out = filter->GetOutput();
    ASSERT_EQ(out->GetPointData()->GetScalars()->GetDataType(), VTK_UNSIGNED_CHAR)
        << "8-bit sRGB by default, as VTK's readers give";
    const Image photo = fromVtkImage(reader->GetOutput());
    EXPECT_NEAR(fromVtkImage(out).pixel(3, 4)[0], 1.f - photo.pixel(3, 4)[0], 0.01f);

    // A shader error: a VTK error naming the node and the line, the request fails, no crash.
    ErrorLog errors(filter);
    filter->GetPipeline().node<GenericImageNode>("invert").setSource(
        gl::ShaderStage::Fragment, "void main() {\n  inverted = nonsense;\n}\n");
    filter->Modified();
    filter->Update();
    EXPECT_NE(errors.text.find("node 'invert'"), std::string::npos) << errors.text;
    EXPECT_NE(errors.text.find("nonsense"), std::string::npos) << errors.text;

    vtkNew<vtkGratinImageFilter> missing;
    ErrorLog missingErrors(missing);
    missing->SetFileName((dir / "nothing.gratin").string().c_str());
    EXPECT_NE(missingErrors.text.find("nothing.gratin"), std::string::npos) << missingErrors.text;
    EXPECT_EQ(missing->GetNumberOfInputPorts(), 0);
    fs::remove_all(dir);
}

TEST(VtkGratinImageFilter, FeedsAVtkImageViewerInARenderWindow) {
    // Not a skip: a green run must have tried the window (./setup.sh test runs Xvfb).
    ASSERT_TRUE(std::getenv("DISPLAY")) << "VTK's windows need X: run under xvfb-run -a";
    // A uniform colour from a VTK source: the viewer's zoom cannot move what is compared.
    vtkNew<vtkImageCanvasSource2D> canvas;
    canvas->SetScalarTypeToUnsignedChar();
    canvas->SetNumberOfScalarComponents(3);
    canvas->SetExtent(0, 47, 0, 47, 0, 0);
    canvas->SetDrawColor(51, 102, 153);
    canvas->FillBox(0, 47, 0, 47);
    vtkNew<vtkGratinImageFilter> filter;
    filter->SetInputConnection(filter->AddInputImage("colour"), canvas->GetOutputPort());
    buildInvert(filter->GetPipeline(), "colour");
    // source -> Gratin -> viewer: the filter runs inside VTK's render, VTK's GLX context current.
    vtkNew<vtkImageViewer2> viewer;
    viewer->SetInputConnection(filter->GetOutputPort());
    viewer->GetRenderWindow()->SetOffScreenRendering(1);
    viewer->SetSize(48, 48);
    viewer->SetColorWindow(255);
    viewer->SetColorLevel(127.5);
    viewer->Render();
    vtkNew<vtkWindowToImageFilter> grab;
    grab->SetInput(viewer->GetRenderWindow());
    grab->Update();
    const Image shown = fromVtkImage(grab->GetOutput());
    ASSERT_EQ(shown.width, 48);
    const float red = 1.f - srgbToLinear(51.f / 255.f);  // inverted in linear light
    EXPECT_NEAR(shown.pixel(24, 24)[0], red, 0.01f);
    EXPECT_NEAR(shown.pixel(24, 24)[2], 1.f - srgbToLinear(153.f / 255.f), 0.01f);
    // An edit, then another render: the window shows the new result.
    filter->SetParameter("invert.gain", 0.5);
    viewer->Render();
    grab->Modified();
    grab->Update();
    EXPECT_NEAR(fromVtkImage(grab->GetOutput()).pixel(24, 24)[0], 0.5f * red, 0.01f);
}

}  // namespace

namespace {

TEST(VtkSceneNode, CompositesAVtkScalarBarOverAGratinImage) {
    ASSERT_TRUE(std::getenv("DISPLAY")) << "VTK's windows need X: run under xvfb-run -a";
    Pipeline p;
    p.setSize({240, 160});
    p.addType(VtkSceneNode::makeHandle());
    auto& scene = p.add<VtkSceneNode>("legend");
    vtkNew<vtkLookupTable> colours;
    colours->SetHueRange(0.667, 0.0);  // blue (low) to red (high)
    colours->SetRange(0, 3000);
    colours->Build();
    vtkNew<vtkScalarBarActor> bar;
    bar->SetLookupTable(colours);
    bar->SetTitle("metres");
    bar->SetNumberOfLabels(4);
    bar->SetPosition(0.78, 0.08);
    bar->SetWidth(0.2);
    bar->SetHeight(0.84);
    scene.renderer()->AddActor2D(bar);

    Image grey(240, 160);
    for (std::size_t i = 0; i < grey.pixels.size(); ++i) grey.pixels[i] = i % 4 == 3 ? 1.f : 0.2f;
    p.addImage("map", grey);
    auto& over = p.add<GenericImageNode>("over");
    over.setPortNames({"scene", "under"}, {"composited"});
    over.setSource(gl::ShaderStage::Fragment,
                   "void main() {\n"
                   "    vec4 s = texture(scene, texcoord);  // premultiplied\n"
                   "    composited = s + (1.0 - s.a) * texture(under, texcoord);\n"
                   "}\n");
    p.connect("legend", "over.scene");
    p.connect("map", "over.under");
    const Image out = p.render("over");
    writePng((fs::temp_directory_path() / "gratin-scene-node.png").string(), out);

    EXPECT_NEAR(out.pixel(20, 80)[0], 0.2f, 1e-6f) << "transparent where VTK drew nothing";
    // The bar's colours: red (high values) above blue (low values), in the right fifth.
    int reddest = -1, bluest = -1;
    float red = 0.f, blue = 0.f;
    for (int y = 0; y < 160; ++y)
        for (int x = 180; x < 240; ++x) {
            const float* c = out.pixel(x, y);
            if (c[0] - c[2] > red) red = c[0] - c[2], reddest = y;
            if (c[2] - c[0] > blue) blue = c[2] - c[0], bluest = y;
        }
    EXPECT_GT(red, 0.5f);
    EXPECT_GT(blue, 0.5f);
    EXPECT_LT(reddest, bluest) << "the top row is the image's first";
    EXPECT_EQ(p.evaluate().executed, 0);
    scene.sceneChanged();
    EXPECT_EQ(p.evaluate().executed, 2) << "the scene and what it feeds";
}

}  // namespace

namespace {

TEST(VtkCameraLink, CamerasConvertBothWays) {
    Camera c;
    c.target = {1.f, -2.f, 0.5f};
    c.distance = 7.f;
    c.yaw = 2.3f;
    c.pitch = -0.4f;
    c.fovY = 35.f;
    vtkNew<vtkCamera> vtk;
    toVtkCamera(c, vtk);
    const Camera back = fromVtkCamera(vtk);
    EXPECT_NEAR(back.distance, c.distance, 1e-4f);
    EXPECT_NEAR(back.yaw, c.yaw, 1e-5f);
    EXPECT_NEAR(back.pitch, c.pitch, 1e-5f);
    EXPECT_NEAR(back.fovY, c.fovY, 1e-5f);
    EXPECT_NEAR(glm::length(back.eye() - c.eye()), 0.f, 1e-4f);
}

/** Counts the applies of a graph's nodes, by name. */
struct ApplyCounter final : ApplyObserver {
    std::map<std::string, int> runs;
    void beforeApply(const Node& node) override { ++runs[node.name()]; }
    void afterApply(const Node&) override {}
};

TEST(VtkCameraLink, TurningTheVtkCameraReRunsWhatTheGratinCameraReaches) {
    vtkNew<vtkGratinImageFilter> filter;
    Pipeline& p = filter->GetPipeline();
    p.setSize({32, 32});
    MeshData mesh;
    mesh.positions = {{1, 1, 1}, {-1, -1, 1}, {-1, 1, -1}, {1, -1, -1}};
    mesh.indices = {0, 1, 2, 0, 3, 1, 0, 2, 3, 1, 3, 2};
    p.addMesh("mesh", mesh);
    p.addImage("unrelated", ramp(4, 4));
    buildInvert(p, "mesh");
    filter->SetOutputNode("invert");
    filter->SetOutputScalarTypeToFloat();
    filter->Update();
    const Image before = fromVtkImage(filter->GetOutput());

    vtkNew<vtkCamera> camera;
    VtkCameraLink link(camera, filter, "mesh");
    link.pullFromGratin();
    // The VTK camera starts where the node framed its mesh.
    const Camera framed = p.node<GenericMeshNode>("mesh").camera();
    EXPECT_NEAR(glm::length(fromVtkCamera(camera).eye() - framed.eye()), 0.f, 1e-4f);
    EXPECT_NEAR(fromVtkCamera(camera).yaw, framed.yaw, 1e-6f);
    ApplyCounter counter;
    p.graph().setApplyObserver(&counter);
    camera->Azimuth(40.0);  // what the trackball does on a drag
    filter->Update();
    p.graph().setApplyObserver(nullptr);
    EXPECT_EQ(counter.runs, (std::map<std::string, int>{{"invert", 1}, {"mesh", 1}}));
    const Image after = fromVtkImage(filter->GetOutput());
    EXPECT_NE(after.pixels, before.pixels) << "the mesh turned";
    EXPECT_NEAR(p.node<GenericMeshNode>("mesh").camera().yaw, fromVtkCamera(camera).yaw, 1e-6f);
}

}  // namespace
