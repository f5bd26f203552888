"""The speed graph: each step's length (chord between whole frames) as a bar, the mean as a line,
drawn into an image of the blend file ("pace speed: OBJECT") that the panel shows."""

import bpy
import numpy

WIDTH, HEIGHT = 256, 96  # pixels
BACKGROUND = (0.12, 0.12, 0.12, 1.0)
BAR = (0.35, 0.7, 1.0, 1.0)
MEAN = (1.0, 0.6, 0.2, 1.0)


def image_name(obj):
    return "pace speed: " + obj.name


def draw(obj, measured):
    """Draws the steps of pace.measure_positions' dict into the object's graph image; returns it."""
    steps = numpy.asarray(measured["step"], dtype=float)[:-1]  # the last frame has no step after it
    pixels = numpy.empty((HEIGHT, WIDTH, 4), dtype=numpy.float32)
    pixels[:] = BACKGROUND
    top = steps.max() if steps.size and steps.max() > 0 else 1.0
    if steps.size:
        columns = numpy.minimum((numpy.arange(WIDTH) * steps.size) // WIDTH, steps.size - 1)
        heights = numpy.round(steps[columns] / top * (HEIGHT - 4)).astype(int)
        rows = numpy.arange(HEIGHT)[:, None]  # row 0 at the bottom, as Blender stores pixels
        pixels[(rows < heights[None, :]) & (rows >= 0)] = BAR
        mean_row = int(round(float(measured["summary"]["mean_step"]) / top * (HEIGHT - 4)))
        pixels[min(max(mean_row, 0), HEIGHT - 1), :] = MEAN
    image = bpy.data.images.get(image_name(obj))
    if image is None or tuple(image.size) != (WIDTH, HEIGHT):
        if image is not None:
            bpy.data.images.remove(image)
        image = bpy.data.images.new(image_name(obj), WIDTH, HEIGHT, alpha=True)
    image.pixels.foreach_set(pixels.ravel())
    image.update()
    return image
