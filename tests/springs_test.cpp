// springs_test.cpp — springs in the description and in the model: the forces: section read (a
// subsystem's, a part's, the whole mechanism's), the springs' generalised forces against the
// numeric gradient of their energy written by hand, and balancing with spring stiffnesses and
// attachment points as unknowns.
#include "balancing.hpp"
#include "diagnostic.hpp"
#include "load_description.hpp"
#include "mechanism_model.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <fstream>
#include <random>
#include <sstream>
#include <string>
#include <vector>

namespace mechgen {
namespace {

using GiNaC::ex;

// A planar two-link arm with a spring from a ground point to its tip (free length L1), a
// torsion spring at the elbow, one between the two joint angles (written at the top level, so
// moved into the arm), and a spring between subsystems: from the elbow to a slider. No gravity:
// g is the springs' forces alone.
const char* const kPlanar = R"(mechanism: sprung
parameters: {l1: 0.3, l2: 0.25, m1: 1, m2: 0.8, J1: 0.01, J2: 0.008, gx: 0.1, gy: 0.4,
             k1: 120, L1: 0.07, k2: 3.5, r2: 0.3, k3: 40, L3: 0.2, ms: 0.5, k4: 2}
subsystems:
  arm:
    coordinates: [th1, th2]
    frames:
      B1: {parent: ground, angle: th1}
      B2: {parent: B1, angle: th2, origin: [l1, 0]}
    bodies:
      link1: {frame: B1, mass: m1, com: [l1/2, 0], inertia: J1}
      link2: {frame: B2, mass: m2, com: [l2/2, 0], inertia: J2}
    points:
      G: {frame: ground, at: [gx, gy]}
      elbow: {frame: B2}
      tip: {frame: B2, at: [l2, 0]}
    forces:
      lift: {type: spring, between: [G, tip], k: k1, L0: L1}
      knee: {type: torsion_spring, coordinate: th2, k: k2, rest_angle: r2}
  slider:
    coordinates: [x]
    frames:
      S: {parent: ground, offset: x}
    masses:
      M: {frame: S, mass: ms}
    points:
      P: {frame: S}
forces:
  tie: {type: spring, between: [arm.elbow, slider.P], k: k3, L0: L3}
  twist: {type: torsion_spring, between: [th1, th2], k: k4}
)";

// A spatial arm (yaw, then pitch at height h) with a spring from a ground point to its tip.
const char* const kSpatial = R"(mechanism: sprung3
dimensions: 3
parameters: {h: 0.2, l: 0.35, m: 1.2, gx: 0.1, gy: -0.05, gz: 0.5, k1: 80, L1: 0.1}
subsystems:
  arm:
    coordinates: [th1, th2]
    frames:
      B1: {parent: ground, axis: z, angle: th1}
      B2: {parent: B1, origin: [0, 0, h], axis: y, angle: th2}
    bodies:
      link: {frame: B2, mass: m, com: [l/2, 0, 0], inertia: {xx: 0.001, yy: 0.01, zz: 0.01}}
    points:
      G: {frame: ground, at: [gx, gy, gz]}
      tip: {frame: B2, at: [l, 0, 0]}
    forces:
      lift: {type: spring, between: [G, tip], k: k1, L0: L1}
)";

std::string spring_arm_text() {
  std::ifstream in(std::string(MECHGEN_SOURCE_DIR) + "/mechanisms/spring_arm_balanced.yaml");
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

// The parameters' defaults and the given coordinates, as a substitution.
GiNaC::exmap at_state(const MechanismModel& m, const std::vector<double>& q) {
  GiNaC::exmap values;
  for (const ModelParameter& p : m.parameters) values[p.symbol] = p.default_value;
  for (std::size_t k = 0; k < q.size(); ++k) values[m.coordinates[k].symbol] = q[k];
  return values;
}

double value(const ex& e, const GiNaC::exmap& at) {
  return GiNaC::ex_to<GiNaC::numeric>(GiNaC::evalf(e.subs(at))).to_double();
}

double parameter(const MechanismModel& m, const std::string& name) {
  for (const ModelParameter& p : m.parameters)
    if (p.name == name) return p.default_value.to_double();
  ADD_FAILURE() << "no parameter " << name;
  return 0;
}

// The gradient of f at q by the five-point stencil. Step 1e-3: the truncation error is
// h^4/30 f''''' (about 1e-13 for these energies of a few joules), the rounding eps |f| / h (1e-12).
std::vector<double> numeric_gradient(const std::function<double(const std::vector<double>&)>& f,
                                     const std::vector<double>& q) {
  const double h = 1e-3;
  std::vector<double> out;
  for (std::size_t k = 0; k < q.size(); ++k) {
    auto shifted = [&](double by) {
      std::vector<double> x = q;
      x[k] += by;
      return f(x);
    };
    out.push_back((8 * (shifted(h) - shifted(-h)) - (shifted(2 * h) - shifted(-2 * h))) / (12 * h));
  }
  return out;
}

double norm(double x, double y, double z = 0) { return std::sqrt(x * x + y * y + z * z); }

// ---- the format ------------------------------------------------------------------------

TEST(SpringsFormat, SubsystemAndTopLevelForces) {
  const Description d = parse_description(kPlanar, "sprung.yaml");
  const Subsystem& arm = d.subsystems[0];
  ASSERT_EQ(arm.forces.springs.size(), 1u);
  EXPECT_EQ(arm.forces.springs[0].point_a, "G");
  EXPECT_EQ(arm.forces.springs[0].point_b, "tip");
  EXPECT_EQ(arm.forces.springs[0].free_length.value, d.symbols.at("L1"));
  // The top-level torsion spring is between two coordinates of the arm: it is the arm's.
  ASSERT_EQ(arm.forces.torsion_springs.size(), 2u);
  EXPECT_EQ(arm.forces.torsion_springs[1].name, "twist");
  EXPECT_TRUE((arm.forces.torsion_springs[1].angle.value - (d.symbols.at("th2") - d.symbols.at("th1")))
                  .expand()
                  .is_zero());
  EXPECT_TRUE(arm.forces.torsion_springs[0].stiffness.value.is_equal(d.symbols.at("k2")));
  // The spring between subsystems stays the mechanism's, with qualified point names.
  ASSERT_EQ(d.forces.springs.size(), 1u);
  EXPECT_EQ(d.forces.springs[0].point_a, "arm.elbow");
  EXPECT_EQ(d.forces.springs[0].point_b, "slider.P");
  EXPECT_TRUE(d.forces.torsion_springs.empty());
  EXPECT_TRUE(d.subsystems[1].forces.empty());
}

TEST(SpringsFormat, PartForcesUseTheInstanceNames) {
  const std::string text = R"(mechanism: legs
parameters: {l: 0.2, m: 1, J: 0.01, k: 5, k_other: 7}
parts:
  leg:
    coordinates: [th]
    frames: {B: {parent: ground, angle: th}}
    bodies: {link: {frame: B, mass: m, com: [l, 0], inertia: J}}
    points: {A: {frame: ground, at: [0, l]}, P: {frame: B, at: [l, 0]}}
    forces:
      hinge: {type: torsion_spring, coordinate: th, k: k, rest_angle: 0.5}
      pull: {type: spring, between: [A, P], k: k}
subsystems:
  left: {part: leg, coordinates: {th: th1}}
  right: {part: leg, coordinates: {th: th2}, parameters: {k: k_other}}
)";
  const Description d = parse_description(text, "legs.yaml");
  const TorsionSpring& right = d.subsystems[1].forces.torsion_springs.at(0);
  EXPECT_EQ(right.coordinates, std::vector<std::string>{"th2"});
  EXPECT_TRUE(right.angle.value.is_equal(d.symbols.at("th2")));
  EXPECT_TRUE(right.stiffness.value.is_equal(d.symbols.at("k_other")));
  EXPECT_TRUE(d.subsystems[0].forces.springs.at(0).stiffness.value.is_equal(d.symbols.at("k")));
  EXPECT_EQ(right.rest_angle.value, ex(GiNaC::numeric(1, 2)));
}

TEST(SpringsFormat, FreeLengthAndRestAngleDefaultToZero) {
  const Description d = parse_description(spring_arm_text(), "spring_arm_balanced.yaml");
  const Spring& s = d.subsystems[0].forces.springs.at(0);
  EXPECT_TRUE(s.free_length.value.is_zero());
  const std::string text = R"(mechanism: t
parameters: {k: 2}
subsystems:
  a:
    coordinates: [q]
    frames: {B: {parent: ground, angle: q}}
    bodies: {b: {frame: B, mass: 1, inertia: 1}}
    forces: {t: {type: torsion_spring, coordinate: q, k: k}}
)";
  EXPECT_TRUE(parse_description(text, "t.yaml").subsystems[0].forces.torsion_springs.at(0).rest_angle.value.is_zero());
}

// ---- the derivation ----------------------------------------------------------------------

// The planar mechanism's spring energy by hand: 1/2 k (|a - b| - L0)^2 and 1/2 k (angle - rest)^2.
double planar_energy(const MechanismModel& m, const std::vector<double>& q) {
  auto p = [&](const char* name) { return parameter(m, name); };
  const double th1 = q[0], th2 = q[1], x = q[2];
  const double ex_ = p("l1") * std::cos(th1), ey = p("l1") * std::sin(th1);
  const double tx = ex_ + p("l2") * std::cos(th1 + th2), ty = ey + p("l2") * std::sin(th1 + th2);
  const double lift = norm(tx - p("gx"), ty - p("gy")) - p("L1");
  const double tie = norm(ex_ - x, ey) - p("L3");
  return p("k1") * lift * lift / 2 + p("k2") * (th2 - p("r2")) * (th2 - p("r2")) / 2 +
         p("k3") * tie * tie / 2 + p("k4") * (th2 - th1) * (th2 - th1) / 2;
}

double spatial_energy(const MechanismModel& m, const std::vector<double>& q) {
  auto p = [&](const char* name) { return parameter(m, name); };
  const double l = p("l");
  const double tx = l * std::cos(q[1]) * std::cos(q[0]), ty = l * std::cos(q[1]) * std::sin(q[0]);
  const double tz = p("h") - l * std::sin(q[1]);
  const double lift = norm(tx - p("gx"), ty - p("gy"), tz - p("gz")) - p("L1");
  return p("k1") * lift * lift / 2;
}

// g, its evaluation form (a serial subsystem's by recursion, with the springs added) and g#
// against the numeric gradient of the hand energy, at random states. Tolerance 1e-9 relative to
// the largest force: the stencil's error (above) is below 1e-11 of these forces of ~10 N.
void expect_spring_forces(const MechanismModel& m,
                          const std::function<double(const MechanismModel&, const std::vector<double>&)>& energy) {
  std::mt19937 rng(15);
  std::uniform_real_distribution<double> angle(-3, 3), length(-0.4, 0.4);
  for (int n = 0; n < 20; ++n) {
    std::vector<double> q;
    for (const ModelCoordinate& c : m.coordinates) q.push_back(c.unit == "m" ? length(rng) : angle(rng));
    const std::vector<double> hand =
        numeric_gradient([&](const std::vector<double>& x) { return energy(m, x); }, q);
    double scale = 0;
    for (double f : hand) scale = std::max(scale, std::abs(f));
    const GiNaC::exmap at = at_state(m, q);
    for (std::size_t k = 0; k < q.size(); ++k) {
      EXPECT_NEAR(value(m.g(k, 0), at), hand[k], 1e-9 * scale) << "g, coordinate " << k << ", state " << n;
      EXPECT_NEAR(value(m.evaluation.g(k, 0), at), hand[k], 1e-9 * scale) << "evaluated g, " << k;
      EXPECT_NEAR(value(m.gr(k, 0), at), hand[k], 1e-9 * scale) << "g#, " << k;  // no constraints: C = I
    }
  }
}

TEST(SpringForces, PlanarAgainstTheGradientOfTheirEnergy) {
  const MechanismModel m = derive_mechanism(parse_description(kPlanar, "sprung.yaml"));
  ASSERT_EQ(m.coordinates.size(), 3u);
  ASSERT_EQ(m.Ep_between.size(), 1u);  // the tie between the arm and the slider
  expect_spring_forces(m, planar_energy);
}

TEST(SpringForces, SpatialAgainstTheGradientOfTheirEnergy) {
  const MechanismModel m = derive_mechanism(parse_description(kSpatial, "sprung3.yaml"));
  expect_spring_forces(m, spatial_energy);
}

// The subsystem's p-space g = Gamma^T dEp/dq carries the springs too: through Psi^T C^T it is g#.
TEST(SpringForces, SubsystemPotentialEnergyHasTheSprings) {
  const MechanismModel m = derive_mechanism(parse_description(kPlanar, "sprung.yaml"));
  const SubsystemModel& arm = m.subsystems[0];
  const std::vector<double> q{0.4, -1.1, 0.2};
  const GiNaC::exmap at = at_state(m, q);
  // The arm's own springs: every spring but the tie, whose energy is the mechanism's.
  const double tie_free = planar_energy(m, q) - value(m.Ep_between[0], at);
  EXPECT_NEAR(value(arm.Ep_springs, at), tie_free, 1e-12 * std::abs(tie_free));
  EXPECT_NEAR(value(arm.Ep_joint, at), tie_free, 1e-12 * std::abs(tie_free));  // no gravity
}

// ---- balancing ---------------------------------------------------------------------------

TEST(SpringBalancing, OneLinkArmStiffness) {
  const MechanismModel m = derive_mechanism(parse_description(spring_arm_text(), "spring_arm_balanced.yaml"));
  const BalancedMechanism b = balance_mechanism(m);
  ASSERT_EQ(b.solution.closed_forms.size(), 1u);
  auto sym = [&](const std::string& name) {
    for (const ModelParameter& p : m.parameters)
      if (p.name == name) return ex(p.symbol);
    return ex(0);
  };
  // k a b = m g l.
  EXPECT_TRUE((b.solution.closed_forms[0] - sym("g") * sym("m") * sym("l") / (sym("a") * sym("b"))).normal().is_zero());
  EXPECT_TRUE(b.model.gr(0, 0).is_zero());
  EXPECT_TRUE(b.model.evaluation.gr(0, 0).is_zero());
  EXPECT_EQ(b.solution.gravity_vanishes, std::optional<bool>(true));
  // The unbalanced model's g# is not zero at the default k: the balancing made it so.
  EXPECT_GT(std::abs(value(m.gr(0, 0), at_state(m, {0.3}))), 0.1);
}

TEST(SpringBalancing, AttachmentPointAsUnknown) {
  std::string text = spring_arm_text();
  text.replace(text.find("balance: [k]"), 12, "balance: [b]");
  const MechanismModel m = derive_mechanism(parse_description(text, "spring_arm_b.yaml"));
  const BalancedMechanism b = balance_mechanism(m);
  const GiNaC::exmap at = at_state(m, {});
  // b = m g l / (k a) = 1.5 * 9.81 * 0.2 / (150 * 0.1).
  EXPECT_NEAR(value(b.solution.closed_forms.at(0), at), 1.5 * 9.81 * 0.2 / (150 * 0.1), 1e-12);
  EXPECT_TRUE(b.model.gr(0, 0).is_zero());
}

TEST(SpringBalancing, OffAxisAttachmentCannotBalance) {
  std::string text = spring_arm_text();
  text.replace(text.find("P: {frame: B, at: [b, 0]}"), 25, "P: {frame: B, at: [b, a]}");
  const MechanismModel m = derive_mechanism(parse_description(text, "spring_arm_off.yaml"));
  try {
    balance_mechanism(m);
    FAIL() << "balanced a spring off the link's axis";
  } catch (const DescriptionError& e) {
    // cos(th) asks k a^2 = 0, so k = 0, and then gravity's sin(th) term is left: that is named.
    const std::string message = e.what();
    EXPECT_NE(message.find("the condition 2.0*g*m*l = 0 (the coefficient of sin(th) in the potential energy"),
              std::string::npos)
        << message;
  }
}


// Two one-link arms side by side, each held by a zero-free-length spring; the first arm's spring
// is written between subsystems (its fixed end is a ground point of the second), so its energy is
// the mechanism's (Ep_between), not a subsystem's.
const char* const kTwoArms = R"(mechanism: two_arms
parameters: {m: 1.5, l: 0.2, J: 0.02, a: 0.1, b: 0.15, k1: 100, k2: 100, g: 9.81, d: 0.5}
gravity: [0, -g]
subsystems:
  one:
    coordinates: [th1]
    frames: {B: {parent: ground, angle: th1}}
    bodies: {link: {frame: B, mass: m, com: [l, 0], inertia: J}}
    points: {P: {frame: B, at: [b, 0]}}
  two:
    coordinates: [th2]
    frames: {B: {parent: ground, angle: th2, origin: [d, 0]}}
    bodies: {link: {frame: B, mass: m, com: [l, 0], inertia: J}}
    points: {A: {frame: ground, at: [0, a]}, A2: {frame: ground, at: [d, a]}, Q: {frame: B, at: [b, 0]}}
    forces: {own: {type: spring, between: [A2, Q], k: k2}}
forces:
  across: {type: spring, between: [one.P, two.A], k: k1}
BALANCE
)";

std::vector<double> balanced_values(const std::string& balance) {
  std::string text = kTwoArms;
  text.replace(text.find("BALANCE"), 7, balance);
  const MechanismModel m = derive_mechanism(parse_description(text, "two_arms.yaml"));
  EXPECT_EQ(m.Ep_between.size(), 1u);
  const BalancedMechanism b = balance_mechanism(m);
  std::vector<double> out;
  for (const ex& k : b.solution.closed_forms) out.push_back(value(k, at_state(m, {})));
  return out;
}

TEST(SpringBalancing, SpringsBetweenSubsystemsAreBalancedToo) {
  const double k = 1.5 * 9.81 * 0.2 / (0.1 * 0.15);  // m g l / (a b)
  const std::vector<double> both = balanced_values("balance: [k1, k2]");
  ASSERT_EQ(both.size(), 2u);
  EXPECT_NEAR(both[0], k, 1e-12 * k);
  EXPECT_NEAR(both[1], k, 1e-12 * k);
  // Balancing the first arm alone: the spring between subsystems depends on its coordinate only.
  const std::vector<double> one = balanced_values("balance: {unknowns: [k1], subsystems: [one]}");
  ASSERT_EQ(one.size(), 1u);
  EXPECT_NEAR(one[0], k, 1e-12 * k);
}

// The spring-balanced five-bar: with the solved stiffnesses put in, gravity's and the springs'
// energy together is the same in every closed posture. Postures by hand: leg 1's angles chosen
// near the assembly guess, the effector at its tip, leg 2 by the law of cosines (elbow as
// assembled). Tolerance 1e-12 relative to the energy's largest term, the weight's m g l ~ 2 J.
TEST(SpringBalancing, FiveBarEnergyIsConstantOnTheClosedChain) {
  const MechanismModel m =
      derive_mechanism(load_description(std::string(MECHGEN_SOURCE_DIR) + "/mechanisms/five_bar_springs.yaml"));
  const BalancedMechanism b = balance_mechanism(m);
  for (unsigned i = 0; i < b.model.gr.rows(); ++i) EXPECT_TRUE(b.model.gr(i, 0).is_zero());
  GiNaC::exmap put_in;
  for (std::size_t i = 0; i < b.solution.unknowns.size(); ++i)
    put_in[b.solution.unknowns[i].symbol] = b.solution.closed_forms[i];
  const ex energy = balanced_potential_energy(m, b.solution).subs(put_in);
  auto p = [&](const char* name) { return parameter(m, name); };
  const double l1 = p("l1"), l2 = p("l2"), half = p("d") / 2;
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> step(-0.3, 0.3);
  double first = 0, largest_gap = 0;
  for (int n = 0; n < 30; ++n) {
    const double th11 = 2.135 + step(rng), th12 = -1.772 + step(rng);
    const double x = -half + l1 * std::cos(th11) + l2 * std::cos(th11 + th12);
    const double y = l1 * std::sin(th11) + l2 * std::sin(th11 + th12);
    const double rx = x - half, ry = y;
    const double th22 = std::acos((rx * rx + ry * ry - l1 * l1 - l2 * l2) / (2 * l1 * l2));
    const double th21 = std::atan2(ry, rx) - std::atan2(l2 * std::sin(th22), l1 + l2 * std::cos(th22));
    const double e = value(energy, at_state(m, {x, y, th11, th12, th21, th22}));
    if (n == 0) first = e;
    largest_gap = std::max(largest_gap, std::abs(e - first));
  }
  EXPECT_LE(largest_gap, 1e-12 * p("m2") * p("g") * l1);
  // Every stiffness positive: the springs are real ones.
  for (const ex& k : b.solution.closed_forms) EXPECT_GT(value(k, at_state(m, {})), 0);
}

}  // namespace
}  // namespace mechgen
