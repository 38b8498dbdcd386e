// SPDX-License-Identifier: GPL-3.0-or-later
// The runs folder as a history (run_history.hpp): records beside the logs, read back, newest
// first; a stray or broken record does not hide its log.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "dualcrane/run_history.hpp"

namespace dualcrane {
namespace {

namespace fs = std::filesystem;

fs::path history_dir() {
  const fs::path d =
      fs::temp_directory_path() / ("dualcrane-history-" + std::to_string(::getpid()));
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

TEST(RunHistory, RecordsBesideTheLogsReadBackNewestFirst) {
  const fs::path dir = history_dir();
  for (const char* name : {"2026-12-24T09-47-20.csv", "2026-12-24T10-01-05.csv", "notes.txt"})
    std::ofstream(dir / name) << "t_s\n0\n";
  RunHistoryEntry e;
  e.log_path = (dir / "2026-12-24T10-01-05.csv").string();
  e.date = "2026-12-24 10:01:05";
  e.case_name = "paper-simulation.json";
  e.motion = "Case move";
  e.shaper = "zvd";
  e.measured_residual_deg = 0.0064;
  e.predicted_residual_deg = 0.0061;
  e.measured_peak_deg = 1.95;
  Config c;
  c.crane.rope_length = 10.7;
  e.config = c;
  std::ofstream(run_record_path(e.log_path)) << run_record_text(e);
  // A broken record: its log is listed all the same, with the reason.
  std::ofstream(dir / "2026-12-24T09-47-20.json") << "{ not json";

  const auto h = list_run_history(dir.string());
  ASSERT_EQ(h.size(), 2u);
  EXPECT_EQ(h[0].log_path, e.log_path);
  EXPECT_EQ(h[0].date, e.date);
  EXPECT_EQ(h[0].case_name, e.case_name);
  EXPECT_EQ(h[0].motion, e.motion);
  EXPECT_EQ(h[0].shaper, "zvd");
  EXPECT_EQ(h[0].measured_residual_deg, e.measured_residual_deg);
  EXPECT_EQ(h[0].predicted_residual_deg, e.predicted_residual_deg);
  EXPECT_EQ(h[0].measured_peak_deg, e.measured_peak_deg);
  EXPECT_FALSE(h[0].predicted_peak_deg);
  ASSERT_TRUE(h[0].config);
  EXPECT_DOUBLE_EQ(h[0].config->crane.rope_length, 10.7);
  EXPECT_TRUE(h[0].problem.empty()) << h[0].problem;
  EXPECT_EQ(h[1].date, "2026-12-24 09:47:20") << "from the log's name";
  EXPECT_FALSE(h[1].problem.empty());
  EXPECT_FALSE(h[1].config);
  EXPECT_EQ(list_run_history(dir.string(), 1).size(), 1u);
  fs::remove_all(dir);
  EXPECT_TRUE(list_run_history(dir.string()).empty()) << "a missing folder is no history";
}

}  // namespace
}  // namespace dualcrane
