#include "pace/scene/scene_loader.h"

#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include <fmt/core.h>

#include "channel_reader.h"
#include "json_reader.h"
#include "motion_reader.h"
#include "pace/gltf/gltf_loader.h"
#include "pace/scene/scene_error.h"
#include "pace/scene/scene_evaluator.h"
#include "pace/scene/scene_limits.h"
#include "pace/world/camera.h"
#include "pace/world/render_limits.h"

namespace pace::scene {
namespace fs = std::filesystem;
namespace {

using scene_limits::max_frame_number;
using scene_limits::max_hierarchy_depth;
using scene_limits::max_scene_bytes;

void read_frames(JsonObject& root, Scene& scene) {
  if (const auto fps = root.optional("fps")) scene.fps = fps->number_in(scene_limits::min_fps, scene_limits::max_fps);
  if (const auto frames = root.optional("frames")) {
    JsonObject range(*frames);
    scene.frame_start = range.required("start").integer_in(-max_frame_number, max_frame_number);
    const JsonValue end = range.required("end");
    scene.frame_end = end.integer_in(-max_frame_number, max_frame_number);
    if (scene.frame_end < scene.frame_start) {
      end.fail(fmt::format("expected an end frame ≥ the start frame {}, got {}", scene.frame_start, scene.frame_end));
    }
    range.finish();
  }
}

void read_image(JsonObject& root, Scene& scene) {
  if (const auto image = root.optional("image")) {
    JsonObject settings(*image);
    if (const auto w = settings.optional("width")) scene.image.width = w->integer_in(1, world::max_image_side);
    if (const auto h = settings.optional("height")) scene.image.height = h->integer_in(1, world::max_image_side);
    if (const auto s = settings.optional("samples")) scene.image.samples = s->integer_in(1, world::max_samples);
    settings.finish();
  }
  if (const auto shutter = root.optional("shutter")) scene.shutter = shutter->number_in(0, world::max_shutter);
  if (const auto background = root.optional("background")) scene.background = background->color();
}

void read_camera(JsonObject& root, Scene& scene, const MotionContext& context) {
  JsonObject camera(root.required("camera"));
  const std::string projection = camera.required("projection").choice({"perspective", "orthographic"});
  SceneCamera& result = scene.camera;
  result.position = read_point_motion(camera.required("position"), context);
  result.look_at = read_point_motion(camera.required("look_at"), context);
  if (const auto up = camera.optional("up")) {
    result.up = up->vec3();
    if (result.up == glm::dvec3(0.0)) up->fail("expected a non-zero up vector");
  }
  if (projection == "perspective") {
    result.projection = world::CameraPose::Projection::perspective;
    if (const auto fov = camera.optional("fov_y")) {
      result.fov_y_degrees = fov->number();
      if (!(result.fov_y_degrees > 0 && result.fov_y_degrees < scene_limits::max_fov_y_degrees)) {
        fov->fail(fmt::format("expected a field of view between 0 and {} degrees, got {}",
                              scene_limits::max_fov_y_degrees, result.fov_y_degrees));
      }
    }
  } else {
    result.projection = world::CameraPose::Projection::orthographic;
    result.view_height = camera.required("height").positive_number();
  }
  camera.finish();
}

world::Light read_light(const JsonValue& value) {
  JsonObject object(value);
  world::Light light;
  const std::string type = object.required("type").choice({"directional", "point", "ambient"});
  if (type == "directional") {
    light.type = world::Light::Type::directional;
    const JsonValue direction = object.required("direction");
    light.direction = direction.vec3();
    if (light.direction == glm::dvec3(0.0)) direction.fail("expected a non-zero direction");
  } else if (type == "point") {
    light.type = world::Light::Type::point;
    light.position = object.required("position").vec3();
  } else {
    light.type = world::Light::Type::ambient;
  }
  if (const auto color = object.optional("color")) light.color = color->color();
  if (const auto intensity = object.optional("intensity"))
    light.intensity = intensity->number_in(0, scene_limits::max_number_magnitude);
  object.finish();
  return light;
}

void read_lights(JsonObject& root, Scene& scene) {
  const auto lights = root.optional("lights");
  if (!lights) {
    scene.lights.push_back(world::Light{});  // an ambient white light: flat colours
    return;
  }
  for (const JsonValue& light : lights->elements()) scene.lights.push_back(read_light(light));
}

void read_timings(JsonObject& root, Scene& scene, TimingNames& names) {
  const auto timings = root.optional("timings");
  if (!timings) return;
  if (!timings->is_object()) timings->fail("expected an object of named timing curves {\"name\": {\"knots\": ...}}");
  for (const auto& [name, unused] : timings->json().items()) {
    const JsonValue curve(timings->document(), timings->json()[name],
                          timings->pointer() + "/" + escape_pointer_token(name));
    scene.timings.set(name, anim::ParameterTiming(read_curve(curve)));
    names[name] = true;
  }
}

ShapeSpec read_shape(JsonObject& object, const fs::path& scene_directory) {
  ShapeSpec shape;
  const std::string kind = object.required("shape").choice({"sphere", "box", "plane", "cylinder", "mesh", "gltf"});
  if (kind == "sphere") {
    shape.kind = ShapeSpec::Kind::sphere;
    if (const auto r = object.optional("radius")) shape.radius = r->positive_number();
  } else if (kind == "box") {
    shape.kind = ShapeSpec::Kind::box;
    if (const auto size = object.optional("size")) {
      shape.box_size = size->vec3();
      for (int i = 0; i < 3; ++i) {
        if (!(shape.box_size[i] > 0)) size->element(static_cast<std::size_t>(i)).fail("expected a positive size");
      }
    }
  } else if (kind == "plane") {
    shape.kind = ShapeSpec::Kind::plane;
    if (const auto size = object.optional("size")) {
      shape.plane_size = size->vec2();
      for (int i = 0; i < 2; ++i) {
        if (!(shape.plane_size[i] > 0)) size->element(static_cast<std::size_t>(i)).fail("expected a positive size");
      }
    }
  } else if (kind == "cylinder") {
    shape.kind = ShapeSpec::Kind::cylinder;
    if (const auto r = object.optional("radius")) shape.radius = r->positive_number();
    if (const auto h = object.optional("height")) shape.height = h->positive_number();
  } else {
    const bool asset = kind == "gltf";
    shape.kind = asset ? ShapeSpec::Kind::none : ShapeSpec::Kind::mesh;
    const JsonValue file = object.required("file");
    const fs::path path = scene_directory / file.string();
    if (!fs::is_regular_file(path)) {
      file.fail(fmt::format("{} file \"{}\" does not exist", asset ? "glTF" : "mesh", path.string()));
    }
    if (asset && !gltf::is_gltf_path(path.string())) file.fail("expected a glTF asset: a .gltf or .glb file");
    (asset ? shape.asset_file : shape.mesh_file) = path.string();
  }
  return shape;
}

// An object that places a glTF asset: its nodes become children named "<object>/<node>", read
// once every scene object is known.
struct AssetPlacement {
  std::size_t object = 0;
  std::string animation;  // a name or an index; empty: every animation
  std::string pointer;    // the object's JSON pointer
};

void place_assets(const std::vector<AssetPlacement>& placements, Scene& scene) {
  for (const AssetPlacement& placement : placements) {
    const std::string file = scene.objects[placement.object].shape.asset_file;
    const auto fail = [&](const std::string& key, const std::string& what) {
      throw SceneError(scene.file, placement.pointer + key, {}, what);
    };
    gltf::LoadOptions options;
    options.fps = scene.fps;
    gltf::Asset asset;
    try {
      asset = gltf::load_gltf(file, options);
    } catch (const base::InputError& e) {
      fail("/file", e.what());
    }
    std::vector<std::size_t> animations;
    try {
      animations = played_animations(asset, placement.animation);
    } catch (const std::invalid_argument& e) {
      fail("/animation", e.what());
    }
    try {
      place_asset(scene, asset, animations, scene.objects[placement.object].name + "/", placement.object, false);
    } catch (const std::invalid_argument& e) {
      fail("", fmt::format("{}: {}", file, e.what()));
    }
  }
}

// Parents by name, checked once every object is known; rejects unknown names and cycles.
void link_parents(const std::vector<std::optional<JsonValue>>& parent_values, Scene& scene) {
  std::map<std::string, std::size_t> index_by_name;
  for (std::size_t i = 0; i < scene.objects.size(); ++i) index_by_name[scene.objects[i].name] = i;
  std::vector<std::string> names;
  for (const auto& object : scene.objects) names.push_back(object.name);
  for (std::size_t i = 0; i < scene.objects.size(); ++i) {
    if (!parent_values[i]) continue;
    const std::string parent = parent_values[i]->string();
    const auto found = index_by_name.find(parent);
    if (found == index_by_name.end()) {
      const auto suggestion = base::closest_match(parent, names);
      parent_values[i]->fail(fmt::format("no object named \"{}\"{}", parent,
                                         suggestion ? fmt::format(" (did you mean \"{}\"?)", *suggestion) : ""));
    }
    if (found->second == i) parent_values[i]->fail("an object cannot be its own parent");
    scene.objects[i].parent = found->second;
  }
  // Depth-first order, parents first; a node met again while still open closes a cycle.
  enum class Mark { none, open, done };
  std::vector<Mark> mark(scene.objects.size(), Mark::none);
  for (std::size_t start = 0; start < scene.objects.size(); ++start) {
    std::vector<std::size_t> chain;
    std::size_t i = start;
    while (mark[i] == Mark::none) {
      mark[i] = Mark::open;
      chain.push_back(i);
      if (!scene.objects[i].parent) break;
      i = *scene.objects[i].parent;
      if (mark[i] == Mark::open) {
        std::string cycle;
        for (auto it = std::find(chain.begin(), chain.end(), i); it != chain.end(); ++it) {
          cycle += scene.objects[*it].name + " -> ";
        }
        parent_values[chain.back()]->fail(fmt::format("parent cycle: {}{}", cycle, scene.objects[i].name));
      }
    }
    for (auto it = chain.rbegin(); it != chain.rend(); ++it) {
      mark[*it] = Mark::done;
      scene.evaluation_order.push_back(*it);
    }
  }
  // Every level multiplies transforms; a bound on depth keeps them finite.
  for (std::size_t i = 0; i < scene.objects.size(); ++i) {
    int depth = 0;
    for (auto p = scene.objects[i].parent; p; p = scene.objects[*p].parent) {
      if (++depth > max_hierarchy_depth) {
        parent_values[i]->fail(fmt::format("the chain of parents is deeper than {} levels", max_hierarchy_depth));
      }
    }
  }
}

void read_objects(JsonObject& root, Scene& scene, const MotionContext& context, const fs::path& scene_directory) {
  const JsonValue objects = root.required("objects");
  std::vector<std::optional<JsonValue>> parents;
  std::vector<AssetPlacement> placements;
  std::map<std::string, std::string> pointer_by_name;
  for (const JsonValue& value : objects.elements()) {
    JsonObject object(value);
    SceneObject result;
    const JsonValue name = object.required("name");
    result.name = name.string();
    if (result.name.empty()) name.fail("expected a non-empty name");
    if (const auto seen = pointer_by_name.find(result.name); seen != pointer_by_name.end()) {
      name.fail(fmt::format("the name \"{}\" is already used by {}", result.name, seen->second));
    }
    pointer_by_name[result.name] = value.pointer();
    result.shape = read_shape(object, scene_directory);
    if (!result.shape.asset_file.empty()) {
      AssetPlacement placement{scene.objects.size(), {}, value.pointer()};
      if (const auto animation = object.optional("animation")) {
        placement.animation =
            animation->is_number() ? std::to_string(animation->integer_in(0, 1000000)) : animation->string();
      }
      placements.push_back(placement);
    }
    parents.push_back(object.optional("parent"));
    if (const auto pivot = object.optional("pivot")) result.pivot = pivot->vec3();
    if (const auto position = object.optional("position")) result.position = read_point_motion(*position, context);
    if (const auto rotation = object.optional("rotation")) result.rotation = read_rotation(*rotation, context.timings);
    if (const auto scale = object.optional("scale")) {
      if (scale->is_number()) {
        const double s = scale->positive_number();
        result.scale = anim::Vec3Channel(glm::dvec3(s));
      } else {
        result.scale = read_vec3_channel(*scale, context.timings, false);
        if (scale->is_array()) {
          // Constant components must be positive; curve components may pass through 0.
          for (std::size_t i = 0; i < 3; ++i) {
            const auto& component = scale->json()[i];
            if (component.is_number() && !(component.get<double>() > 0))
              scale->element(i).fail("expected a positive scale");
          }
        }
      }
    }
    if (const auto color = object.optional("color")) result.color = read_vec3_channel(*color, context.timings, true);
    object.finish();
    scene.objects.push_back(std::move(result));
  }
  link_parents(parents, scene);
  place_assets(placements, scene);
}

// A moving camera must be usable at every frame of the range: never at its own look_at point,
// never looking along `up`. Checked here so that a render cannot fail half way through.
void check_camera_poses(const JsonDocument& document, const Scene& scene) {
  for (int frame = scene.frame_start; frame <= scene.frame_end; ++frame) {
    try {
      world::Camera(camera_pose(scene, frame), scene.image.width, scene.image.height);
    } catch (const std::invalid_argument& e) {
      const bool moves = !std::holds_alternative<glm::dvec3>(scene.camera.position) ||
                         !std::holds_alternative<glm::dvec3>(scene.camera.look_at);
      // The pointer already says "/camera": drop the renderer's own "camera: " prefix.
      std::string why = e.what();
      if (why.starts_with("camera: ")) why.erase(0, std::string_view("camera: ").size());
      document.fail("/camera", moves ? fmt::format("at frame {}: {}", frame, why) : why);
    }
  }
}

}  // namespace

Scene parse_scene(const std::string& text, const std::string& file) {
  const JsonDocument document(file, text);
  const JsonValue root_value(document, document.root(), "");
  JsonObject root(root_value);
  Scene scene;
  scene.file = file;
  read_frames(root, scene);
  read_image(root, scene);
  TimingNames timing_names;
  read_timings(root, scene, timing_names);
  const MotionContext context{timing_names, scene.frame_start, scene.frame_end};
  read_camera(root, scene, context);
  read_lights(root, scene);
  read_objects(root, scene, context, fs::path(file).parent_path());
  root.finish();
  check_camera_poses(document, scene);
  return scene;
}

Scene load_scene(const std::string& path, const AssetOptions& asset) {
  if (gltf::is_gltf_path(path)) {
    gltf::LoadOptions options;
    options.fps = asset.fps.value_or(default_asset_fps);
    if (!(options.fps >= 1e-3 && options.fps <= 1e4)) {
      throw base::InputError(fmt::format("--fps {}: expected a frame rate from 0.001 to 10000", options.fps));
    }
    return scene_from_asset(gltf::load_gltf(path, options), asset);
  }
  if (asset.any()) {
    throw base::InputError(
        fmt::format("{}: --camera, --animation and --fps are for glTF assets (.gltf, .glb); a scene "
                    "file sets its own camera and fps",
                    path));
  }
  std::error_code error;
  if (!fs::exists(path, error)) throw SceneError(path, "", {}, "no such file; expected a scene file (JSON)");
  if (fs::is_directory(path, error)) throw SceneError(path, "", {}, "is a directory; expected a scene file (JSON)");
  const auto size = fs::file_size(path, error);
  if (!error && size > max_scene_bytes) {
    throw SceneError(
        path, "", {},
        fmt::format("{} bytes is larger than the {} MiB a scene file may have", size, max_scene_bytes >> 20));
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) throw SceneError(path, "", {}, "cannot be read; expected a readable scene file (JSON)");
  std::ostringstream text;
  text << in.rdbuf();
  return parse_scene(text.str(), path);
}

}  // namespace pace::scene
