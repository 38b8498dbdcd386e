// SPDX-License-Identifier: GPL-3.0-or-later
#include "dualcrane/widgets/preview_controller.hpp"

#include <QCoreApplication>
#include <QElapsedTimer>
#include <QThread>
#include <algorithm>
#include <atomic>
#include <mutex>

#include "dualcrane/widgets/background_job.hpp"
#include "dualcrane/widgets/preview_compute.hpp"

namespace dualcrane {

namespace {
constexpr int kDefaultWindowMs = 40;
enum Task : std::size_t { kShaped = 0, kUnshaped = 1, kFirstRow = 2 };
}  // namespace

struct PreviewController::Batch {
  std::uint64_t generation = 0;
  Config config;
  std::vector<ShaperType> row_types;  // the metrics-only rows, one task each
  std::once_flag started;             // the clock starts with the first task, not the wait
  QElapsedTimer clock;
  std::atomic<bool> off_gui_thread{true};

  std::mutex mutex;  // guards everything below
  CaseResult shaped, unshaped;
  std::vector<HoistPeriodPoint> hoist_periods;
  std::vector<ComparisonRow> rows;
  bool failed = false;
  std::string error_field, error_message;
};

PreviewController::PreviewController(QObject* parent)
    // Two recorded runs and the table rows: use every core, but at least two workers so the
    // shaped and unshaped runs overlap.
    : QObject(parent), jobs_(new BackgroundJob(this, std::max(2, QThread::idealThreadCount()))) {
  connect(jobs_, &BackgroundJob::busyChanged, this, [this] { updateBusy(); });
  window_.setSingleShot(true);
  window_.setInterval(kDefaultWindowMs);
  connect(&window_, &QTimer::timeout, this, [this] {
    if (pending_) launch();
  });
}

// The lane, a child, stops and waits for the batch's tasks; they touch only their Batch.
PreviewController::~PreviewController() = default;

std::uint64_t PreviewController::batchesStarted() const {
  return jobs_->jobsStarted();
}

bool PreviewController::isBusy() const {
  return jobs_->isBusy() || pending_.has_value();
}

void PreviewController::request(const Config& c) {
  pending_ = c;
  ++requested_;
  if (window_.isActive()) {
    jobs_->cancel();  // whatever runs is stale now: it ends early and is dropped
  } else {
    launch();
  }
  updateBusy();
}

void PreviewController::launch() {
  auto b = std::make_shared<Batch>();
  b->generation = requested_;
  b->config = std::move(*pending_);
  pending_.reset();
  for (ShaperType t : all_shaper_types()) {
    if (t != b->config.shaper.type) b->row_types.push_back(t);
  }
  // The recorded runs go first: they are what the plots wait for.
  std::vector<BackgroundJob::Task> tasks;
  for (std::size_t i = 0; i < kFirstRow + b->row_types.size(); ++i) {
    tasks.push_back([b, i](const BackgroundJob::Context& job) {
      if (!job.stopRequested()) runTask(*b, i);
    });
  }
  window_.start();
  jobs_->submitTasks(std::move(tasks), [this, b] { finish(*b); });
}

void PreviewController::runTask(Batch& b, std::size_t task) {
  std::call_once(b.started, [&b] { b.clock.start(); });
  if (QThread::currentThread() == QCoreApplication::instance()->thread()) b.off_gui_thread = false;
  const Config& c = b.config;
  try {
    if (task == kShaped) {
      CaseResult r = run_case_with(c, c.shaper.type);
      // Tens of period computations: cheap beside the run, and off the GUI thread with it.
      std::vector<HoistPeriodPoint> periods = hoist_period_curve(c);
      const std::lock_guard lock(b.mutex);
      b.shaped = std::move(r);
      b.hoist_periods = std::move(periods);
    } else if (task == kUnshaped) {
      if (c.shaper.type != ShaperType::Unshaped) {
        CaseResult r = run_case_with(c, ShaperType::Unshaped);
        const std::lock_guard lock(b.mutex);
        b.unshaped = std::move(r);
      }
    } else {
      ComparisonRow row = run_comparison_row(c, b.row_types[task - kFirstRow]);
      const std::lock_guard lock(b.mutex);
      b.rows.push_back(std::move(row));
    }
  } catch (const InputError& e) {
    const std::lock_guard lock(b.mutex);
    b.failed = true;
    b.error_field = e.field();
    b.error_message = e.what();
  } catch (const std::exception& e) {
    const std::lock_guard lock(b.mutex);
    b.failed = true;
    b.error_message = e.what();
  }
}

// Only the latest request's batch gets here (the lane drops the others).
void PreviewController::finish(Batch& b) {
  if (b.failed) {
    emit failed(QString::fromStdString(b.error_field), QString::fromStdString(b.error_message));
    return;
  }
  auto out = std::make_shared<PreviewResult>();
  out->generation = b.generation;
  out->config = b.config;
  out->shaped = std::move(b.shaped);
  out->unshaped =
      b.config.shaper.type == ShaperType::Unshaped ? out->shaped : std::move(b.unshaped);
  out->hoist_periods = std::move(b.hoist_periods);
  assemble_preview(*out, std::move(b.rows));
  out->computed_off_gui_thread = b.off_gui_thread.load();
  out->compute_ms = static_cast<double>(b.clock.nsecsElapsed()) * 1e-6;
  latest_ = out;
  ++results_delivered_;
  emit resultReady(latest_);
}

void PreviewController::updateBusy() {
  const bool now = isBusy();
  if (now == busy_) return;
  busy_ = now;
  emit busyChanged(busy_);
}

}  // namespace dualcrane
