// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <QString>

namespace dualcrane {

// A panel that can show a refused value where it was typed. The main window offers every issue
// to each panel in turn; an issue nobody claims goes to the banner above the parameters.
class IssueSink {
 public:
  virtual ~IssueSink() = default;
  virtual void clearIssues() = 0;
  // `field` is the dotted config path from the core ("crane.trolley_spacing").
  virtual bool showIssue(const QString& field, const QString& message) = 0;
};

}  // namespace dualcrane
