// SPDX-License-Identifier: GPL-3.0-or-later
// Issue 11: a metrics-only simulation (SimOptions::record_samples = false) allocates nothing, so
// that a sweep of thousands of runs spends none of its time in the heap. Every global operator
// new and delete of this executable is replaced by one that counts its calls; the trajectories
// are built before counting, and only the call to simulate() is counted.
#include <gtest/gtest.h>

#include <atomic>
#include <cstddef>
#include <cstdlib>
#include <new>
#include <utility>
#include <vector>

#include "dualcrane/checked.hpp"
#include "dualcrane/params.hpp"
#include "dualcrane/periods.hpp"
#include "dualcrane/shaper.hpp"
#include "dualcrane/simulation.hpp"
#include "dualcrane/trajectory.hpp"

namespace {

std::atomic<std::size_t> g_allocations{0};
std::atomic<std::size_t> g_deallocations{0};

void* allocate(std::size_t n) {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  return std::malloc(n == 0 ? 1 : n);
}

void* allocate_aligned(std::size_t n, std::align_val_t al) {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  const auto a = static_cast<std::size_t>(al);
  // aligned_alloc wants a size that is a multiple of the alignment.
  return std::aligned_alloc(a, (n + a - 1) / a * a + (n == 0 ? a : 0));
}

void deallocate(void* p) noexcept {
  if (p == nullptr) return;
  g_deallocations.fetch_add(1, std::memory_order_relaxed);
  std::free(p);
}

}  // namespace

// All the replaceable global allocation and deallocation functions ([new.delete]).
void* operator new(std::size_t n) {
  if (void* p = allocate(n)) return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t n) {
  if (void* p = allocate(n)) return p;
  throw std::bad_alloc();
}
void* operator new(std::size_t n, const std::nothrow_t&) noexcept {
  return allocate(n);
}
void* operator new[](std::size_t n, const std::nothrow_t&) noexcept {
  return allocate(n);
}
void* operator new(std::size_t n, std::align_val_t al) {
  if (void* p = allocate_aligned(n, al)) return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t n, std::align_val_t al) {
  if (void* p = allocate_aligned(n, al)) return p;
  throw std::bad_alloc();
}
void* operator new(std::size_t n, std::align_val_t al, const std::nothrow_t&) noexcept {
  return allocate_aligned(n, al);
}
void* operator new[](std::size_t n, std::align_val_t al, const std::nothrow_t&) noexcept {
  return allocate_aligned(n, al);
}
void operator delete(void* p) noexcept {
  deallocate(p);
}
void operator delete[](void* p) noexcept {
  deallocate(p);
}
void operator delete(void* p, std::size_t) noexcept {
  deallocate(p);
}
void operator delete[](void* p, std::size_t) noexcept {
  deallocate(p);
}
void operator delete(void* p, const std::nothrow_t&) noexcept {
  deallocate(p);
}
void operator delete[](void* p, const std::nothrow_t&) noexcept {
  deallocate(p);
}
void operator delete(void* p, std::align_val_t) noexcept {
  deallocate(p);
}
void operator delete[](void* p, std::align_val_t) noexcept {
  deallocate(p);
}
void operator delete(void* p, std::size_t, std::align_val_t) noexcept {
  deallocate(p);
}
void operator delete[](void* p, std::size_t, std::align_val_t) noexcept {
  deallocate(p);
}
void operator delete(void* p, std::align_val_t, const std::nothrow_t&) noexcept {
  deallocate(p);
}
void operator delete[](void* p, std::align_val_t, const std::nothrow_t&) noexcept {
  deallocate(p);
}

namespace dualcrane {
namespace {

struct Counts {
  std::size_t allocations = 0, deallocations = 0;
};

// The calls to the allocation functions while f() runs.
template <class F>
Counts count(F&& f) {
  const std::size_t a0 = g_allocations.load(), d0 = g_deallocations.load();
  f();
  return {g_allocations.load() - a0, g_deallocations.load() - d0};
}

// Keeps the optimiser from proving a buffer unused (and its allocation removable).
void escape(const void* p) {
  asm volatile("" : : "g"(p) : "memory");
}

SimOptions metrics_only() {
  SimOptions o;
  o.record_samples = false;
  return o;
}

TrajectoryPtr paper_zvd() {
  const CraneParams p;
  return make_shaped(make_exponential(10, 0.08),
                     design_shaper(ShaperType::ZVD, compute_periods(p).linearized_s));
}

// 32 equal impulses 0.25 s apart on a trapezoid whose corners (0, 2, 10, 12 s) fall on impulse
// times: the shaped motion's breakpoints coincide in many places.
TrajectoryPtr custom_32() {
  std::vector<double> times, amplitudes;
  for (int i = 0; i < 32; ++i) {
    times.push_back(0.25 * i);
    amplitudes.push_back(1.0 / 32);
  }
  return make_shaped(make_trapezoid(10, 1.0, 0.5), custom_shaper(times, amplitudes));
}

// Both overloads (the plain values, checked inside, and the checked values) and the
// initial-state variant, each counted on its own.
void expect_no_allocation(const Trajectory& x1, const Trajectory& x2, const char* what) {
  const CraneParams p;
  const SimOptions o = metrics_only();
  const Checked<CraneParams> cp = check(p);
  const Checked<SimOptions> co = check(o);
  SimResult r;
  const Counts plain = count([&] { r = simulate(p, x1, x2, o); });
  EXPECT_EQ(plain.allocations, 0u) << what << ": simulate(CraneParams, ..., SimOptions)";
  EXPECT_EQ(plain.deallocations, 0u) << what;
  EXPECT_GT(r.rhs_evaluations, 0u) << what;  // it did simulate
  EXPECT_TRUE(r.samples.empty()) << what;
  const Counts checked = count([&] { r = simulate(cp, x1, x2, co); });
  EXPECT_EQ(checked.allocations, 0u) << what << ": simulate(Checked<CraneParams>, ...)";
  EXPECT_EQ(checked.deallocations, 0u) << what;
  const Counts from = count([&] { r = simulate_from(p, x1, x2, 0.02, -0.01, o); });
  EXPECT_EQ(from.allocations, 0u) << what << ": simulate_from";
  EXPECT_EQ(from.deallocations, 0u) << what;
  EXPECT_GT(r.metrics.theta1_max, 0.0) << what;
}

TEST(SimAllocations, TheCounterSeesAVectorsAllocation) {
  volatile std::size_t n = 100;  // a size the optimiser cannot know
  const Counts c = count([&] {
    std::vector<double> v(n);
    escape(v.data());
  });
  EXPECT_EQ(c.allocations, 1u);
  EXPECT_EQ(c.deallocations, 1u);
  const Counts aligned = count([&] {
    struct alignas(64) Wide {
      double x[8];
    };
    std::vector<Wide> v(n);
    escape(v.data());
  });
  EXPECT_EQ(aligned.allocations, 1u);
  EXPECT_EQ(aligned.deallocations, 1u);
}

TEST(SimAllocations, ThePapersZvdMoveOnBothTrolleysAllocatesNothing) {
  const TrajectoryPtr zvd = paper_zvd();
  expect_no_allocation(*zvd, *zvd, "paper ZVD, one object");
}

TEST(SimAllocations, ATrapezoidBesideAnSCurveAllocatesNothing) {
  const TrajectoryPtr trap = make_trapezoid(10, 1.0, 0.5);
  const TrajectoryPtr scurve = make_scurve(10, 1.0, 0.5, 0.4);
  expect_no_allocation(*trap, *scurve, "trapezoid + S-curve");
}

TEST(SimAllocations, AThirtyTwoImpulseCustomShaperAllocatesNothing) {
  const TrajectoryPtr custom = custom_32();
  expect_no_allocation(*custom, *custom, "custom 32 impulses, one object");
  const TrajectoryPtr zvd = paper_zvd();
  expect_no_allocation(*custom, *zvd, "custom 32 impulses + paper ZVD");
}

// Recording samples allocates their vector, once (reserved for the whole grid), and nothing else.
TEST(SimAllocations, RecordingSamplesAllocatesOnlyTheirVector) {
  const CraneParams p;
  const SimOptions o;  // record_samples = true
  ASSERT_TRUE(o.record_samples);
  const TrajectoryPtr zvd = paper_zvd();
  const TrajectoryPtr trap = make_trapezoid(10, 1.0, 0.5);
  const TrajectoryPtr scurve = make_scurve(10, 1.0, 0.5, 0.4);
  const TrajectoryPtr custom = custom_32();
  for (const auto& [x1, x2] : {std::pair{zvd, zvd}, {trap, scurve}, {custom, custom}}) {
    SimResult r;
    const Counts c = count([&] { r = simulate(p, *x1, *x2, o); });
    EXPECT_EQ(c.allocations, 1u) << x1->describe() << " / " << x2->describe();
    EXPECT_EQ(c.deallocations, 0u) << x1->describe();
    EXPECT_EQ(r.samples.size(), r.samples.capacity());  // the one reserve() was exact
    EXPECT_EQ(r.samples.size(), static_cast<std::size_t>(o.duration / o.output_step + 1e-9) + 1);
  }
}

}  // namespace
}  // namespace dualcrane
