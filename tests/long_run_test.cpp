// long_run_test — a 60 s simulated run of the controlled five-bar at 10 kHz: the loops stay
// closed to the assembly tolerance and the heap does not grow (issue: reliability, long run).
#include "tools/study.hpp"

#include "runtime/control.hpp"
#include "runtime/registry.hpp"
#include "runtime/simulation.hpp"

#include <gtest/gtest.h>

#include <malloc.h>

#include <cstdio>

namespace {

using Eigen::VectorXd;

std::size_t heap_in_use() { return mallinfo2().uordblks; }

TEST(LongRun, SixtySecondsAtTenKilohertzKeepsTheLoopClosedAndTheHeapFlat) {
  auto plant = mechgen::runtime::make_model("five_bar_balanced");
  auto model = mechgen::runtime::make_model("five_bar_balanced");
  ASSERT_TRUE(plant && model);
  mechgen::runtime::ModelSlidingMode smc(*model, mechgen::tools::StudyOptions::default_study_gains());
  const mechgen::runtime::Circle circle(VectorXd::Zero(2), 0, 1, 0.0, 0.3, 0.05, 1.0);
  mechgen::runtime::SimulationOptions opt;
  opt.dt = 1e-4;              // 10 kHz integration and control
  opt.control_period = 1e-4;
  opt.duration = 60.0;
  mechgen::runtime::Simulator sim(*plant, opt);
  VectorXd q(2), qd(2), qdd(2);
  circle.evaluate(0, q, qd, qdd);
  q(0) += 0.01;
  sim.set_initial_state(q, qd);

  // The heap is measured after the first simulated second (Odeint sizes its stages on the first
  // step) and at the end; the observer itself allocates nothing.
  double worst_error = 0;
  std::size_t heap_at_1s = 0;
  const auto stats = sim.run(&smc, &circle, [&](const mechgen::runtime::Sample& x) {
    worst_error = std::max(worst_error, (x.q_ref - x.q.head(2)).norm());
    if (heap_at_1s == 0 && x.t >= 1.0) heap_at_1s = heap_in_use();
  });
  const std::size_t heap_after = heap_in_use();

  EXPECT_EQ(stats.steps, 600000);
  EXPECT_LE(stats.max_constraint_residual, 1e-13);  // the projection's assembly tolerance
  // Consistency check: plant and controller are the same kernels; this bound is the behaviour
  // asked of a long run (the error never grows past where it started), not a measure of accuracy.
  EXPECT_LT(worst_error, 0.011);  // never further than the initial 1 cm offset
  std::printf("long run: max |phi| %.3g, worst tracking error %.3g m\n", stats.max_constraint_residual, worst_error);
  // Flat memory over the last 59 s;
  // 64 KiB of slack covers allocator bookkeeping, not a leak of a few bytes per step
  // (600000 steps would show as megabytes).
  EXPECT_LE(heap_after, heap_at_1s + 64 * 1024) << "heap grew by " << (heap_after - heap_at_1s) << " bytes";
}

}  // namespace
