#include "synth/airframe/airframe.h"

namespace ftc::airframe {

int SpinSign(Spin spin) { return spin == Spin::kCcw ? 1 : -1; }

bool Airframe::HasDiagonalInertia() const {
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) {
      if (r != c && inertia(r, c) != 0.0) return false;
    }
  }
  return true;
}

}  // namespace ftc::airframe
