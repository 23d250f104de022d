// sim/airframes.cc - the airframe registry: one line per generated header.
//
// To add an airframe: generate its header into generated/ (README, "Adding an airframe"),
// include it below and add one FTC_SIM_AIRFRAME(namespace) line; scenarios then name it by its
// config name (the header's kName).
#include "sim/airframes.h"

#include "generated/hexa.hpp"
#include "generated/hexa_nnppnp.hpp"
#include "generated/octo.hpp"
#include "generated/paper_hexa.hpp"
#include "generated/paper_hexa_nnppnp.hpp"
#include "generated/paper_octo.hpp"
#include "generated/paper_quad.hpp"
#include "generated/paper_quad_x.hpp"
#include "generated/quad.hpp"
#include "generated/quad_x.hpp"
#include "sim/run_impl.h"

#define FTC_SIM_AIRFRAME(ns)                                                      \
  AirframeEntry {                                                                 \
    ftc_generated::ns::Airframe::kName, ftc_generated::ns::Airframe::kNumRotors,  \
        &AirframeParams::FromHeader<ftc_generated::ns::Airframe>,                 \
        &RunWithAirframe<ftc_generated::ns::Airframe>                             \
  }

namespace ftc::sim {

const std::vector<AirframeEntry>& Airframes() {
  static const std::vector<AirframeEntry> kAirframes = {
      FTC_SIM_AIRFRAME(hexa),
      FTC_SIM_AIRFRAME(hexa_nnppnp),
      FTC_SIM_AIRFRAME(quad),
      FTC_SIM_AIRFRAME(quad_x),
      FTC_SIM_AIRFRAME(octo),
      FTC_SIM_AIRFRAME(paper_hexa),
      FTC_SIM_AIRFRAME(paper_hexa_nnppnp),
      FTC_SIM_AIRFRAME(paper_quad),
      FTC_SIM_AIRFRAME(paper_quad_x),
      FTC_SIM_AIRFRAME(paper_octo),
  };
  return kAirframes;
}

const AirframeEntry* FindAirframe(std::string_view name) {
  for (const AirframeEntry& e : Airframes())
    if (name == e.name) return &e;
  return nullptr;
}

}  // namespace ftc::sim
