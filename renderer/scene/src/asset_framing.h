#pragma once
// A camera for an asset that has none: it frames everything the asset draws over its frame range
// (internal to pace_scene).

#include "pace/scene/scene.h"

namespace pace::scene {

// A perspective camera with a 40° vertical field of view on the centre of the world bounds of
// every asset mesh, sampled over frames frame_start..frame_end (deformed meshes as deformed), from
// the front (+Z), a little above and to the right, far enough that the bounding sphere fits an
// image of width/height `aspect`. A scene that draws nothing gets the default camera.
SceneCamera framing_camera(const Scene& scene, double aspect);

}  // namespace pace::scene
