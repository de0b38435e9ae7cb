#!/usr/bin/env python3
"""A mesh shaded by Gratin (g-buffer + Lambert) in a VTK window: VTK's trackball turns the Gratin
camera (each drag re-runs the two passes the camera reaches), and VTK's axes are drawn over the
render at the same camera. The mirror of Examples/Cxx/04-InteractiveCamera (same picture).

    python3 04_interactive_camera.py MESH                      (drag to turn; needs X)
    python3 04_interactive_camera.py MESH WINDOW.png TURNS     (no interaction: a picture)
"""
import math
import sys

import numpy as np
import vtk
from vtk.util import numpy_support

import gratin

SIZE = 320
LAMBERT = """
void main() {
    vec4 g = texture(normal, texcoord);
    float d = max(dot(normalize(g.xyz * 2.0 - 1.0), normalize(vec3(-0.4, 0.5, 0.8))), 0.0);
    shaded = g.a > 0.5 ? vec4(vec3(0.1) + vec3(0.85, 0.8, 0.7) * d, 1.0) : vec4(0.2, 0.22, 0.25, 1.0);
}
"""


def to_vtk_camera(camera, vtk_camera):
    """Gratin's z-up trackball camera as a VTK camera."""
    t, d, yaw, pitch = camera["target"], camera["distance"], camera["yaw"], camera["pitch"]
    eye = (t[0] + d * math.cos(pitch) * math.cos(yaw), t[1] + d * math.cos(pitch) * math.sin(yaw),
           t[2] + d * math.sin(pitch))
    vtk_camera.SetFocalPoint(*t)
    vtk_camera.SetPosition(*eye)
    vtk_camera.SetViewUp(0, 0, 1)
    vtk_camera.SetViewAngle(camera["fov"])


def from_vtk_camera(vtk_camera):
    """A VTK camera as Gratin's (its roll dropped: Gratin keeps z up)."""
    p, f = np.array(vtk_camera.GetPosition()), np.array(vtk_camera.GetFocalPoint())
    offset = p - f
    distance = max(float(np.linalg.norm(offset)), 1e-4)
    d = offset / distance
    return {"target": tuple(f), "distance": distance, "yaw": math.atan2(d[1], d[0]),
            "pitch": math.asin(max(-1.0, min(1.0, d[2]))), "fov": vtk_camera.GetViewAngle()}


def same_view(a, b):
    """The same view within float rounding (Gratin's camera is float, VTK's double)."""
    keys = ("distance", "yaw", "pitch", "fov")
    return all(math.isclose(a[k], b[k], rel_tol=1e-5, abs_tol=1e-6) for k in keys) and np.allclose(
        a["target"], b["target"], atol=1e-5 * a["distance"])


def to_vtk_image(array, image):
    """H x W x 4 linear float (top row first) into an 8-bit sRGB vtkImageData."""
    c = np.clip(array, 0.0, 1.0)
    srgb = np.where(c[..., :3] <= 0.0031308, 12.92 * c[..., :3], 1.055 * c[..., :3] ** (1 / 2.4) - 0.055)
    rgba = np.floor(np.concatenate([srgb, c[..., 3:4]], axis=2) * 255.0 + 0.5).astype(np.uint8)
    image.SetDimensions(array.shape[1], array.shape[0], 1)
    flat = np.ascontiguousarray(rgba[::-1]).reshape(-1, 4)
    image.GetPointData().SetScalars(numpy_support.numpy_to_vtk(flat, deep=True))
    image.Modified()


def main(mesh_file, output=None, turns=0):
    pipeline = gratin.Pipeline()
    pipeline.size = (SIZE, SIZE)
    mesh = pipeline.add("gratin.generic.object", "gbuffer")
    mesh.set_setting("mesh", mesh_file)
    mesh.set_ports([], ["normal"])
    lambert = pipeline.add("gratin.generic.image", "lambert")
    lambert.set_ports(["normal"], ["shaded"])
    lambert.set_source("fragment", LAMBERT)
    pipeline.connect("gbuffer.normal", "lambert.normal")

    # Layer 0: the Gratin render, filling the window. Layer 1: VTK's props and the trackball.
    picture = vtk.vtkImageData()
    to_vtk_image(pipeline.render("lambert"), picture)  # frames the mesh
    image = vtk.vtkImageActor()
    image.GetMapper().SetInputData(picture)
    background = vtk.vtkRenderer()
    background.AddActor(image)
    background.InteractiveOff()
    background.ResetCamera()
    background.GetActiveCamera().ParallelProjectionOn()
    background.GetActiveCamera().SetParallelScale(0.5 * SIZE)
    scene = vtk.vtkRenderer()
    scene.SetLayer(1)
    axes = vtk.vtkAxesActor()
    axes.SetTotalLength(100, 100, 100)
    scene.AddActor(axes)
    window = vtk.vtkRenderWindow()
    window.SetNumberOfLayers(2)
    window.AddRenderer(background)
    window.AddRenderer(scene)
    window.SetSize(SIZE, SIZE)
    window.SetWindowName("Gratin in VTK: drag to turn")

    camera = scene.GetActiveCamera()
    to_vtk_camera(mesh.camera, camera)
    scene.ResetCameraClippingRange()

    def follow(vtk_camera, _event):
        now = from_vtk_camera(vtk_camera)
        if same_view(now, mesh.camera):
            return  # a new clipping range, say: nothing to render again
        mesh.camera = now
        to_vtk_image(pipeline.render("lambert"), picture)  # re-runs what the camera reaches

    camera.AddObserver("ModifiedEvent", follow)

    if output is None:
        interactor = vtk.vtkRenderWindowInteractor()
        interactor.SetInteractorStyle(vtk.vtkInteractorStyleTrackballCamera())
        interactor.SetRenderWindow(window)
        window.Render()
        interactor.Start()
        return
    window.SetOffScreenRendering(1)
    for _ in range(turns):  # what a drag does, a few times
        camera.Azimuth(25.0)
        scene.ResetCameraClippingRange()
        window.Render()
    grab = vtk.vtkWindowToImageFilter()
    grab.SetInput(window)
    writer = vtk.vtkPNGWriter()
    writer.SetFileName(output)
    writer.SetInputConnection(grab.GetOutputPort())
    writer.Write()


if __name__ == "__main__":
    if len(sys.argv) not in (2, 4):
        sys.exit(__doc__)
    try:
        main(sys.argv[1], *(sys.argv[2:3] + [int(a) for a in sys.argv[3:4]]))
    except gratin.Error as error:
        sys.exit(f"04_interactive_camera: {error}")
