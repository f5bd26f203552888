#pragma once
// An EXR file decoded twice, independently of pace's writer: by OpenEXR's own reader and by
// OpenImageIO's. Each channel as the bytes of its stored type (halves as halves), each attribute as
// its type and value bytes, so that two files compare bit for bit whatever their compressed bytes.

#include <map>
#include <string>
#include <utility>
#include <vector>

namespace pace::test {

struct DecodedExr {
  std::map<std::string, std::pair<std::string, std::vector<unsigned char>>> channels;    // name -> type, pixels
  std::map<std::string, std::pair<std::string, std::vector<unsigned char>>> attributes;  // name -> type, value
};

DecodedExr decoded_by_openexr(const std::string& path);
DecodedExr decoded_by_openimageio(const std::string& path);

}  // namespace pace::test
