#pragma once
// The layout of a Cryptomatte object layer in an EXR header (Psyop's specification 1.2.0, as pace
// and Blender write it): which layer holds object names, its metadata key prefix, its (ID,
// coverage) channel pairs in rank order, and its manifest as name → the bits of each float ID.
// The one reader of that layout: `pace speed --from-frames` (cryptomatte_coverage.h) and the review
// page's pass picker (pace/review/pass_previews.h) both call it.
//
// It reads a plain CryptomatteHeader, not a reader's own header type, so that this interface
// names no OpenImageIO type (OpenImageIO is a private dependency: docs/executables.md);
// a reader that opens frames through OpenImageIO fills one by cryptomatte_header_oiio.h.

#include <cstdint>
#include <map>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace pace::measure {

// What the layout is read from: a frame header's channel names, in the file's order, and its
// attributes of type string (a layer's "name" and manifest are strings; an attribute of another
// type under such a key names nothing).
struct CryptomatteHeader {
  std::vector<std::string> channels;
  std::vector<std::pair<std::string, std::string>> strings;  // name, value; in the header's order

  [[nodiscard]] int channel_index(std::string_view name) const noexcept;                    // -1: absent
  [[nodiscard]] const std::string* string_attribute(std::string_view name) const noexcept;  // null: absent
};

// One rank's channels (indices into the header's channels).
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

// The first object layer among the header's "cryptomatte/<key>/name" attributes, and its ranks: the
// channel groups <name>00, <name>01, ... up to the first that lacks one of R, G, B, A (each also
// accepted in lower case, as some writers name them). No ranks when <name>00 is incomplete.
[[nodiscard]] CryptomatteLayer find_cryptomatte_object_layer(const CryptomatteHeader& header);

// The layer's manifest, name → the bits of its float ID, every entry checked: base::InputError
// "<file>: <prefix>manifest: ..." when it is missing or not a JSON object, and
// "<file>: <prefix>manifest/<name>: expected 8 hex digits of the ID, got <value>" (the name as a
// JSON pointer token) for an entry that is not 8 hex digits.
[[nodiscard]] std::map<std::string, std::uint32_t> read_cryptomatte_manifest(const std::string& file,
                                                                             const CryptomatteHeader& header,
                                                                             const CryptomatteLayer& layer);

}  // namespace pace::measure
