#pragma once
// The layout of a Cryptomatte object layer in an EXR header (Psyop's specification 1.2.0, as pace
// and Blender write it): which layer holds object names, its metadata key prefix, its (ID,
// coverage) channel pairs in rank order, and its manifest as name → the bits of each float ID.
// The one reader of that layout: `pace speed --from-frames` (cryptomatte_coverage.h) and the review
// page's pass picker (pace/review/pass_previews.h) both call it.
//
// It takes OpenImageIO's ImageSpec (so pace_measure links OpenImageIO publicly): both users already
// hold one, opened from the frame, and the header's typed attributes tell a string "name" from
// anything else; a plain-strings interface would need each user to convert the spec the same way.

#include <cstdint>
#include <map>
#include <string>
#include <string_view>
#include <vector>

#include <OpenImageIO/imageio.h>

namespace pace::measure {

// One rank's channels (indices into the spec's channels).
struct CryptomatteRank {
  int id = -1;
  int coverage = -1;
};

struct CryptomatteLayer {
  std::vector<std::string> layers;     // every Cryptomatte layer's name (the "cryptomatte/<key>/name" strings)
  std::string name;                    // the object layer's ("CryptoObject", "ViewLayer.CryptoObject"); empty: none
  std::string prefix;                  // its metadata key prefix, "cryptomatte/<key>/"
  std::vector<CryptomatteRank> ranks;  // rank 0 first: <name>00.R/G, <name>00.B/A, <name>01.R/G, ...

  [[nodiscard]] bool found() const noexcept { return !name.empty(); }
  [[nodiscard]] std::string manifest_attribute() const { return prefix + "manifest"; }
};

// "CryptoObject" (image::cryptomatte_object_layer), or a view layer's: "<ViewLayer>.CryptoObject".
[[nodiscard]] bool is_cryptomatte_object_layer(std::string_view layer) noexcept;

// The first object layer among the spec's "cryptomatte/<key>/name" attributes, and its ranks: the
// channel groups <name>00, <name>01, ... up to the first that lacks one of R, G, B, A (each also
// accepted in lower case, as some writers name them). No ranks when <name>00 is incomplete.
[[nodiscard]] CryptomatteLayer find_cryptomatte_object_layer(const OIIO::ImageSpec& spec);

// The layer's manifest, name → the bits of its float ID, every entry checked: base::InputError
// "<file>: <prefix>manifest: ..." when it is missing or not a JSON object, and
// "<file>: <prefix>manifest/<name>: expected 8 hex digits of the ID, got <value>" (the name as a
// JSON pointer token) for an entry that is not 8 hex digits.
[[nodiscard]] std::map<std::string, std::uint32_t> read_cryptomatte_manifest(const std::string& file,
                                                                             const OIIO::ImageSpec& spec,
                                                                             const CryptomatteLayer& layer);

}  // namespace pace::measure
