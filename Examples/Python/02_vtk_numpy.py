#!/usr/bin/env python3
"""Gratin between VTK objects through numpy (vtk.util.numpy_support): a VTK reader's image is
sharpened by the node library's unsharp mask and written by a VTK writer; a VTK sphere source's
poly data is drawn by an object node. No file passes between them.

    python3 02_vtk_numpy.py IMAGE.png OUTPUT.png
"""
import sys

import numpy as np
import vtk
from vtk.util import numpy_support

import gratin


def image_to_numpy(image):
    """vtkImageData (2D) -> H x W x C, top row first (VTK's rows start at the bottom)."""
    width, height, _ = image.GetDimensions()
    scalars = image.GetPointData().GetScalars()
    array = numpy_support.vtk_to_numpy(scalars).reshape(height, width, -1)
    return np.ascontiguousarray(array[::-1])


def numpy_to_image(array):
    """H x W x 4 float32 (linear) -> vtkImageData of 8-bit sRGB, bottom row first."""
    srgb = np.where(array[..., :3] <= 0.0031308, 12.92 * array[..., :3],
                    1.055 * np.power(np.clip(array[..., :3], 0.0031308, None), 1 / 2.4) - 0.055)
    rgba = np.concatenate([srgb, array[..., 3:4]], axis=2)
    bytes_ = np.round(np.clip(rgba, 0, 1) * 255).astype(np.uint8)[::-1]
    image = vtk.vtkImageData()
    image.SetDimensions(array.shape[1], array.shape[0], 1)
    flat = np.ascontiguousarray(bytes_).reshape(-1, 4)
    image.GetPointData().SetScalars(numpy_support.numpy_to_vtk(flat, deep=True))
    return image


def polydata_to_arrays(poly):
    """Triangles of vtkPolyData -> (positions N x 3, triangles M x 3, normals N x 3)."""
    triangles = vtk.vtkTriangleFilter()
    triangles.SetInputData(poly)
    triangles.Update()
    mesh = triangles.GetOutput()
    positions = numpy_support.vtk_to_numpy(mesh.GetPoints().GetData()).astype(np.float32)
    cells = numpy_support.vtk_to_numpy(mesh.GetPolys().GetConnectivityArray())
    normals = numpy_support.vtk_to_numpy(mesh.GetPointData().GetNormals()).astype(np.float32)
    return positions, cells.reshape(-1, 3).astype(np.uint32), normals


def main(image_file, output):
    reader = vtk.vtkPNGReader()
    reader.SetFileName(image_file)
    reader.Update()

    pipeline = gratin.Pipeline()
    pipeline.add_image("photo", image_to_numpy(reader.GetOutput()))  # uint8: sRGB decoded
    pipeline.add("gratin.filter.sharpen", "sharpen")
    pipeline.connect("photo", "sharpen")
    pipeline.set("sharpen/unsharp.amount", 3)

    # A VTK source drawn by Gratin, its normals shown as colours (the default shaders).
    sphere = vtk.vtkSphereSource()
    sphere.SetThetaResolution(48)
    sphere.SetPhiResolution(24)
    sphere.Update()
    pipeline.add_mesh("ball", *polydata_to_arrays(sphere.GetOutput()))
    pipeline.size = (96, 96)

    # The sphere in the corner of the sharpened photo, composited in numpy.
    photo = pipeline.render("sharpen")
    ball = pipeline.render("ball")
    corner = photo[:96, :96]
    alpha = ball[..., 3:4]
    corner[...] = ball * alpha + corner * (1 - alpha)

    writer = vtk.vtkPNGWriter()
    writer.SetFileName(output)
    writer.SetInputData(numpy_to_image(photo))
    writer.Write()


if __name__ == "__main__":
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    try:
        main(sys.argv[1], sys.argv[2])
    except gratin.Error as error:
        sys.exit(f"02_vtk_numpy: {error}")
