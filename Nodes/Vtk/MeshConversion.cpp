#include "gratin/vtk/MeshConversion.h"

#include "gratin/readers/MeshReader.h"

namespace gratin {

MeshData meshFromVtkPolyData(vtkPolyData* poly) {
    MeshData mesh = readers::meshFromPolyData(poly);
    computeTangents(mesh);
    return mesh;
}

}  // namespace gratin
