#pragma once

#include <vtkImageAlgorithm.h>

#include <memory>
#include <string>
#include <vector>

#include "gratin/vtk/ImageConversion.h"

namespace gratin {
class Pipeline;
}

/**
 * @brief A Gratin pipeline as a VTK image filter: its image input nodes (gratin.image.input)
 *        are the filter's input ports, in the order they were added, and one node's output is
 *        its output. The usual VTK semantics hold: SetInputConnection() on the ports, setters
 *        that call Modified(), Update() that re-runs only what changed (Gratin's own dirty
 *        tracking inside: a parameter edit re-runs what the parameter reaches, and an input is
 *        uploaded again only when its VTK MTime changed). The output's size is the one Gratin
 *        gives the output node: on the first update and when an input's size changes, it is
 *        found by one evaluation on blank images of the new sizes. The output keeps the first
 *        input's origin, and its spacing stretched to the output's size.
 *
 *     vtkNew<vtkPNGReader> reader;                     // any 2D image source
 *     vtkNew<vtkGratinImageFilter> shading;
 *     shading->SetFileName("sharpen.gratin");           // or build GetPipeline() in code
 *     shading->SetInputConnection(0, reader->GetOutputPort());
 *     shading->SetParameter("sharpen/unsharp.amount", "2");
 *     viewer->SetInputConnection(shading->GetOutputPort());   // vtkImageViewer2
 *
 * Gratin renders in its own headless EGL context. The filter makes it current for each request
 * and restores the GLX context VTK had current (a render window updating its input), so VTK
 * windows and Gratin share a thread without any call from the user. Errors (a file that does
 * not load, a shader that does not compile) are VTK errors (vtkErrorMacro) naming what and
 * where, and the request fails.
 *
 * Output: 4 components (RGBA), unsigned char sRGB by default, as VTK image readers give, or
 * float (the linear values, HDR kept) with SetOutputScalarTypeToFloat().
 */
class vtkGratinImageFilter : public vtkImageAlgorithm {
public:
    static vtkGratinImageFilter* New();
    vtkTypeMacro(vtkGratinImageFilter, vtkImageAlgorithm)
    void PrintSelf(ostream& os, vtkIndent indent) override;

    /** @brief Loads a .gratin file: its image input nodes become the input ports; the output is
     *         its only final node unless SetOutputNode() names one. */
    void SetFileName(const char* file);
    const char* GetFileName() const { return m_fileName.c_str(); }

    /** @brief The Gratin pipeline, to build or edit in code (call Modified() after editing it
     *         directly; SetParameter() does). Made, empty, at the first call. */
    gratin::Pipeline& GetPipeline();
    /** @brief Adds an image input node named @p node as a new input port; returns its index. */
    int AddInputImage(const char* node);
    /** @brief The image input node of port @p port. */
    std::string GetInputNodeName(int port) const;

    /** @brief The node whose output is the filter's output (default: the only final node). */
    void SetOutputNode(const char* node);
    /** @brief Its output port by name (default: its first output). */
    void SetOutputPort(const char* port);

    /** @brief Sets a parameter "node.param" or a setting "node:setting" from text, as
     *         `gratin render --set` does, and calls Modified(). */
    void SetParameter(const char* target, const char* value);
    void SetParameter(const char* target, double value);

    void SetOutputScalarTypeToFloat();
    void SetOutputScalarTypeToUnsignedChar();

protected:
    vtkGratinImageFilter();
    ~vtkGratinImageFilter() override;

    int FillInputPortInformation(int port, vtkInformation* info) override;
    int RequestInformation(vtkInformation* request, vtkInformationVector** inputs,
                           vtkInformationVector* output) override;
    int RequestUpdateExtent(vtkInformation* request, vtkInformationVector** inputs,
                            vtkInformationVector* output) override;
    int RequestData(vtkInformation* request, vtkInformationVector** inputs,
                    vtkInformationVector* output) override;

private:
    vtkGratinImageFilter(const vtkGratinImageFilter&) = delete;
    void operator=(const vtkGratinImageFilter&) = delete;

    /** The output node's name: the one set, else the pipeline's only final node. */
    std::string outputNode() const;
    /** Gives each input node the image of its port when that image changed (by VTK MTime). */
    void passInputs(vtkInformationVector** inputs);

    std::unique_ptr<gratin::Pipeline> m_pipeline;
    std::string m_fileName;
    std::string m_outputNode;
    std::string m_outputPort;
    gratin::VtkPixelEncoding m_encoding = gratin::VtkPixelEncoding::Srgb8;
    std::vector<std::string> m_inputNodes;       ///< per input port
    std::vector<vtkMTimeType> m_passedVersions;  ///< per input port: the MTime last given
};
