// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

// What the crane allows a jog: the acceleration at which neither crane's hook load, as the
// full model predicts it, exceeds its limit (rated load x tandem derating). A jog has no plan
// to check beforehand, so the check is made once on the harshest jog the operator can give:
// full speed one way from rest, at once full speed the other way, then release. The jog is
// played through the controller's own ramp limiter and real-time shaper, cycle by cycle, so
// the trolleys' motion checked is the one they will be commanded.

#include <optional>
#include <string>

#include "dualcrane/drivers/controller_texts.hpp"
#include "dualcrane/hook_loads.hpp"
#include "dualcrane/params.hpp"
#include "dualcrane/shaper.hpp"

namespace dualcrane::drivers {

struct JogLoadLimit {
  // The largest acceleration <= the drives' limit that keeps both hook loads within their
  // limits (the drives' limit itself when the crane is unrated or it already does); 0 when even
  // the payload at rest overloads a crane: then no jog is allowed.
  double acceleration_m_s2 = 0;
  bool limited = false;  // below the drives' limit because of a hook load
  // The excess at the drives' own acceleration (what the limit prevents), when limited.
  std::optional<HookLoadExcess> excess_at_drive_limit;
  Text message;  // empty when not limited; else why, naming the crane and the loads
};

// `crane.trolley_spacing` is the spacing the trolleys stand at; v_max, a_max the jog speed and
// the drives' acceleration limit (> 0), cycle_s the controller's cycle. Throws InputError for
// invalid crane parameters.
JogLoadLimit jog_load_limit(const CraneParams& crane, const Shaper& shaper, double v_max,
                            double a_max, double cycle_s);

}  // namespace dualcrane::drivers
