// SPDX-License-Identifier: GPL-3.0-or-later
#include "dualcrane/widgets/preview_controller.hpp"

#include <QCoreApplication>
#include <QElapsedTimer>
#include <QThread>
#include <mutex>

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
  QElapsedTimer clock;
  std::atomic<std::size_t> remaining{0};
  std::atomic<bool> off_gui_thread{true};

  std::mutex mutex;  // guards everything below
  CaseResult shaped, unshaped;
  std::vector<ComparisonRow> rows;
  bool failed = false;
  std::string error_field, error_message;
};

PreviewController::PreviewController(QObject* parent) : QObject(parent) {
  // Two recorded runs and the table rows: use every core, but at least two workers so the
  // shaped and unshaped runs overlap.
  pool_.setMaxThreadCount(std::max(2, QThread::idealThreadCount()));
  window_.setSingleShot(true);
  window_.setInterval(kDefaultWindowMs);
  connect(&window_, &QTimer::timeout, this, [this] {
    if (pending_ && !in_flight_) launch();
  });
}

PreviewController::~PreviewController() {
  // Tasks skip their work once their generation is stale; none may outlive `this`.
  ++requested_;
  pool_.clear();
  pool_.waitForDone();
}

void PreviewController::request(const Config& c) {
  pending_ = c;
  ++requested_;
  if (!in_flight_ && !window_.isActive()) launch();
  updateBusy();
}

void PreviewController::launch() {
  auto b = std::make_shared<Batch>();
  b->generation = requested_.load();
  b->config = std::move(*pending_);
  pending_.reset();
  for (ShaperType t : all_shaper_types()) {
    if (t != b->config.shaper.type) b->row_types.push_back(t);
  }
  const std::size_t tasks = kFirstRow + b->row_types.size();
  b->remaining = tasks;
  b->clock.start();
  in_flight_ = b;
  ++batches_started_;
  window_.start();
  updateBusy();
  // The recorded runs go first: they are what the plots wait for.
  for (std::size_t i = 0; i < tasks; ++i) {
    pool_.start([this, b, i] { runTask(b, i); });
  }
}

void PreviewController::runTask(const std::shared_ptr<Batch>& b, std::size_t task) {
  if (QThread::currentThread() == QCoreApplication::instance()->thread()) b->off_gui_thread = false;
  if (b->generation == requested_.load()) {
    const Config& c = b->config;
    try {
      if (task == kShaped) {
        CaseResult r = run_case_with(c, c.shaper.type);
        const std::lock_guard lock(b->mutex);
        b->shaped = std::move(r);
      } else if (task == kUnshaped) {
        if (c.shaper.type != ShaperType::Unshaped) {
          CaseResult r = run_case_with(c, ShaperType::Unshaped);
          const std::lock_guard lock(b->mutex);
          b->unshaped = std::move(r);
        }
      } else {
        ComparisonRow row = run_comparison_row(c, b->row_types[task - kFirstRow]);
        const std::lock_guard lock(b->mutex);
        b->rows.push_back(std::move(row));
      }
    } catch (const InputError& e) {
      const std::lock_guard lock(b->mutex);
      b->failed = true;
      b->error_field = e.field();
      b->error_message = e.what();
    } catch (const std::exception& e) {
      const std::lock_guard lock(b->mutex);
      b->failed = true;
      b->error_message = e.what();
    }
  }
  if (--b->remaining == 0) {
    QMetaObject::invokeMethod(
        this, [this, b] { finish(b); }, Qt::QueuedConnection);
  }
}

void PreviewController::finish(const std::shared_ptr<Batch>& b) {
  if (in_flight_ == b) in_flight_.reset();
  if (b->generation == requested_.load()) {
    if (b->failed) {
      emit failed(QString::fromStdString(b->error_field), QString::fromStdString(b->error_message));
    } else {
      auto out = std::make_shared<PreviewResult>();
      out->generation = b->generation;
      out->config = b->config;
      out->shaped = std::move(b->shaped);
      out->unshaped =
          b->config.shaper.type == ShaperType::Unshaped ? out->shaped : std::move(b->unshaped);
      assemble_preview(*out, std::move(b->rows));
      out->computed_off_gui_thread = b->off_gui_thread.load();
      out->compute_ms = static_cast<double>(b->clock.nsecsElapsed()) * 1e-6;
      latest_ = out;
      ++results_delivered_;
      emit resultReady(latest_);
    }
  }
  if (pending_ && !window_.isActive()) launch();
  updateBusy();
}

void PreviewController::updateBusy() {
  const bool now = isBusy();
  if (now == busy_) return;
  busy_ = now;
  emit busyChanged(busy_);
}

}  // namespace dualcrane
