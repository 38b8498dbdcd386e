// SPDX-License-Identifier: GPL-3.0-or-later
#include "dualcrane/drivers/trolley_drive.hpp"

namespace dualcrane::drivers {
const char* to_string(DriveErrc e) {
  switch (e) {
    case DriveErrc::Ok:
      return "ok";
    case DriveErrc::Timeout:
      return "timeout";
    case DriveErrc::LinkDown:
      return "link_down";
    case DriveErrc::Exception:
      return "exception";
    case DriveErrc::Protocol:
      return "protocol";
    case DriveErrc::NotConnected:
      return "not_connected";
    case DriveErrc::Cancelled:
      return "cancelled";
    case DriveErrc::Refused:
      return "refused";
  }
  return "?";
}

}  // namespace dualcrane::drivers
