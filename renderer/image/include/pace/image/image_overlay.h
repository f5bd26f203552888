#pragma once
// A picture put over a frame (a legend drawn into the frame): linear RGB, "over" by the picture's alpha.

#include "pace/image/image.h"

namespace pace::image {

// `picture` over `frame` with its top-left corner at (x, y), clipped to the frame: per pixel
// RGB = picture·a + frame·(1 − a), A = a + A·(1 − a), a the picture's alpha. The passes are untouched.
void overlay(Image& frame, const Image& picture, int x, int y) noexcept;

}  // namespace pace::image
