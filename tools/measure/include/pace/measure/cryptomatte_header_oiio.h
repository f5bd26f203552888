#pragma once
// A CryptomatteHeader (cryptomatte_layer.h) from a header OpenImageIO opened: its channel names
// and its attributes of type string. The one conversion, for the readers that open frames through
// OpenImageIO (`pace speed --from-frames`' cryptomatte_coverage.cpp, the review page's pass
// picker). A header of its own, so that cryptomatte_layer.h's includers need no OpenImageIO; its
// includers link OpenImageIO themselves.

#include <OpenImageIO/imageio.h>

#include "pace/measure/cryptomatte_layer.h"

namespace pace::measure {

[[nodiscard]] CryptomatteHeader cryptomatte_header(const OIIO::ImageSpec& spec);

}  // namespace pace::measure
