#pragma once
// Which one-sided limit a derivative takes where a motion has a kink (a knot with broken slopes, a
// linear segment's end, a timing interval's first or last frame). Keyframe writers need both: a
// glTF CUBICSPLINE key has an in-tangent (the left limit) and an out-tangent (the right limit).

namespace pace::anim {

enum class Side {
  left,   // the limit from earlier times (or parameters, or distances)
  right,  // the limit from later ones
};

}  // namespace pace::anim
