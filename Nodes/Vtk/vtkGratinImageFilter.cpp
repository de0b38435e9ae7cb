#include "gratin/vtk/vtkGratinImageFilter.h"

#include <vtkImageData.h>
#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkObjectFactory.h>
#include <vtkStreamingDemandDrivenPipeline.h>

#include "gratin/Pipeline.h"
#include "gratin/engine/core/Text.h"
#include "gratin/nodes/ImageInputNode.h"

vtkStandardNewMacro(vtkGratinImageFilter);

namespace {

/** The size of an input's whole extent, in points. */
gratin::Size wholeSize(vtkInformation* input) {
    int extent[6];
    input->Get(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), extent);
    return {extent[1] - extent[0] + 1, extent[3] - extent[2] + 1};
}

/** Requests run inside VTK's renders: each Gratin call puts VTK's GLX context aside, makes
 *  Gratin's EGL context current, and gives VTK's back at the end. */
gratin::PipelineOptions pipelineOptions() {
    gratin::PipelineOptions options;
    options.restoreCallersContext = true;
    return options;
}

}  // namespace

vtkGratinImageFilter::vtkGratinImageFilter() {
    SetNumberOfInputPorts(0);
    SetNumberOfOutputPorts(1);
}

vtkGratinImageFilter::~vtkGratinImageFilter() = default;

void vtkGratinImageFilter::PrintSelf(ostream& os, vtkIndent indent) {
    Superclass::PrintSelf(os, indent);
    os << indent << "FileName: " << m_fileName << "\n"
       << indent << "OutputNode: " << m_outputNode << "\n"
       << indent << "OutputPort: " << m_outputPort << "\n"
       << indent << "InputNodes: " << gratin::join(m_inputNodes) << "\n";
}

gratin::Pipeline& vtkGratinImageFilter::GetPipeline() {
    if (!m_pipeline) m_pipeline = std::make_unique<gratin::Pipeline>(pipelineOptions());
    return *m_pipeline;
}

void vtkGratinImageFilter::SetFileName(const char* file) {
    const std::string name = file ? file : "";
    if (name == m_fileName && m_pipeline) return;
    m_fileName = name;
    m_inputNodes.clear();
    try {
        m_pipeline = std::make_unique<gratin::Pipeline>(name, pipelineOptions());
        for (gratin::NodeId id : m_pipeline->graph().nodeIds()) {
            const gratin::Node& node = m_pipeline->graph().node(id);
            if (node.typeInfo().id == gratin::nodes::ImageInputNode::kTypeId)
                m_inputNodes.push_back(node.name());
        }
    } catch (const std::exception& e) {
        // Nothing half-loaded stays: the next SetFileName, even of the same file, loads again.
        m_pipeline.reset();
        m_fileName.clear();
        vtkErrorMacro(<< e.what());
    }
    m_passedVersions.assign(m_inputNodes.size(), 0);
    SetNumberOfInputPorts(int(m_inputNodes.size()));
    Modified();
}

int vtkGratinImageFilter::AddInputImage(const char* node) {
    m_inputNodes.push_back(
        GetPipeline().add<gratin::nodes::ImageInputNode>(node ? node : "").name());
    m_passedVersions.push_back(0);
    SetNumberOfInputPorts(int(m_inputNodes.size()));
    Modified();
    return int(m_inputNodes.size()) - 1;
}

std::string vtkGratinImageFilter::GetInputNodeName(int port) const {
    return port >= 0 && port < int(m_inputNodes.size()) ? m_inputNodes[std::size_t(port)] : "";
}

void vtkGratinImageFilter::SetOutputNode(const char* node) {
    m_outputNode = node ? node : "";
    Modified();
}

void vtkGratinImageFilter::SetOutputPort(const char* port) {
    m_outputPort = port ? port : "";
    Modified();
}

void vtkGratinImageFilter::SetParameter(const char* target, const char* value) {
    try {
        GetPipeline().set(target ? target : "", value ? value : "");
        Modified();
    } catch (const std::exception& e) {
        vtkErrorMacro(<< e.what());
    }
}

void vtkGratinImageFilter::SetParameter(const char* target, double value) {
    SetParameter(target, gratin::formatDouble(value).c_str());
}

void vtkGratinImageFilter::SetOutputScalarTypeToFloat() {
    m_encoding = gratin::VtkPixelEncoding::Float;
    Modified();
}

void vtkGratinImageFilter::SetOutputScalarTypeToUnsignedChar() {
    m_encoding = gratin::VtkPixelEncoding::Srgb8;
    Modified();
}

int vtkGratinImageFilter::FillInputPortInformation(int, vtkInformation* info) {
    info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkImageData");
    return 1;
}

std::string vtkGratinImageFilter::outputNode() const {
    if (!m_outputNode.empty()) return m_outputNode;
    const gratin::Graph& graph = m_pipeline->graph();
    return graph.node(graph.onlySink("choose one with SetOutputNode")).name();
}

void vtkGratinImageFilter::passInputs(vtkInformationVector** inputs) {
    for (std::size_t port = 0; port < m_inputNodes.size(); ++port) {
        vtkImageData* image = vtkImageData::GetData(inputs[port]);
        if (!image) throw gratin::Error("input port " + std::to_string(port) + " has no image");
        if (image->GetMTime() == m_passedVersions[port]) continue;
        try {
            m_pipeline->node<gratin::nodes::ImageInputNode>(m_inputNodes[port])
                .setImage(gratin::fromVtkImage(image));
        } catch (const gratin::Error& e) {
            throw gratin::Error("input port " + std::to_string(port) + ": " + e.message(),
                                gratin::ErrorContext{.node = m_inputNodes[port]});
        }
        m_passedVersions[port] = image->GetMTime();
    }
}

int vtkGratinImageFilter::RequestInformation(vtkInformation*, vtkInformationVector** inputs,
                                             vtkInformationVector* output) {
    try {
        gratin::Pipeline& pipeline = GetPipeline();
        // The output's size follows the inputs' (Gratin's size rule): an input whose size
        // changed gets a blank image of the new size, replaced by its data in RequestData.
        for (std::size_t port = 0; port < m_inputNodes.size(); ++port) {
            const gratin::Size size = wholeSize(inputs[port]->GetInformationObject(0));
            auto& node = pipeline.node<gratin::nodes::ImageInputNode>(m_inputNodes[port]);
            if (size.width > 0 && size.height > 0 &&
                gratin::Size{node.image().width, node.image().height} != size) {
                node.setImage(gratin::Image(size.width, size.height));
                m_passedVersions[port] = 0;
            }
        }
        pipeline.evaluate();
        const gratin::Size size = pipeline.node(outputNode()).outputSize();
        vtkInformation* info = output->GetInformationObject(0);
        const int whole[6] = {0, size.width - 1, 0, size.height - 1, 0, 0};
        info->Set(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), whole, 6);
        // Over the ground (or the slice) of the first input: its origin, and its spacing
        // stretched to the output's number of points.
        double origin[3] = {0, 0, 0}, spacing[3] = {1, 1, 1};
        if (!m_inputNodes.empty()) {
            vtkInformation* in = inputs[0]->GetInformationObject(0);
            if (in->Has(vtkDataObject::ORIGIN())) in->Get(vtkDataObject::ORIGIN(), origin);
            if (in->Has(vtkDataObject::SPACING())) in->Get(vtkDataObject::SPACING(), spacing);
            const gratin::Size inSize = wholeSize(in);
            const int inPoints[2] = {inSize.width, inSize.height};
            const int outPoints[2] = {size.width, size.height};
            for (int axis = 0; axis < 2; ++axis)
                if (outPoints[axis] > 1 && inPoints[axis] > 1)
                    spacing[axis] *= double(inPoints[axis] - 1) / double(outPoints[axis] - 1);
        }
        info->Set(vtkDataObject::ORIGIN(), origin, 3);
        info->Set(vtkDataObject::SPACING(), spacing, 3);
        const int type =
            m_encoding == gratin::VtkPixelEncoding::Float ? VTK_FLOAT : VTK_UNSIGNED_CHAR;
        vtkDataObject::SetPointDataActiveScalarInfo(info, type, 4);
        return 1;
    } catch (const std::exception& e) {
        vtkErrorMacro(<< e.what());
        return 0;
    }
}

int vtkGratinImageFilter::RequestUpdateExtent(vtkInformation*, vtkInformationVector** inputs,
                                              vtkInformationVector*) {
    // Gratin filters whole images (a blur reads its neighbours): ask every input for all of it.
    for (std::size_t port = 0; port < m_inputNodes.size(); ++port) {
        vtkInformation* info = inputs[port]->GetInformationObject(0);
        int extent[6];
        info->Get(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), extent);
        info->Set(vtkStreamingDemandDrivenPipeline::UPDATE_EXTENT(), extent, 6);
    }
    return 1;
}

int vtkGratinImageFilter::RequestData(vtkInformation*, vtkInformationVector** inputs,
                                      vtkInformationVector* output) {
    try {
        gratin::Pipeline& pipeline = GetPipeline();
        passInputs(inputs);
        const gratin::Image result = pipeline.render(outputNode(), m_outputPort);
        vtkImageData* image = vtkImageData::GetData(output);
        image->ShallowCopy(gratin::toVtkImage(result, m_encoding));
        vtkInformation* info = output->GetInformationObject(0);
        image->SetOrigin(info->Get(vtkDataObject::ORIGIN()));
        image->SetSpacing(info->Get(vtkDataObject::SPACING()));
        return 1;
    } catch (const std::exception& e) {
        vtkErrorMacro(<< e.what());
        return 0;
    }
}
