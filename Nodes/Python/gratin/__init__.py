"""Gratin: GPU shading pipelines of your own GLSL, scripted from Python.

    import gratin
    p = gratin.Pipeline("relief-map.gratin")     # or gratin.Pipeline() and build it
    p.set("light.azimuth", 315)
    image = p.render("shade")                     # H x W x 4 float32, top row first

Documentation/python.md has the whole API and examples.
"""
from ._gratin import (  # noqa: F401
    Error,
    EvaluationError,
    Node,
    Pipeline,
    allow_writes_inside,
    compare,
    image_provenance,
    read_image,
    write_image,
)

__all__ = [
    "Error",
    "EvaluationError",
    "Node",
    "Pipeline",
    "allow_writes_inside",
    "compare",
    "image_provenance",
    "read_image",
    "write_image",
]
