#pragma once
// Premultiplied to straight alpha. A render over a transparent background resolves its edges
// (MSAA) to colour·coverage with alpha = coverage, in linear light; PNG stores straight alpha,
// so each partly covered pixel's colour is divided by its alpha, in linear light, and encoded
// back to sRGB. Without this the edges of a cut-out carry a dark fringe.

#include "image/image.hpp"

namespace orbit::image {

/// In place: every pixel with 0 < alpha < 255 gets rgb = encode(decode(rgb) / alpha). Pixels
/// with alpha 0 become (0, 0, 0, 0); opaque ones are left alone.
void unpremultiplyAlpha(Image& image);

}  // namespace orbit::image
