// SPDX-License-Identifier: GPL-3.0-or-later
#include "run_series.hpp"

namespace dualcrane {

QVector<double> run_times(const SimResult& r) {
  return run_column(r, [](const SimSample& s) { return s.t; });
}

}  // namespace dualcrane
