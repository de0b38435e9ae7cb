# Gratin::Readers — files to engine data through VTK's readers (no GL here): images (JPEG through
# libjpeg, TIFF) and triangle meshes (OBJ, PLY, STL, VTP, legacy VTK, glTF); terrain rasters in and
# GeoTIFF out through GDAL; volumes (VTI, MetaImage, NRRD, legacy VTK, SLC, NIfTI, DICOM).
list(TRANSFORM GRATIN_VTK_MODULES PREPEND VTK:: OUTPUT_VARIABLE gratin_vtk_targets)

add_library(GratinReaders SHARED
    src/GdalSupport.cpp
    src/GeoTiffWriter.cpp
    src/GltfCheck.cpp
    src/LegacyVtkCheck.cpp
    src/ImageReader.cpp
    src/JpegFile.cpp
    src/MeshCurvature.cpp
    src/MeshDecimation.cpp
    src/MeshSmoothing.cpp
    src/MeshSubdivision.cpp
    src/MeshReader.cpp
    src/ObjCheck.cpp
    src/OpenMeshBridge.cpp
    src/PlyReader.cpp
    src/SlcCheck.cpp
    src/ReadCount.cpp
    src/TerrainReader.cpp
    src/VolumeHeaderCheck.cpp
    src/VtkXmlCheck.cpp
    src/VolumeReader.cpp
    src/VtkMessages.cpp
)
add_library(Gratin::Readers ALIAS GratinReaders)
set_target_properties(GratinReaders PROPERTIES OUTPUT_NAME gratin-readers EXPORT_NAME Readers)
target_include_directories(GratinReaders
    PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:include>
    PRIVATE src)
target_link_libraries(GratinReaders PUBLIC Gratin::Engine PRIVATE ${gratin_vtk_targets} GDAL::GDAL ZLIB::ZLIB JPEG::JPEG OpenMeshCore OpenMeshTools)
vtk_module_autoinit(TARGETS GratinReaders MODULES ${gratin_vtk_targets})

install(TARGETS GratinReaders EXPORT GratinTargets
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
