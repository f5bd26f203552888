#pragma once
// Numbers and indices as text for exception messages (internal to pace_anim).
#include <sstream>
#include <string>

namespace pace::anim::detail {

// Shortest readable form: 2 rather than 2.000000, nan and inf as such.
inline std::string number_text(double x) {
  std::ostringstream out;
  out.precision(17);
  out << x;
  std::string text = out.str();
  // precision(17) shows representation noise (0.10000000000000001); prefer the shorter form when it
  // reads back as the same double.
  std::ostringstream shorter;
  shorter << x;
  std::istringstream back(shorter.str());
  double reread = 0;
  if (back >> reread && reread == x) return shorter.str();
  return text;
}

}  // namespace pace::anim::detail
