// trajectory_spec.hpp — `mechsim simulate --trajectory SPEC`: the text, parsed into the
// parameters of one of the runtime's trajectories (runtime/trajectory.hpp), then built.
//
//   SPEC = KIND[:K=V,...]
//     circle   cx, cy, r, f: the first two independent coordinates on a circle (Circle);
//     sine     amp, f, bias: every independent coordinate (JointSine; bias: the assembly guess);
//     quintic  delta, T: rest to rest from the assembly guess to delta more (Quintic);
//     every KIND takes offset, added to the first independent coordinate at t = 0 (the initial
//     error). Defaults: an effector (see effector_position) gets a 5 cm circle at 1 Hz about the
//     assembly guess, sine amp 0.05, offset 0.01; joint angles a 0.5 rad sine at 0.5 Hz, offset
//     0.05. An empty SPEC is "circle" for an effector, else "sine".
//   SPEC = point:NAME,circle:cx=..,cy=..,r=..[,f=..] | point:NAME,line:ax=..,ay=..,bx=..,by=..[,T=..]
//     the named point on a task-space path (PointPath, inverse kinematics for q#); a spatial
//     mechanism adds cz (the circle horizontal at height cz), or az and bz.
//
// Every error is an InputError whose text names the spec's part at fault.
#pragma once

#include "runtime/model.hpp"
#include "runtime/trajectory.hpp"

#include <memory>
#include <string>
#include <variant>

namespace mechgen::tools {

struct CircleSpec {
  double cx, cy, r, f;
};
struct SineSpec {
  double amp, f, bias;  // bias NaN: each coordinate at its assembly guess
};
struct QuinticSpec {
  double delta, T;
};
struct PointSpec {
  std::string point;
  runtime::PointTarget target;
};

struct TrajectorySpec {
  std::string text;  // as used, defaults resolved ("circle" for an empty spec on an effector)
  double offset = 0;
  std::variant<CircleSpec, SineSpec, QuinticSpec, PointSpec> shape;
};

// Independent coordinates that are an effector's position, not joint angles: the first two are
// lengths (unit "m" in the model, as the generator read it from the kinematics: the five-bar's
// x, y, the Delta's platform). The trajectories' defaults and the error's unit follow.
bool effector_position(const runtime::Model& model);

TrajectorySpec parse_trajectory_spec(const runtime::Model& model, const std::string& spec);

// A built trajectory, and what the run needs to know about it.
struct TrajectoryChoice {
  std::unique_ptr<runtime::Trajectory> trajectory;
  double offset = 0;
  std::string spec;                            // as used, for the summary
  const runtime::PointPath* point = nullptr;   // a point: trajectory, else nullptr
};

// The spec's trajectory over `model` (which must outlive it); InputError when a point path
// cannot be followed (checked over one period when built).
TrajectoryChoice make_trajectory(const runtime::Model& model, const TrajectorySpec& spec);

}  // namespace mechgen::tools
