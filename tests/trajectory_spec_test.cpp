// trajectory_spec_test — mechsim's --trajectory specifications (tools/trajectory_spec.hpp), apart
// from a run: each good spec gives the parameters of its runtime trajectory, with the defaults
// resolved from the model (an effector's x, y or joint angles), and builds the trajectory they
// describe; each bad spec gives its exact one-line message. The values are parsed from decimal
// text and copied, so they are compared exactly; the built circle is compared to 1e-15 (one cos
// and one sin of 0 and pi/2 rad).
#include "tools/input_error.hpp"
#include "tools/trajectory_spec.hpp"

#include "runtime/registry.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <string>

namespace {

using mechgen::runtime::Model;
using mechgen::runtime::PointTarget;
using mechgen::tools::CircleSpec;
using mechgen::tools::parse_trajectory_spec;
using mechgen::tools::PointSpec;
using mechgen::tools::QuinticSpec;
using mechgen::tools::SineSpec;
using mechgen::tools::TrajectorySpec;

std::unique_ptr<Model> model(const char* name) {
  auto m = mechgen::runtime::make_model(name);
  EXPECT_NE(m, nullptr) << name;
  return m;
}

// The assembly guess of independent coordinate i.
double guess(const Model& m, int i) {
  return m.assembly_guess()[static_cast<std::size_t>(m.independent_indices()[static_cast<std::size_t>(i)])];
}

// The InputError's message for `spec`, or "" when it parses (and builds, with `build`).
std::string error_of(const Model& m, const std::string& spec, bool build = false) {
  try {
    const TrajectorySpec parsed = parse_trajectory_spec(m, spec);
    if (build) (void)mechgen::tools::make_trajectory(m, parsed);
  } catch (const mechgen::tools::InputError& e) {
    return e.what();
  }
  return "";
}

TEST(TrajectorySpec, EffectorsAndJointAnglesAreTold) {
  EXPECT_TRUE(mechgen::tools::effector_position(*model("five_bar")));
  EXPECT_TRUE(mechgen::tools::effector_position(*model("delta")));
  EXPECT_FALSE(mechgen::tools::effector_position(*model("rr")));
  EXPECT_FALSE(mechgen::tools::effector_position(*model("spatial_arm")));
}

TEST(TrajectorySpec, EmptySpecIsTheDefaultOfTheModel) {
  const auto rr = model("rr");
  const TrajectorySpec sine = parse_trajectory_spec(*rr, "");
  EXPECT_EQ(sine.text, "sine");
  EXPECT_EQ(sine.offset, 0.05);
  const auto& s = std::get<SineSpec>(sine.shape);
  EXPECT_EQ(s.amp, 0.5);
  EXPECT_EQ(s.f, 0.5);
  EXPECT_TRUE(std::isnan(s.bias));  // each coordinate at its assembly guess

  const auto five_bar = model("five_bar");
  const TrajectorySpec circle = parse_trajectory_spec(*five_bar, "");
  EXPECT_EQ(circle.text, "circle");
  EXPECT_EQ(circle.offset, 0.01);
  const auto& c = std::get<CircleSpec>(circle.shape);
  EXPECT_EQ(c.cx, guess(*five_bar, 0));
  EXPECT_EQ(c.cy, guess(*five_bar, 1));
  EXPECT_EQ(c.r, 0.05);
  EXPECT_EQ(c.f, 1.0);
}

TEST(TrajectorySpec, KeysSetTheParameters) {
  const auto rr = model("rr");
  const TrajectorySpec circle = parse_trajectory_spec(*rr, "circle:cx=0.1,cy=-0.2, r = 0.3,f=2,offset=0");
  EXPECT_EQ(circle.offset, 0.0);
  const auto& c = std::get<CircleSpec>(circle.shape);
  EXPECT_EQ(c.cx, 0.1);
  EXPECT_EQ(c.cy, -0.2);
  EXPECT_EQ(c.r, 0.3);
  EXPECT_EQ(c.f, 2.0);

  const TrajectorySpec sine = parse_trajectory_spec(*rr, "sine:amp=0.1,f=2,bias=0.3");
  const auto& s = std::get<SineSpec>(sine.shape);
  EXPECT_EQ(s.amp, 0.1);
  EXPECT_EQ(s.f, 2.0);
  EXPECT_EQ(s.bias, 0.3);

  const TrajectorySpec quintic = parse_trajectory_spec(*rr, "quintic:delta=0.2,T=3");
  EXPECT_EQ(quintic.offset, 0.0);
  EXPECT_EQ(std::get<QuinticSpec>(quintic.shape).delta, 0.2);
  EXPECT_EQ(std::get<QuinticSpec>(quintic.shape).T, 3.0);
}

TEST(TrajectorySpec, PointPathsTakeTheirTargets) {
  const auto rr = model("rr");
  const TrajectorySpec circle = parse_trajectory_spec(*rr, "point:tip,circle:cx=0.3,cy=0.1,r=0.05");
  const auto& p = std::get<PointSpec>(circle.shape);
  EXPECT_EQ(p.point, "tip");
  EXPECT_EQ(p.target.kind, PointTarget::Kind::circle);
  ASSERT_EQ(p.target.centre.size(), 2);
  EXPECT_EQ(p.target.centre(0), 0.3);
  EXPECT_EQ(p.target.centre(1), 0.1);
  EXPECT_EQ(p.target.radius, 0.05);
  EXPECT_EQ(p.target.frequency, 1.0);
  EXPECT_EQ(circle.offset, 0.0);

  const TrajectorySpec line = parse_trajectory_spec(*rr, "point:tip,line:ax=0.3,ay=0,bx=0.4,by=0.1,T=2,offset=0.01");
  const auto& l = std::get<PointSpec>(line.shape);
  EXPECT_EQ(l.target.kind, PointTarget::Kind::line);
  EXPECT_EQ(l.target.a(0), 0.3);
  EXPECT_EQ(l.target.b(1), 0.1);
  EXPECT_EQ(l.target.duration, 2.0);
  EXPECT_EQ(line.offset, 0.01);

  const auto arm = model("spatial_arm");
  const TrajectorySpec in_space = parse_trajectory_spec(*arm, "point:tip,circle:cx=0.35,cy=0.15,cz=0.05,r=0.05");
  const auto& spatial = std::get<PointSpec>(in_space.shape);
  ASSERT_EQ(spatial.target.centre.size(), 3);
  EXPECT_EQ(spatial.target.centre(2), 0.05);
}

TEST(TrajectorySpec, BuiltTrajectoriesAreTheParsedOnes) {
  const auto rr = model("rr");
  const auto choice =
      mechgen::tools::make_trajectory(*rr, parse_trajectory_spec(*rr, "circle:cx=0.1,cy=-0.2,r=0.3,f=0.25"));
  EXPECT_EQ(choice.point, nullptr);
  EXPECT_EQ(choice.spec, "circle:cx=0.1,cy=-0.2,r=0.3,f=0.25");
  Eigen::VectorXd q(2), qd(2), qdd(2);
  choice.trajectory->evaluate(0.0, q, qd, qdd);  // centre + r (cos 0, sin 0)
  EXPECT_NEAR(q(0), 0.4, 1e-15);
  EXPECT_NEAR(q(1), -0.2, 1e-15);
  choice.trajectory->evaluate(1.0, q, qd, qdd);  // a quarter turn at 0.25 Hz
  EXPECT_NEAR(q(0), 0.1, 1e-15);
  EXPECT_NEAR(q(1), 0.1, 1e-15);

  const auto path =
      mechgen::tools::make_trajectory(*rr, parse_trajectory_spec(*rr, "point:tip,circle:cx=0.3,cy=0.1,r=0.05"));
  ASSERT_NE(path.point, nullptr);
  EXPECT_EQ(path.point->point_index(), mechgen::runtime::index_of(rr->point_names(), "tip"));
}

TEST(TrajectorySpec, BadSpecsSayWhatIsWrong) {
  const auto rr = model("rr");
  EXPECT_EQ(error_of(*rr, "spiral"),
            "unknown trajectory 'spiral' in --trajectory (trajectories: circle, sine, quintic, point)");
  EXPECT_EQ(error_of(*rr, "sine:amp=0.1,w=2"), "unknown key 'w' for --trajectory sine");
  EXPECT_EQ(error_of(*rr, "sine:"), "empty entry in --trajectory ''");
  EXPECT_EQ(error_of(*rr, "sine:amp"), "expected NAME=VALUE in --trajectory, got 'amp'");
  EXPECT_EQ(error_of(*rr, "sine:amp=x"), "value 'x' of 'amp' in --trajectory is not a number");
  EXPECT_EQ(error_of(*rr, "sine:amp=1,amp=2"), "duplicate 'amp' in --trajectory");
  EXPECT_EQ(error_of(*rr, "quintic:T=0"), "--trajectory quintic: T must be positive");
  EXPECT_EQ(error_of(*rr, "point:"),
            "--trajectory point: needs a point name (point:NAME,circle:... or point:NAME,line:...)");
  EXPECT_EQ(error_of(*rr, "point:elbow"), "unknown point 'elbow' in --trajectory for rr (points: tip)");
  EXPECT_EQ(error_of(*rr, "point:tip"),
            "--trajectory point:tip needs a path: point:tip,circle:... or point:tip,line:...");
  EXPECT_EQ(error_of(*rr, "point:tip,square:r=1"), "unknown point path 'square' in --trajectory (paths: circle, line)");
  EXPECT_EQ(error_of(*rr, "point:tip,circle:cx=0.3,cy=0.1"), "--trajectory point:tip,circle needs r");
  EXPECT_EQ(error_of(*rr, "point:tip,circle:cx=0.3,cy=0.1,cz=0,r=0.05"),
            "--trajectory point:tip,circle: 'cz' is for spatial mechanisms; rr is planar");
  EXPECT_EQ(error_of(*rr, "point:tip,circle:cx=0.3,cy=0.1,r=-1"),
            "--trajectory: PointPath circle: r must be finite and >= 0");
  EXPECT_EQ(error_of(*rr, "point:tip,circle:cx=0.3,cy=0.1,r=0.05,q=1"),
            "unknown key 'q' for --trajectory point:tip,circle");
  const auto arm = model("spatial_arm");
  EXPECT_EQ(error_of(*arm, "point:tip,line:ax=0.3,ay=0.1,az=0,bx=0.4,by=0"),
            "--trajectory point:tip,line needs bz: spatial_arm is spatial");
  // Out of reach (0.65 m from the shoulder): the path is followed over one period when built.
  const std::string unreachable = "point:tip,circle:cx=0.9,cy=0.1,cz=0,r=0.05";
  EXPECT_EQ(error_of(*arm, unreachable), "");
  const std::string built = error_of(*arm, unreachable, /*build=*/true);
  EXPECT_EQ(built.rfind("--trajectory " + unreachable +
                            ": singular posture: the Jacobian of point 'tip' with respect to q# is singular (rcond 0)",
                        0),
            0u)
      << built;
}

}  // namespace
