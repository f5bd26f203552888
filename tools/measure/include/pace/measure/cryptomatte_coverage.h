#pragma once
// Objects' coverage read back from an EXR with Cryptomatte (specification 1.2.0): pace's own
// `CryptoObject` layer or another renderer's (Blender Cycles writes `<ViewLayer>.CryptoObject`).
// The layer is found through its header attributes `cryptomatte/<key>/name`; its channels are
// `<name>NN.R/G/B/A`, each RGBA group two (ID, coverage) ranks; the manifest maps names to IDs.
// What `pace speed --from-frames` reads (frame_matte_speed.h).

#include <string>
#include <vector>

namespace pace::measure {

// One object's coverage over an image: the fraction of each pixel the object covers, summed over
// every rank that holds its ID.
struct CoverageImage {
  int width = 0;  // the display window, pixels: the screen the coverage is measured on
  int height = 0;
  int data_x = 0;  // the data window's corner relative to the display window's, pixels
  int data_y = 0;
  int data_width = 0;
  int data_height = 0;
  std::vector<float> coverage;  // data_width × data_height, row-major, top row first
};

// The coverage of each of `objects` (names as the manifest holds them) in `file`'s object layer
// (the Cryptomatte layer whose name is, or ends in, "CryptoObject"). Throws base::InputError with
// one line naming the file when it cannot be read (missing, truncated, not an image), has no such
// layer or manifest, lacks the layer's channels, holds a non-finite coverage for an object, or
// when the manifest lacks an object (naming the closest name: "did you mean").
std::vector<CoverageImage> read_object_coverage(const std::string& file, const std::vector<std::string>& objects);

}  // namespace pace::measure
