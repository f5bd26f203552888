"""The active object's world speed over the scene's frame range, measured by pace (pace_measure,
as `pace speed` measures world positions: chords between whole frames, cv = population standard
deviation of the steps over their mean), and the figures stored on the object."""

from . import pace_module, world_samples


def frames_per_second(scene):
    return scene.render.fps / scene.render.fps_base


def measure(scene, context, obj):
    """pace.measure_positions' dict for obj's world origin at every whole frame of the scene's range."""
    first, last = world_samples.frame_range(scene)
    frames = list(range(first, last + 1))
    positions = world_samples.world_positions(scene, context, [obj], frames)[obj.name]
    return pace_module.pace().measure_positions(frames, positions, fps=frames_per_second(scene))


def store(obj, measured):
    """The figures the panel shows, as custom properties (scene units, per frame; cv a ratio)."""
    summary = measured["summary"]
    obj["pace_length"] = float(measured["length"])
    obj["pace_mean_step"] = float(summary["mean_step"])
    obj["pace_cv"] = float(summary["cv"])
    obj["pace_worst_step"] = float(summary["max_deviation"])  # |step - mean| / mean at the worst step
    obj["pace_worst_frames"] = [int(frame) for frame in summary["max_deviation_frames"]]
