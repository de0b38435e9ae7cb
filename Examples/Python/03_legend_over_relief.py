#!/usr/bin/env python3
"""The relief map (Examples/pipelines/relief-map.gratin) with a legend drawn by VTK's Python: a
scalar bar whose colours are the map's own tint ramp over the DEM's range, rendered offscreen by
VTK, handed to Gratin as an image and composited over the map. The mirror of
Examples/Cxx/03-SceneNodeWithScalarBar (same picture).

    python3 03_legend_over_relief.py RELIEF-MAP.gratin OUTPUT.png     (needs X: xvfb-run -a)
"""
import sys

import numpy as np
import vtk
from vtk.util import numpy_support

import gratin


def srgb(linear):
    return 12.92 * linear if linear <= 0.0031308 else 1.055 * linear ** (1 / 2.4) - 0.055


def srgb_to_linear(encoded):
    return np.where(encoded <= 0.04045, encoded / 12.92, ((encoded + 0.055) / 1.055) ** 2.4)


def draw_legend(ramp_points, title, width, height):
    """A VTK scalar bar on a transparent background: H x W x 4, linear, premultiplied."""
    ramp = vtk.vtkColorTransferFunction()
    for value, colour in ramp_points:
        ramp.AddRGBPoint(value, *colour)
    legend = vtk.vtkScalarBarActor()
    legend.SetLookupTable(ramp)
    legend.SetTitle(title)
    legend.SetNumberOfLabels(5)
    legend.SetLabelFormat("%.0f")
    legend.GetTitleTextProperty().ItalicOff()
    legend.GetLabelTextProperty().ItalicOff()
    legend.SetPosition(0.74, 0.05)
    legend.SetWidth(0.24)
    legend.SetHeight(0.4)
    renderer = vtk.vtkRenderer()
    renderer.SetBackground(0, 0, 0)
    renderer.SetBackgroundAlpha(0.0)
    renderer.AddActor2D(legend)
    window = vtk.vtkRenderWindow()
    window.SetOffScreenRendering(1)
    window.SetAlphaBitPlanes(1)
    window.SetMultiSamples(0)
    window.AddRenderer(renderer)
    window.SetSize(width, height)
    window.Render()
    pixels = vtk.vtkFloatArray()
    window.GetRGBAPixelData(0, 0, width - 1, height - 1, 0, pixels)
    rgba = numpy_support.vtk_to_numpy(pixels).reshape(height, width, 4)[::-1]  # top row first
    alpha = rgba[..., 3:4]
    colour = np.where(alpha > 0, srgb_to_linear(rgba[..., :3] / np.maximum(alpha, 1e-12)) * alpha, 0)
    return np.ascontiguousarray(np.concatenate([colour, alpha], axis=2), dtype=np.float32)


def main(relief_map, output):
    pipeline = gratin.Pipeline(relief_map)
    pipeline.evaluate()  # reads the DEM: its range and the map's size are known now
    dem = pipeline.node("dem").metadata()
    width, height = pipeline.node("relief").output_size

    # The tint node's five stops (linear) as VTK colours (display values: sRGB).
    stops = pipeline.node("tint").parameters
    points = [(dem["min"] + (dem["max"] - dem["min"]) * i / 4.0,
               [srgb(c) for c in stops[f"stop{i}"][:3]]) for i in range(5)]
    pipeline.add_image("legend", draw_legend(points, f"elevation ({dem['unit']})", width, height))

    over = pipeline.add("gratin.generic.image", "over")
    over.set_ports(["scene", "map"], ["composited"])
    over.set_source("fragment", """
void main() {
    vec4 s = texture(scene, texcoord);
    composited = s + (1.0 - s.a) * texture(map, texcoord);
}
""")
    pipeline.connect("legend", "over.scene")
    pipeline.connect("relief", "over.map")
    gratin.write_image(output, pipeline.render("over"))


if __name__ == "__main__":
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    try:
        main(sys.argv[1], sys.argv[2])
    except gratin.Error as error:
        sys.exit(f"03_legend_over_relief: {error}")
