// m4f_main.cc - the constructor, reset and a loop that calls the step: a separate translation
// unit, since the constructor may use double (discretisation of the header's values).
#include "m4f_step.h"

namespace {
ftc_m4f::Ctl ctl{ftc::ControllerConfig<float>{}};  // static storage: no heap, no stack
}  // namespace

int main() {
  ftc::VehicleState<float> s{};
  s.pos[2] = 1.0f;
  ctl.reset(s);
  const ftc::Reference<float> r{{0.0f, 0.0f, 1.0f}, 0.0f};
  float speed[ftc_m4f::N];
  for (int i = 0; i < ftc_m4f::N; ++i) speed[i] = ctl.hover_command().rotor_speed[i];
  ftc_m4f::Ctl::Cmd cmd{};
  std::uint32_t bits = 0;
  for (int k = 0; k < 400; ++k) bits |= ftc_m4f_step(ctl, s, r, speed, cmd);
  return bits == 0 ? 0 : 1;
}
