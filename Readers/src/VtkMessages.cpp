#include "VtkMessages.h"

#include <vtkNew.h>
#include <vtkOutputWindow.h>
#include <vtkSmartPointer.h>
#include <vtkStringOutputWindow.h>

namespace gratin::readers {

struct VtkMessages::Impl {
    vtkSmartPointer<vtkOutputWindow> previous;
    vtkNew<vtkStringOutputWindow> collector;
};

VtkMessages::VtkMessages() : m_impl(new Impl) {
    m_impl->previous = vtkOutputWindow::GetInstance();
    vtkOutputWindow::SetInstance(m_impl->collector);
}

VtkMessages::~VtkMessages() {
    vtkOutputWindow::SetInstance(m_impl->previous);
    delete m_impl;
}

std::string VtkMessages::text() const {
    std::string all = m_impl->collector->GetOutput();
    // VTK prefixes each message with file, line and object address: keep the message itself.
    const auto tail = all.find_last_of(':');
    while (!all.empty() && (all.back() == '\n' || all.back() == ' ')) all.pop_back();
    if (tail != std::string::npos && tail + 2 < all.size()) all = all.substr(tail + 2);
    return all;
}

}  // namespace gratin::readers
