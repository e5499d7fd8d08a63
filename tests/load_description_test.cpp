// load_description_test.cpp — the description loader and the expression parser: a good
// description read into the data model, and the bad-description catalogue of tests/data/bad/
// (each file states its expected error on its first line: `# expect: LINE:COL: error: ...`).
#include "load_description.hpp"

#include <gtest/gtest.h>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <thread>

#include "cpp_names.hpp"
#include "expression_parser.hpp"
#include "message_text.hpp"

namespace mechgen {
namespace {

namespace fs = std::filesystem;

// The paper's two-link arm, frames written child-first, plus a point mass and a prismatic frame.
const char* const kRr = R"(mechanism: rr
summary: Two-link planar arm
parameters:
  l1: 0.25
  l2: 0.2
  lg1: 0.10
  lg2: 0.12
  m1: 1.0
  m2: 0.8
  Jz1: 0.006
  Jz2: 0.005
  M1: 0.5
  L1: 0.3
  g: 9.81
  phi0: pi/2
gravity: [0, -g]
subsystems:
  arm:
    coordinates: [th1, th2, s]
    speeds: {w1: th1', w2: th1' + th2', v: s'}
    frames:
      B2: {parent: B1, angle: th2, origin: [l1, 0]}
      S:  {parent: B2, offset: s, direction: [1, 1]}
      B1: {parent: ground, angle: th1, origin: [0, 0]}
    bodies:
      link1: {frame: B1, mass: m1, com: [lg1, 0], inertia: Jz1}
      link2: {frame: B2, mass: m2, inertia: Jz2}
    masses:
      M1: {frame: B1, mass: M1, at: [L1, 0]}
    points:
      tip: {frame: B2, at: [l2, 0]}
actuators: {tau1: th1, tau2: th2}
)";

// Writes `text` to a fresh file in the temporary folder and returns its path.
std::string write_temp(const std::string& name, const std::string& text) {
  // One folder per process: ctest runs the tests of this file in parallel processes.
  fs::path dir = fs::temp_directory_path() /
                 ("mechgen_load_description_test." + std::to_string(::getpid()));
  fs::create_directories(dir);
  fs::path path = dir / name;
  std::ofstream(path, std::ios::binary) << text;
  return path.string();
}

const Frame& frame(const Subsystem& s, const std::string& name) {
  auto it = std::find_if(s.frames.begin(), s.frames.end(),
                         [&](const Frame& f) { return f.name == name; });
  EXPECT_NE(it, s.frames.end()) << name;
  return *it;
}

std::size_t frame_index(const Subsystem& s, const std::string& name) {
  return static_cast<std::size_t>(&frame(s, name) - s.frames.data());
}

bool same(const GiNaC::ex& a, const GiNaC::ex& b) { return (a - b).expand().normal().is_zero(); }

// ---- the good case -----------------------------------------------------------------------

class GoodDescription : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    d_ = new Description(load_description(write_temp("rr.yaml", kRr)));
  }
  static void TearDownTestSuite() { delete d_; }
  static const Description& d() { return *d_; }
  static GiNaC::ex sym(const std::string& name) { return d_->symbols.at(name); }

 private:
  static Description* d_;
};
Description* GoodDescription::d_ = nullptr;

TEST_F(GoodDescription, TopLevel) {
  EXPECT_EQ(d().name, "rr");
  EXPECT_EQ(d().summary, "Two-link planar arm");
  EXPECT_TRUE(d().planar);
  ASSERT_EQ(d().parameters.size(), 12u);
  EXPECT_EQ(d().parameters[0].name, "l1");
  EXPECT_EQ(d().parameters[0].mark.line, 4);
  EXPECT_EQ(d().parameters[0].mark.column, 3);
  ASSERT_EQ(d().subsystems.size(), 1u);
  ASSERT_EQ(d().actuators.size(), 2u);
  EXPECT_EQ(d().actuators[1].name, "tau2");
  EXPECT_EQ(d().actuators[1].coordinate, "th2");
  EXPECT_EQ(d().independent, (std::vector<std::string>{"th1", "th2", "s"}));
}

TEST_F(GoodDescription, DecimalsAreExactFractions) {
  const GiNaC::numeric& l1 = d().parameters[0].default_value;
  EXPECT_TRUE(l1.is_rational());
  EXPECT_EQ(l1, GiNaC::numeric(1, 4));
  EXPECT_EQ(d().parameters[10].default_value, GiNaC::numeric(981, 100));  // g
  // A default that is not rational is evaluated.
  EXPECT_NEAR(d().parameters[11].default_value.to_double(), 1.5707963267948966, 1e-15);
}

TEST_F(GoodDescription, SymbolTable) {
  EXPECT_TRUE(sym("pi").is_equal(GiNaC::Pi));
  for (const char* name : {"l1", "g", "th1", "th2", "s"})
    EXPECT_TRUE(d().symbols.count(name)) << name;
  const Coordinate& th1 = d().subsystems[0].coordinates[0];
  EXPECT_EQ(th1.symbol.get_name(), "th1");
  EXPECT_EQ(th1.rate.get_name(), "th1'");
  EXPECT_EQ(th1.acceleration.get_name(), "th1''");
  EXPECT_FALSE(th1.symbol.is_equal(th1.rate));
  EXPECT_FALSE(th1.rate.is_equal(th1.acceleration));
  EXPECT_TRUE(sym("th1").is_equal(th1.symbol));
  EXPECT_TRUE(sym("l1").is_equal(d().parameters[0].symbol));
}

TEST_F(GoodDescription, Gravity) {
  EXPECT_TRUE(d().gravity.x.value.is_zero());
  EXPECT_TRUE(same(d().gravity.y.value, -sym("g")));
  EXPECT_TRUE(d().gravity.z.value.is_zero());
  EXPECT_EQ(d().gravity.y.mark.line, 16);
  EXPECT_EQ(d().gravity.y.mark.column, 14);
}

TEST_F(GoodDescription, SpeedsAreLinearInTheRates) {
  const Subsystem& arm = d().subsystems[0];
  ASSERT_EQ(arm.speeds.size(), 3u);
  EXPECT_EQ(arm.speeds[1].name, "w2");
  const auto& c = arm.coordinates;
  EXPECT_TRUE(same(arm.speeds[1].definition.value, c[0].rate + c[1].rate));
  for (const Speed& sp : arm.speeds)
    for (const Coordinate& a : c)
      for (const Coordinate& b : c) {
        EXPECT_TRUE(sp.definition.value.diff(a.rate).diff(b.rate).is_zero());
      }
}

TEST_F(GoodDescription, FramesParentsFirstEvenWhenWrittenChildFirst) {
  const Subsystem& arm = d().subsystems[0];
  ASSERT_EQ(arm.frames.size(), 3u);
  EXPECT_LT(frame_index(arm, "B1"), frame_index(arm, "B2"));
  EXPECT_LT(frame_index(arm, "B2"), frame_index(arm, "S"));
  for (std::size_t i = 0; i < arm.frames.size(); ++i) {
    if (arm.frames[i].parent != "ground") {
      EXPECT_LT(frame_index(arm, arm.frames[i].parent), i);
    }
  }
}

TEST_F(GoodDescription, FrameFields) {
  const Subsystem& arm = d().subsystems[0];
  const Frame& b2 = frame(arm, "B2");
  EXPECT_EQ(b2.parent, "B1");
  ASSERT_TRUE(b2.angle);
  EXPECT_TRUE(b2.angle->value.is_equal(sym("th2")));
  EXPECT_TRUE(b2.origin.x.value.is_equal(sym("l1")));
  EXPECT_TRUE(b2.origin.z.value.is_zero());
  EXPECT_FALSE(b2.offset);
  // Defaults: rotation about z, direction x.
  EXPECT_TRUE(b2.axis.x.value.is_zero() && b2.axis.y.value.is_zero() && b2.axis.z.value == 1);
  EXPECT_TRUE(b2.direction.x.value == 1 && b2.direction.y.value.is_zero());
  // A prismatic frame: its numeric direction is normalised exactly.
  const Frame& s = frame(arm, "S");
  EXPECT_FALSE(s.angle);
  ASSERT_TRUE(s.offset);
  EXPECT_TRUE(s.offset->value.is_equal(sym("s")));
  EXPECT_TRUE(same(s.direction.x.value, GiNaC::sqrt(GiNaC::ex(2)) / 2));
  EXPECT_TRUE(same(s.direction.y.value, GiNaC::sqrt(GiNaC::ex(2)) / 2));
}

TEST_F(GoodDescription, BodiesMassesPoints) {
  const Subsystem& arm = d().subsystems[0];
  ASSERT_EQ(arm.bodies.size(), 2u);
  const RigidBody& link1 = arm.bodies[0];
  EXPECT_EQ(link1.frame, "B1");
  EXPECT_TRUE(link1.mass.value.is_equal(sym("m1")));
  EXPECT_TRUE(link1.com.x.value.is_equal(sym("lg1")));
  EXPECT_TRUE(link1.inertia.value.is_equal(sym("Jz1")));
  EXPECT_EQ(link1.mark.line, 26);
  EXPECT_EQ(link1.mark.column, 7);
  EXPECT_EQ(link1.com.x.mark.column, 42);
  const RigidBody& link2 = arm.bodies[1];  // com defaults to the frame's origin
  EXPECT_TRUE(link2.com.x.value.is_zero() && link2.com.y.value.is_zero());
  ASSERT_EQ(arm.masses.size(), 1u);
  EXPECT_EQ(arm.masses[0].name, "M1");
  EXPECT_TRUE(arm.masses[0].mass.value.is_equal(sym("M1")));
  EXPECT_TRUE(arm.masses[0].at.x.value.is_equal(sym("L1")));
  ASSERT_EQ(arm.points.size(), 1u);
  EXPECT_EQ(arm.points[0].frame, "B2");
  EXPECT_TRUE(arm.points[0].at.x.value.is_equal(sym("l2")));
}

TEST(LoadDescription, ReadsTheSameFromMemory) {
  Description d = parse_description(kRr, "memory.yaml");
  EXPECT_EQ(d.file, "memory.yaml");
  EXPECT_EQ(d.subsystems[0].bodies[0].mark.file, "memory.yaml");
}

TEST(LoadDescription, FileThatCannotBeOpened) {
  const std::string path = "/nonexistent/folder/rr.yaml";
  try {
    load_description(path);
    FAIL() << "no error";
  } catch (const DescriptionError& e) {
    EXPECT_EQ(e.formatted(), path + ": error: cannot open the file: No such file or directory");
  }
}

// Columns inside a scalar are exact only when it is written verbatim; a folded or block
// scalar's errors point at the scalar itself.
TEST(LoadDescription, ErrorsInFoldedScalarsPointAtTheScalar) {
  const std::string text =
      "mechanism: m\nsubsystems:\n  a:\n    coordinates: [q]\n    frames:\n"
      "      F:\n        parent: ground\n        angle: |\n          q + bad\n";
  try {
    parse_description(text, "f.yaml");
    FAIL() << "no error";
  } catch (const DescriptionError& e) {
    EXPECT_EQ(e.formatted(), "f.yaml:8:16: error: unknown symbol 'bad' in expression");
  }
}

// ---- closed chains, parts and instances ---------------------------------------------------

// Two instances of an included arm part placed at two bases, an inline part, couplings, a
// free-form constraint and an assembly guess.
class FiveBarLike : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    d_ = new Description(
        load_description((fs::path(MECHGEN_TEST_DATA_DIR) / "five_bar_like.yaml").string()));
  }
  static void TearDownTestSuite() { delete d_; }
  static const Description& d() { return *d_; }
  static GiNaC::ex sym(const std::string& name) { return d_->symbols.at(name); }
  static const Subsystem& sub(const std::string& name) {
    for (const Subsystem& s : d_->subsystems)
      if (s.name == name) return s;
    throw std::runtime_error("no subsystem " + name);
  }
  static const Point& point(const Subsystem& s, const std::string& name) {
    for (const Point& p : s.points)
      if (p.name == name) return p;
    throw std::runtime_error("no point " + name);
  }

 private:
  static Description* d_;
};
Description* FiveBarLike::d_ = nullptr;

std::vector<std::string> names_of(const Subsystem& s) {
  std::vector<std::string> names;
  for (const Coordinate& c : s.coordinates) names.push_back(c.name);
  return names;
}

TEST_F(FiveBarLike, InstancesAreOrdinarySubsystemsWithRenamedCoordinates) {
  ASSERT_EQ(d().subsystems.size(), 4u);
  EXPECT_EQ(d().subsystems[1].name, "leg1");
  EXPECT_EQ(names_of(sub("leg1")), (std::vector<std::string>{"th11", "th12"}));
  // Renames may be written in any order: the part's order is kept.
  EXPECT_EQ(names_of(sub("leg2")), (std::vector<std::string>{"th21", "th22"}));
  EXPECT_EQ(names_of(sub("rail")), (std::vector<std::string>{"s"}));  // not renamed
  const Coordinate& th11 = sub("leg1").coordinates[0];
  EXPECT_EQ(th11.symbol.get_name(), "th11");
  EXPECT_EQ(th11.rate.get_name(), "th11'");
  EXPECT_TRUE(sym("th11").is_equal(th11.symbol));
  EXPECT_TRUE(sym("th11'").is_equal(th11.rate));
  EXPECT_FALSE(d().symbols.count("th1"));  // the part's own names are not the mechanism's
  // Coordinates are marked where the instance names them (the main file).
  EXPECT_EQ(th11.mark.file, d().file);
  EXPECT_EQ(th11.mark.line, 31);
  EXPECT_EQ(sub("rail").coordinates[0].mark.line, 41);  // kept name: the instance's key
}

TEST_F(FiveBarLike, PartExpressionsUseTheInstanceSymbols) {
  const Subsystem& leg1 = sub("leg1");
  const Frame& b1 = frame(leg1, "B1");
  ASSERT_TRUE(b1.angle);
  EXPECT_TRUE(b1.angle->value.is_equal(sym("th11")));
  const Frame& b2 = frame(leg1, "B2");
  EXPECT_TRUE(b2.angle->value.is_equal(sym("th12")));
  EXPECT_TRUE(b2.origin.x.value.is_equal(sym("l1")));  // unmapped: the mechanism's l1
  // Marks of the part's expressions point into the part's file.
  const fs::path part = fs::path(MECHGEN_TEST_DATA_DIR) / "parts/arm.yaml";
  EXPECT_EQ(b2.angle->mark.file, part.string());
  EXPECT_EQ(b2.angle->mark.line, 5);
  EXPECT_EQ(b2.angle->mark.column, 27);
  ASSERT_EQ(leg1.bodies.size(), 2u);
  EXPECT_TRUE(leg1.bodies[1].mass.value.is_equal(sym("m_leg")));  // parameters: {m2: m_leg}
  EXPECT_TRUE(leg1.bodies[0].mass.value.is_equal(sym("m1")));
  const Subsystem& leg2 = sub("leg2");
  EXPECT_TRUE(same(leg2.bodies[1].mass.value, 2 * sym("m_leg")));
  EXPECT_TRUE(same(frame(leg2, "B2").origin.x.value, sym("l1") + GiNaC::numeric(1, 100)));
  EXPECT_TRUE(frame(leg2, "B1").angle->value.is_equal(sym("th21")));
  // The inline part's free symbol w, mapped to an expression.
  EXPECT_TRUE(same(point(sub("rail"), "end").at.x.value, 2 * sym("d")));
  EXPECT_TRUE(frame(sub("rail"), "S").offset->value.is_equal(sym("s")));
}

TEST_F(FiveBarLike, SpeedsArePrefixedWithTheInstance) {
  const Subsystem& leg2 = sub("leg2");
  ASSERT_EQ(leg2.speeds.size(), 2u);
  EXPECT_EQ(leg2.speeds[0].name, "leg2_w1");
  EXPECT_EQ(leg2.speeds[1].name, "leg2_w2");
  EXPECT_TRUE(same(leg2.speeds[1].definition.value, sym("th21'") + sym("th22'")));
  EXPECT_EQ(sub("leg1").speeds[0].name, "leg1_w1");
  EXPECT_TRUE(sub("rail").speeds.empty());
}

TEST_F(FiveBarLike, BaseFramePlacesThePartsGround) {
  const Subsystem& leg1 = sub("leg1");
  ASSERT_EQ(leg1.frames.size(), 3u);
  const Frame& base = leg1.frames[0];  // first: the parents-first order holds
  EXPECT_EQ(base.name, "base");
  EXPECT_EQ(base.parent, "ground");
  EXPECT_TRUE(same(base.origin.x.value, -sym("d") / 2));
  EXPECT_TRUE(base.origin.y.value.is_zero());
  EXPECT_FALSE(base.angle);
  EXPECT_FALSE(base.offset);
  EXPECT_EQ(frame(leg1, "B1").parent, "base");
  EXPECT_EQ(frame(leg1, "B2").parent, "B1");
  EXPECT_EQ(point(leg1, "pivot").frame, "base");  // the part's ground is the base
  const Frame& base2 = sub("leg2").frames[0];
  ASSERT_TRUE(base2.angle);
  EXPECT_TRUE(base2.angle->value.is_equal(GiNaC::Pi / 6));
  EXPECT_TRUE(same(base2.origin.x.value, sym("d") / 2));
  // Without base: the part's frames hang from the mechanism's ground.
  EXPECT_EQ(frame(sub("rail"), "S").parent, "ground");
}

TEST_F(FiveBarLike, InstancePointsAreAdded) {
  const Subsystem& leg2 = sub("leg2");
  ASSERT_EQ(leg2.points.size(), 3u);
  const Point& mid = point(leg2, "mid");
  EXPECT_EQ(mid.frame, "B1");
  EXPECT_TRUE(same(mid.at.x.value, sym("l1") / 2));  // the mechanism's l1, not the mapped one
  EXPECT_EQ(mid.mark.file, d().file);
}

TEST_F(FiveBarLike, CouplingsConstraintsIndependentAssembly) {
  ASSERT_EQ(d().couplings.size(), 2u);
  EXPECT_EQ(d().couplings[0].point_a, "leg1.tip");
  EXPECT_EQ(d().couplings[0].point_b, "effector.P");
  EXPECT_EQ(d().couplings[1].point_a, "leg2.tip");
  EXPECT_EQ(d().couplings[1].mark.line, 46);
  EXPECT_EQ(d().couplings[1].mark.column, 5);
  ASSERT_EQ(d().constraints.size(), 1u);
  EXPECT_TRUE(same(d().constraints[0].value, sym("s") - sym("x")));
  EXPECT_EQ(d().independent, (std::vector<std::string>{"x", "y"}));
  ASSERT_EQ(d().assembly.size(), 7u);
  EXPECT_TRUE(d().assembly.at("x").value.is_zero());
  EXPECT_TRUE(d().assembly.at("y").value.is_equal(GiNaC::numeric(3, 10)));  // exact
  EXPECT_TRUE(d().assembly.at("th11").value.is_equal(GiNaC::numeric(2135, 1000)));
  // Parameters take their defaults: -d*8.86 = -1.772, exactly.
  EXPECT_TRUE(d().assembly.at("th12").value.is_equal(GiNaC::numeric(-1772, 1000)));
  // Not rational: evaluated.
  const GiNaC::ex& th21 = d().assembly.at("th21").value;
  ASSERT_TRUE(GiNaC::is_a<GiNaC::numeric>(th21));
  EXPECT_NEAR(GiNaC::ex_to<GiNaC::numeric>(th21).to_double(), 1.0471975511965976, 1e-15);
  EXPECT_EQ(d().assembly.at("y").mark.line, 52);
}

// Every mechanism of the project loads (the lead generates kernels from them).
TEST(Mechanisms, EveryDescriptionLoads) {
  std::vector<fs::path> files;
  for (const auto& e : fs::directory_iterator(fs::path(MECHGEN_SOURCE_DIR) / "mechanisms"))
    if (e.path().extension() == ".yaml") files.push_back(e.path());
  std::sort(files.begin(), files.end());
  EXPECT_GE(files.size(), 4u);
  for (const auto& path : files) {
    try {
      Description d = load_description(path.string());
      EXPECT_EQ(d.name, path.stem().string());
    } catch (const DescriptionError& e) {
      ADD_FAILURE() << e.formatted();
    }
  }
}

TEST(Mechanisms, FiveBar) {
  Description d =
      load_description((fs::path(MECHGEN_SOURCE_DIR) / "mechanisms/five_bar.yaml").string());
  ASSERT_EQ(d.subsystems.size(), 3u);
  EXPECT_EQ(names_of(d.subsystems[1]), (std::vector<std::string>{"th11", "th12"}));
  EXPECT_EQ(names_of(d.subsystems[2]), (std::vector<std::string>{"th21", "th22"}));
  EXPECT_EQ(d.subsystems[1].frames[0].name, "base");
  EXPECT_TRUE(d.subsystems[1].speeds.empty());
  EXPECT_EQ(d.couplings.size(), 2u);
  EXPECT_EQ(d.independent, (std::vector<std::string>{"x", "y"}));
  EXPECT_EQ(d.assembly.size(), 6u);
  ASSERT_EQ(d.actuators.size(), 2u);
  EXPECT_EQ(d.actuators[1].coordinate, "th21");
}

TEST(Mechanisms, RrMasses) {
  Description d =
      load_description((fs::path(MECHGEN_SOURCE_DIR) / "mechanisms/rr_masses.yaml").string());
  ASSERT_EQ(d.subsystems.size(), 3u);
  const Subsystem& arm = d.subsystems[0];
  EXPECT_EQ(names_of(arm), (std::vector<std::string>{"th1", "th2"}));
  ASSERT_EQ(arm.points.size(), 3u);  // tip from the part, P1 and P2 from the instance
  EXPECT_EQ(arm.points[1].name, "P1");
  EXPECT_EQ(arm.points[1].frame, "B1");
  EXPECT_TRUE(arm.points[2].at.x.value.is_equal(d.symbols.at("L2")));
  EXPECT_EQ(d.couplings[1].point_a, "arm.P2");
  EXPECT_EQ(d.couplings[1].point_b, "cm2.at");
}

TEST(Mechanisms, RrBalanced) {
  Description d =
      load_description((fs::path(MECHGEN_SOURCE_DIR) / "mechanisms/rr_balanced.yaml").string());
  EXPECT_EQ(d.summary, "rr arm with counter-masses placed by static balancing (the paper's eqs. 57-64)");
  ASSERT_TRUE(d.balance);
  EXPECT_EQ(d.balance->unknowns, (std::vector<std::string>{"L1", "L2"}));
  EXPECT_TRUE(d.balance->fix.empty());
  EXPECT_EQ(d.balance->mark.line, 47);
  ASSERT_EQ(d.balance->unknown_marks.size(), 2u);
  EXPECT_EQ(d.balance->unknown_marks[1].line, 47);
  EXPECT_EQ(d.balance->unknown_marks[1].column, 15);
  // The defaults of the unknowns are kept (the starting point; rr_masses' values).
  auto l1 = std::find_if(d.parameters.begin(), d.parameters.end(),
                         [](const Parameter& p) { return p.name == "L1"; });
  ASSERT_NE(l1, d.parameters.end());
  EXPECT_EQ(l1->default_value, GiNaC::numeric(-15, 100));
}

TEST(Mechanisms, FiveBarBalanced) {
  Description d = load_description(
      (fs::path(MECHGEN_SOURCE_DIR) / "mechanisms/five_bar_balanced.yaml").string());
  ASSERT_EQ(d.subsystems.size(), 3u);
  std::map<std::string, GiNaC::numeric> defaults;
  for (const auto& p : d.parameters) defaults[p.name] = p.default_value;
  EXPECT_EQ(defaults.at("mP"), GiNaC::numeric(1, 2));
  EXPECT_EQ(defaults.at("L11"), GiNaC::numeric(-24, 100));
  EXPECT_EQ(defaults.at("L22"), GiNaC::numeric(-8, 100));
  EXPECT_EQ(defaults.at("M21"), GiNaC::numeric(5, 2));
  for (std::size_t leg = 1; leg <= 2; ++leg) {
    const Subsystem& s = d.subsystems[leg];
    std::string n = std::to_string(leg);
    EXPECT_EQ(s.bodies.size(), 2u);  // the part's links are kept
    ASSERT_EQ(s.masses.size(), 2u);
    EXPECT_EQ(s.masses[0].name, "M" + n + "1");
    EXPECT_EQ(s.masses[0].frame, "B1");
    EXPECT_TRUE(s.masses[0].mass.value.is_equal(d.symbols.at("M" + n + "1")));
    EXPECT_TRUE(s.masses[0].at.x.value.is_equal(d.symbols.at("L" + n + "1")));
    EXPECT_TRUE(s.masses[0].at.y.value.is_zero());
    EXPECT_EQ(s.masses[1].name, "M" + n + "2");
    EXPECT_EQ(s.masses[1].frame, "B2");
    EXPECT_TRUE(s.masses[1].at.x.value.is_equal(d.symbols.at("L" + n + "2")));
    EXPECT_EQ(s.masses[1].mark.file, d.file);
  }
  ASSERT_TRUE(d.balance);
  EXPECT_EQ(d.balance->unknowns, (std::vector<std::string>{"L11", "L12", "L21", "L22"}));
  EXPECT_TRUE(d.balance->fix.empty());
}

// balance: as a map with fix:, and point masses added to an instance (next to its points, on
// the part's frames and on base).
const char* const kBalancedArm = R"(mechanism: balanced_arm
parameters: {l1: 0.25, m1: 1.0, Jz1: 0.006, M1: 2.5, L1: -0.15, M0: 3, L12: 0.1, L22: 0.2, g: 9.81}
gravity: [0, -g]
parts:
  link:
    coordinates: [th]
    frames:
      B: {parent: ground, angle: th}
    bodies:
      body: {frame: B, mass: m1, inertia: Jz1}
    masses:
      own: {frame: B, mass: m1, at: [l1, 0]}
subsystems:
  arm:
    part: link
    base: {origin: [0, 1]}
    masses:
      C1: {frame: B, mass: 2*M1, at: [L1, L1*th]}
      C0: {frame: base, mass: M0}
    points:
      P: {frame: B, at: [l1, 0]}
balance:
  unknowns: [L1, L12]
  fix: ["L12 - L22", L1 + 2*L12]
)";

TEST(LoadDescription, BalanceMapWithFix) {
  Description d = parse_description(kBalancedArm, "balanced_arm.yaml");
  ASSERT_TRUE(d.balance);
  const Balance& b = *d.balance;
  EXPECT_EQ(b.unknowns, (std::vector<std::string>{"L1", "L12"}));
  ASSERT_EQ(b.unknown_marks.size(), 2u);
  EXPECT_EQ(b.unknown_marks[0].line, 23);
  EXPECT_EQ(b.unknown_marks[0].column, 14);
  EXPECT_EQ(b.mark.line, 22);
  EXPECT_EQ(b.mark.column, 1);
  ASSERT_EQ(b.fix.size(), 2u);
  EXPECT_TRUE(same(b.fix[0].value, d.symbols.at("L12") - d.symbols.at("L22")));
  EXPECT_EQ(b.fix[0].mark.line, 24);
  EXPECT_EQ(b.fix[0].mark.column, 10);  // inside the quotes
  EXPECT_TRUE(same(b.fix[1].value, d.symbols.at("L1") + 2 * d.symbols.at("L12")));
  EXPECT_EQ(b.fix[1].mark.column, 22);
}

TEST(LoadDescription, InstanceMassesAreAppended) {
  Description d = parse_description(kBalancedArm, "balanced_arm.yaml");
  const Subsystem& arm = d.subsystems[0];
  ASSERT_EQ(arm.masses.size(), 3u);
  EXPECT_EQ(arm.masses[0].name, "own");  // the part's first
  EXPECT_EQ(arm.masses[1].name, "C1");
  EXPECT_EQ(arm.masses[1].frame, "B");
  EXPECT_TRUE(same(arm.masses[1].mass.value, 2 * d.symbols.at("M1")));
  EXPECT_TRUE(arm.masses[1].at.x.value.is_equal(d.symbols.at("L1")));
  EXPECT_TRUE(same(arm.masses[1].at.y.value, d.symbols.at("L1") * d.symbols.at("th")));
  EXPECT_EQ(arm.masses[1].mark.line, 18);
  EXPECT_EQ(arm.masses[2].frame, "base");
  EXPECT_TRUE(arm.masses[2].at.x.value.is_zero());
  ASSERT_EQ(arm.points.size(), 1u);
  EXPECT_EQ(arm.points[0].name, "P");
  EXPECT_EQ(arm.bodies.size(), 1u);
}

TEST(LoadDescription, BalanceIsOptional) {
  Description d = parse_description(kRr, "rr.yaml");
  EXPECT_FALSE(d.balance);
}

// A spatial description: axes by name and by (normalised) vector, a tensor with an orientation,
// a base turned about z, a distance and a balance of chosen subsystems.
const char* const kSpatial = R"(mechanism: spatial
dimensions: 3
parameters: {l: 0.3, m: 1.0, Ixx: 0.01, Iyy: 0.02, Izz: 0.03, Ixy: 0.001, a: 0.2, L: 0.1, g: 9.81}
gravity: [0, 0, -g]
parts:
  leg:
    coordinates: [th]
    frames:
      A: {parent: ground, origin: [l, 0, 0], axis: [1, 1, 0], angle: th}
    bodies:
      link: {frame: A, mass: m, com: [l/2, 0, 0], inertia: {xx: Ixx, yy: Iyy, zz: Izz, xy: Ixy}, orientation: {axis: y, angle: a}}
    masses:
      c: {frame: A, mass: m, at: [L, 0, 0]}
    points:
      E: {frame: A, at: [l, 0, 0]}
subsystems:
  leg1: {part: leg, coordinates: {th: th1}}
  leg2: {part: leg, coordinates: {th: th2}, base: {axis: z, angle: pi/2, origin: [0, 0, 1]}}
distances:
  - {between: [leg1.E, leg2.E], length: 2*l}
independent: [th1]
balance: {unknowns: [L], subsystems: [leg2]}
assembly: {th2: 0}
)";

TEST(LoadDescription, SpatialDescription) {
  const Description d = parse_description(kSpatial, "spatial.yaml");
  EXPECT_FALSE(d.planar);
  EXPECT_TRUE(same(d.gravity.z.value, -d.symbols.at("g")));
  ASSERT_EQ(d.subsystems.size(), 2u);
  const Frame& a = d.subsystems[0].frames[0];
  EXPECT_TRUE(same(a.axis.x.value, GiNaC::sqrt(GiNaC::ex(2)) / 2));
  EXPECT_TRUE(same(a.axis.y.value, GiNaC::sqrt(GiNaC::ex(2)) / 2));
  EXPECT_TRUE(a.axis.z.value.is_zero());
  EXPECT_TRUE(a.direction.x.value == 1);  // the default direction: x
  const RigidBody& link = d.subsystems[0].bodies[0];
  EXPECT_TRUE(link.tensor.xx.value.is_equal(d.symbols.at("Ixx")));
  EXPECT_TRUE(link.tensor.xy.value.is_equal(d.symbols.at("Ixy")));
  EXPECT_TRUE(link.tensor.xz.value.is_zero());  // products default to 0
  EXPECT_TRUE(link.orientation_axis.y.value == 1);
  EXPECT_TRUE(link.orientation_angle.value.is_equal(d.symbols.at("a")));
  const Subsystem& leg2 = d.subsystems[1];
  ASSERT_EQ(leg2.frames.size(), 2u);
  EXPECT_EQ(leg2.frames[0].name, "base");
  EXPECT_TRUE(leg2.frames[0].axis.z.value == 1);
  EXPECT_TRUE(leg2.frames[0].origin.z.value == 1);
  EXPECT_EQ(leg2.frames[1].parent, "base");
  ASSERT_EQ(d.distances.size(), 1u);
  EXPECT_EQ(d.distances[0].point_a, "leg1.E");
  EXPECT_EQ(d.distances[0].point_b, "leg2.E");
  EXPECT_TRUE(same(d.distances[0].length.value, 2 * d.symbols.at("l")));
  EXPECT_EQ(d.distances[0].mark.line, 20);
  ASSERT_TRUE(d.balance);
  EXPECT_EQ(d.balance->subsystems, (std::vector<std::string>{"leg2"}));
}

// ---- the expression parser ----------------------------------------------------------------

class Expressions : public ::testing::Test {
 protected:
  Expressions() {
    d.parameters.push_back({"a", a, 0, {}});
    d.parameters.push_back({"b", b, 0, {}});
    d.parameters.push_back({"c", c, 0, {}});
    Subsystem s;
    s.name = "arm";
    s.coordinates.push_back({"q", q, qd, GiNaC::symbol("q''"), {}});
    d.subsystems.push_back(s);
    d.symbols = {{"a", a}, {"b", b}, {"c", c}, {"q", q}, {"q'", qd}, {"pi", GiNaC::Pi}};
  }
  GiNaC::ex parse(const std::string& text, Allowed allowed = Allowed::rates) const {
    return ExpressionParser(d).parse(text, Mark{"x.yaml", 3, 10}, allowed);
  }
  std::string error(const std::string& text, Allowed allowed = Allowed::rates) const {
    try {
      parse(text, allowed);
    } catch (const DescriptionError& e) {
      return e.formatted();
    }
    return "no error";
  }
  GiNaC::symbol a{"a"}, b{"b"}, c{"c"}, q{"q"}, qd{"q'"};
  Description d;
};

TEST_F(Expressions, PrecedenceAndAssociativity) {
  EXPECT_TRUE(same(parse("a-b+c"), a - b + c));
  EXPECT_TRUE(same(parse("a-b-c"), a - b - c));
  EXPECT_TRUE(same(parse("a/b/c"), a / b / c));
  EXPECT_TRUE(same(parse("a/b*c"), a / b * c));
  EXPECT_TRUE(same(parse("2*a^2/b"), 2 * pow(a, 2) / b));
  EXPECT_TRUE(same(parse("-a^2 + b"), -pow(a, 2) + b));
  EXPECT_TRUE(same(parse("-a*b + c"), -a * b + c));
  EXPECT_TRUE(same(parse("(a+b)*c"), (a + b) * c));
  EXPECT_TRUE(same(parse("a^(b^c)"), pow(a, pow(b, c))));
  EXPECT_TRUE(same(parse("a*(-b) + c"), -a * b + c));
  EXPECT_TRUE(same(parse("sin(-q) + cos(q)^2"), GiNaC::sin(-q) + pow(GiNaC::cos(q), 2)));
  EXPECT_TRUE(same(parse("atan2(a, b) - sqrt(c)"), GiNaC::atan2(a, b) - GiNaC::sqrt(c)));
}

TEST_F(Expressions, NumbersAreExact) {
  EXPECT_TRUE(parse("0.25").is_equal(GiNaC::numeric(1, 4)));
  EXPECT_TRUE(parse("2.5E+2").is_equal(GiNaC::numeric(250)));
  EXPECT_TRUE(parse("1e-3").is_equal(GiNaC::numeric(1, 1000)));
  EXPECT_TRUE(parse(".5").is_equal(GiNaC::numeric(1, 2)));
  EXPECT_TRUE(parse("-0.7").is_equal(GiNaC::numeric(-7, 10)));
  EXPECT_TRUE(parse("007").is_equal(GiNaC::numeric(7)));
  EXPECT_TRUE(parse("2^0.5").is_equal(GiNaC::sqrt(GiNaC::ex(2))));
  EXPECT_TRUE(parse("pi/2").is_equal(GiNaC::Pi / 2));
}

TEST_F(Expressions, RatesAndNames) {
  EXPECT_TRUE(parse("q' + a*q").is_equal(qd + a * q));
  EXPECT_TRUE(parse("q'*q'").is_equal(pow(qd, 2)));
}

TEST_F(Expressions, ErrorsPointAtTheToken) {
  EXPECT_EQ(error("a + lg3"), "x.yaml:3:14: error: unknown symbol 'lg3' in expression");
  EXPECT_EQ(error("sin()"), "x.yaml:3:10: error: function 'sin' needs 1 argument, got none");
  EXPECT_EQ(error("a + (b"), "x.yaml:3:14: error: unclosed '('");
  EXPECT_EQ(error("a)"), "x.yaml:3:11: error: unmatched ')'");
  EXPECT_EQ(error(""), "x.yaml:3:10: error: empty expression");
  EXPECT_EQ(error("a +"), "x.yaml:3:12: error: expression ends after '+'");
  EXPECT_EQ(error("1..2"), "x.yaml:3:12: error: expected an operator (such as '*') before '.2'");
  EXPECT_EQ(error("Pi"), "x.yaml:3:10: error: unknown symbol 'Pi' in expression");
  EXPECT_EQ(error("a(b)"), "x.yaml:3:10: error: 'a' is not a function");
  EXPECT_EQ(error("cos"),
            "x.yaml:3:10: error: function 'cos' needs an argument list, as in cos(x)");
  EXPECT_EQ(error("a, b"), "x.yaml:3:11: error: ',' outside a function's argument list");
  EXPECT_EQ(error("1e99999"), "x.yaml:3:10: error: number '1e99999' is out of double's range "
                               "(nonzero magnitudes 2.2e-308 to 1.8e308)");
  EXPECT_EQ(error("a é"), "x.yaml:3:12: error: unexpected character 'é' in expression");
}

// GiNaC's parser recurses once per level and overflowed the stack at about 8000 levels; the
// pre-lexer refuses more than 100, at the first '(' too deep.
TEST_F(Expressions, NestingIsBounded) {
  auto nested = [](const std::string& open, int n) {
    std::string s;
    for (int i = 0; i < n; ++i) s += open;
    return s + "a" + std::string(static_cast<std::size_t>(n), ')');
  };
  EXPECT_TRUE(same(parse(nested("(", 100)), a));
  EXPECT_TRUE(same(parse(nested("-(", 100)), a));
  EXPECT_NO_THROW(parse(nested("sin(", 100)));
  EXPECT_EQ(error(nested("(", 101)),
            "x.yaml:3:110: error: expression nests parentheses deeper than 100 levels");
  EXPECT_EQ(error(nested("cos(", 20000)),
            "x.yaml:3:413: error: expression nests parentheses deeper than 100 levels");
  EXPECT_EQ(error(nested("-(", 50000)),
            "x.yaml:3:211: error: expression nests parentheses deeper than 100 levels");
}

TEST_F(Expressions, EvaluationErrorsPointAtTheExpression) {
  EXPECT_EQ(error("a + 1/0"),
            "x.yaml:3:10: error: expression cannot be evaluated: division by zero");
  EXPECT_EQ(error("0^0"),
            "x.yaml:3:10: error: expression cannot be evaluated: pow(0,0) is undefined");
  EXPECT_EQ(error("log(0)"), "x.yaml:3:10: error: expression cannot be evaluated: log(0)");
  EXPECT_EQ(error("tan(pi/2)"), "x.yaml:3:10: error: expression cannot be evaluated: simple pole");
}

// Constants reach the kernels as doubles: one beyond double's range was printed as inf, a
// nonzero one below it as 0, and sqrt(-1) (GiNaC's I), acos(2) or exp(exp(1000)) computed NaN
// or inf at run time.
TEST_F(Expressions, ConstantsAreDoubles) {
  const std::string range = " is out of double's range (nonzero magnitudes 2.2e-308 to 1.8e308)";
  EXPECT_EQ(error("a + 1e309"), "x.yaml:3:14: error: number '1e309'" + range);
  EXPECT_EQ(error("a*1e-320"), "x.yaml:3:12: error: number '1e-320'" + range);  // denormal
  EXPECT_NO_THROW(parse("1.7e308 + 2.3e-308*a + 0e-999"));
  EXPECT_EQ(error("2^1024*a"), "x.yaml:3:10: error: expression is out of double's range: "
                               "'179769313486231590772930519078902473361797697894230657273430…' "
                               "is larger than 1.8e308");
  EXPECT_NO_THROW(parse("2^1023*a"));
  EXPECT_EQ(error("a*exp(-800)"), "x.yaml:3:10: error: expression is out of double's range: "
                                  "'exp(-800)' is not 0 but smaller than 2.2e-308");
  EXPECT_EQ(error("q + exp(exp(1000))"), "x.yaml:3:10: error: expression is out of double's "
                                         "range: 'exp(1000)' is larger than 1.8e308");
  const std::string imaginary =
      " (a square root or a logarithm of a negative number)";
  EXPECT_EQ(error("q + sqrt(-4)"),
            "x.yaml:3:10: error: expression is not real: it holds the imaginary number '2*I'" +
                imaginary);
  EXPECT_EQ(error("log(-1)*a"),
            "x.yaml:3:10: error: expression is not real: it holds the imaginary number 'I'" +
                imaginary);
  // acos(2)^2 is real, but the kernels compute acos(2) first: NaN.
  EXPECT_EQ(error("acos(2)^2 + q"),
            "x.yaml:3:10: error: expression is not real: 'acos(2)' has an imaginary part");
  EXPECT_EQ(error("(-8)^(1/3)"),
            "x.yaml:3:10: error: expression is not real: '(-8)^(1/3)' has an imaginary part");
  EXPECT_NO_THROW(parse("sqrt(2)*exp(700)*a + acos(1/2) + atan2(1, 0) + log(2)*q"));
}

// Each power is bounded alone, and so is a product's exact numbers in all: 60 powers of 998001
// bits each were multiplied one by one, in quadratic time (fuzz/regressions/*/timeout-product_of_powers).
TEST_F(Expressions, ExactProductsAreBounded) {
  const std::string refused = "x.yaml:3:10: error: expression has a product of numbers too large to "
                              "compute exactly (more than 1000000 bits)";
  EXPECT_NO_THROW(parse("(2^999)^500 * a / (2^999)^499"));  // 2^999 a: 998003 bits in all
  EXPECT_EQ(error("(2^999)^999 * (2^999)^999 * a"), refused);
  EXPECT_EQ(error("a * (2^999)^999 / (2^998)^999"), refused);  // 2^999 a, in 2 million bits
  EXPECT_EQ(error("(2^999)^501 / (2^999)^501 * a"), refused);  // a, after 1001004 bits
  // A power of a product with a large number in it is bounded by its number too.
  EXPECT_EQ(error("(a * (2^999)^999)^2"), "x.yaml:3:10: error: expression has a power too large to compute exactly");
}

// What a description's expression can expand to is bounded before the derivation expands it:
// (a+b+c+q)^1000 is C(1003, 3) = 167668501 terms.
TEST_F(Expressions, ExpansionIsBounded) {
  EXPECT_EQ(error("(a+b+c+q)^1000"), "x.yaml:3:10: error: expression expands to more than 100 terms, "
                                     "the limit for one expression (a sum of n terms to the power k "
                                     "has C(n+k-1, k))");
  EXPECT_NO_THROW(parse("(a+b+c+q)^6"));                // C(9, 3) = 84 terms
  EXPECT_NE(error("(a+b+c+q)^7"), "no error");          // C(10, 3) = 120
  EXPECT_NE(error("(a+b)^10 * (c+q)^10"), "no error");  // 11 * 11 = 121
  EXPECT_NO_THROW(parse("(a+b)^9 * (c+q)^9"));          // 100
  EXPECT_NE(error("sin((a+b+c+q)^7)"), "no error");     // a function's argument is bounded too
}

// What depends on parameters is checked at given values (the loader gives the defaults).
TEST_F(Expressions, ValuesAtGivenParameters) {
  const Mark m{"x.yaml", 3, 10};
  const std::string when = " at the parameters' defaults";
  auto problem = [&](const std::string& text, const GiNaC::exmap& values) -> std::string {
    try {
      check_values(parse(text), values, m, when);
    } catch (const DescriptionError& e) {
      return e.formatted();
    }
    return "no error";
  };
  const std::string not_real =
      "x.yaml:3:10: error: expression is not real at the parameters' defaults: 'acos(a)' has an "
      "imaginary part";
  EXPECT_EQ(problem("acos(a)", {{a, 2}}), not_real);
  EXPECT_EQ(problem("q*acos(a) + b", {{a, 2}}), not_real);  // beside a coordinate, a parameter
  EXPECT_EQ(problem("acos(a)", {{a, GiNaC::numeric(1, 2)}}), "no error");
  EXPECT_EQ(problem("acos(a)", {}), "no error");  // no value: not checked
  // (One symbol per shown part: GiNaC orders a product's factors by the symbols' serials.)
  EXPECT_EQ(problem("b + exp(1000*a)", {{a, 1}, {b, 1}}),
            "x.yaml:3:10: error: expression is out of double's range at the parameters' "
            "defaults: 'exp(1000*a)' is larger than 1.8e308");
  EXPECT_EQ(problem("b/(a^2 - 4)", {{a, 2}, {b, 1}}),
            "x.yaml:3:10: error: expression cannot be evaluated at the parameters' defaults: "
            "'(-4+a^2)^(-1)' divides by zero");
}

TEST_F(Expressions, AllowedLevels) {
  EXPECT_EQ(error("a", Allowed::constants),
            "x.yaml:3:10: error: expression must not depend on parameter 'a'");
  EXPECT_EQ(error("2*q", Allowed::parameters),
            "x.yaml:3:12: error: expression must not depend on coordinate 'q'");
  EXPECT_EQ(error("q'", Allowed::coordinates),
            "x.yaml:3:10: error: expression must not depend on the rate q' (rates are allowed "
            "only in speeds)");
  EXPECT_EQ(error("a'"),
            "x.yaml:3:10: error: 'a' is a parameter and has no rate; only coordinates do");
  EXPECT_NO_THROW(parse("sqrt(2)*pi", Allowed::constants));
  EXPECT_NO_THROW(parse("a*q", Allowed::coordinates));
}

TEST_F(Expressions, ScopeRestrictsCoordinates) {
  Subsystem other;
  other.name = "other";
  ExpressionParser scoped(d, other);
  try {
    scoped.parse("q", Mark{"x.yaml", 1, 1}, Allowed::coordinates, "the angle of frame 'F'");
    FAIL() << "no error";
  } catch (const DescriptionError& e) {
    EXPECT_STREQ(e.what(),
                 "coordinate 'q' belongs to subsystem 'arm'; the angle of frame 'F' may only use "
                 "coordinates of subsystem 'other'");
  }
}

// ---- user text in messages ----------------------------------------------------------------

// The first error of a description given as text.
std::string load_error(const std::string& text) {
  try {
    parse_description(text, "m.yaml");
  } catch (const DescriptionError& e) {
    return e.formatted();
  }
  return "no error";
}

TEST(MessageText, ControlCharactersAreEscaped) {
  EXPECT_EQ(shown(std::string("a\0b", 3)), "a\\x00b");
  EXPECT_EQ(shown("x\ny\tz\r"), "x\\ny\\tz\\r");
  EXPECT_EQ(shown("\x1b[2J\x7f"), "\\x1b[2J\\x7f");
  EXPECT_EQ(shown("\xc2\x85 \xe2\x80\xa8"), "\\u0085 \\u2028");  // NEL, line separator
  EXPECT_EQ(shown("\xff\xc3"), "\\xff\\xc3");                       // not UTF-8
  EXPECT_EQ(shown("φ ∈ [0, π]"), "φ ∈ [0, π]");
}

TEST(MessageText, LongTextIsCutAtACharacter) {
  EXPECT_EQ(shown(std::string(60, 'a')), std::string(60, 'a'));
  EXPECT_EQ(shown(std::string(61, 'a')), std::string(60, 'a') + "…");
  std::string pis;
  for (int i = 0; i < 100; ++i) pis += "π";
  EXPECT_EQ(shown(pis), pis.substr(0, 120) + "…");
  EXPECT_EQ(quote("th1"), "'th1'");
}

// A YAML escape puts any control character into a name; the message shows it escaped, whole.
TEST(LoadDescription, NamesWithControlCharactersAreShownEscaped) {
  EXPECT_EQ(load_error("mechanism: \"a\\0b\"\nsubsystems: {s: {coordinates: [q]}}\n"),
            "m.yaml:1:12: error: 'a\\x00b' is not a valid mechanism name (letters, digits and "
            "'_', not starting with a digit)");
  EXPECT_EQ(load_error("mechanism: m\nsubsystems: {s: {coordinates: [q]}}\n\"x\\ey\": 1\n"),
            "m.yaml:3:1: error: unknown key 'x\\x1by' in the description");
  EXPECT_EQ(load_error("mechanism: m\nsubsystems: {s: {coordinates: [q]}}\n" +
                       std::string(100, 'k') + ": 1\n"),
            "m.yaml:3:1: error: unknown key '" + std::string(60, 'k') + "…' in the description");
  DescriptionError e(Mark{"a\nb.yaml", 1, 2}, std::string("x\0y", 3));
  EXPECT_EQ(e.formatted(), "a\\nb.yaml:1:2: error: x\\x00y");
}

// ---- limits on hostile input -------------------------------------------------------------

// yaml-cpp's own guard (about 500 levels) surfaced as "invalid YAML: bad file"; the loader
// refuses 100 levels first, at the first collection too deep.
TEST(LoadDescription, YamlNestingIsBounded) {
  auto flow = [](int n) {
    return "mechanism: m\nx: " + std::string(static_cast<std::size_t>(n), '[') +
           std::string(static_cast<std::size_t>(n), ']') + "\n";
  };
  EXPECT_EQ(load_error(flow(99)), "m.yaml:2:1: error: unknown key 'x' in the description");
  EXPECT_EQ(load_error(flow(100)), "m.yaml:2:103: error: YAML nests deeper than 100 levels");
  EXPECT_EQ(load_error(flow(5000)), "m.yaml:2:103: error: YAML nests deeper than 100 levels");
  std::string block = "mechanism: m\nx:\n";
  for (std::size_t i = 1; i <= 600; ++i) block += std::string(2 * i, ' ') + "a:\n";
  EXPECT_EQ(load_error(block), "m.yaml:102:201: error: YAML nests deeper than 100 levels");
}

// yaml-cpp shares an aliased node, but the loader reads it once per alias: 2000 aliases of one
// 2000-character expression took 12 s. What aliases repeat is bounded (1 MiB in all).
TEST(LoadDescription, AliasExpansionIsBounded) {
  const std::string expression = "1" + std::string(999, ' ') + "+ 1";  // 1003 bytes
  std::string text = "mechanism: m\nparameters:\n  p0: &a " + expression + "\n";
  for (int i = 1; i < 2000; ++i) text += "  p" + std::to_string(i) + ": *a\n";
  text += "subsystems: {s: {coordinates: [q]}}\n";
  // Each alias repeats 1004 bytes (the scalar and its end): the 1045th goes beyond 1 MiB.
  const int line = 3 + 1045;
  EXPECT_EQ(load_error(text), "m.yaml:" + std::to_string(line) +
                                  ":10: error: YAML aliases repeat more than 1 MiB of text in all");
  // A few aliases are fine.
  EXPECT_EQ(load_error("mechanism: m\nparameters: {a: &x 0.5, b: *x}\nsubsystems:\n"
                       "  s: {coordinates: [q], bodies: {B: {frame: F, mass: *x, inertia: b}},\n"
                       "      frames: {F: {parent: ground, angle: q}}}\n"),
            "no error");
}

// The first error of a description file.
std::string load_file_error(const std::string& path) {
  try {
    load_description(path);
  } catch (const DescriptionError& e) {
    return e.formatted();
  }
  return "no error";
}

// Descriptions and part files are at most 16 MiB, checked (fstat) before reading: a 1 GiB
// include was read whole. Sparse files, made here, hold NUL bytes.
TEST(LoadDescription, FileSizeIsBounded) {
  const std::uintmax_t limit = std::uintmax_t{16} << 20;
  const std::string edge = write_temp("edge.yaml", "");
  fs::resize_file(edge, limit);  // at the limit: read, and refused for its text
  EXPECT_EQ(load_file_error(edge),
            edge + ":1:1: error: file contains the control character 0x00; is it a binary file?");
  fs::resize_file(edge, limit + 1);
  EXPECT_EQ(load_file_error(edge), edge + ": error: cannot read the file: it is larger than "
                                          "the limit of 16 MiB (16777217 bytes)");
  const std::string big = write_temp("big.yaml", "");
  fs::resize_file(big, std::uintmax_t{1} << 30);
  const std::string main = write_temp(
      "includes_big.yaml",
      "mechanism: m\nparts:\n  arm: {include: big.yaml}\nsubsystems:\n  leg: {part: arm}\n");
  // The size fstat gives, not what a read stopped at: nothing was read.
  EXPECT_EQ(load_file_error(main), main + ":3:18: error: include 'big.yaml' is larger than the "
                                          "limit of 16 MiB (1073741824 bytes)");
  fs::remove(edge);
  fs::remove(big);
}

// /dev/zero never ends; a FIFO blocks its reader until a writer comes. Both are refused before
// reading, as a description and as an include.
TEST(LoadDescription, OnlyRegularFilesAreRead) {
  EXPECT_EQ(load_file_error("/dev/zero"), "/dev/zero: error: cannot read the file: it is not "
                                          "a regular file (it is a character device)");
  const std::string fifo =
      (fs::path(write_temp("fifo.yaml", "")).parent_path() / "f.yaml").string();
  fs::remove(fifo);
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  // A loader waiting on the FIFO (the check broken) is released by a writer, so that the test
  // fails instead of hanging. Opening the writer succeeds only while a reader waits.
  std::atomic<bool> done{false};
  std::thread writer([&] {
    for (int i = 0; i < 50 && !done; ++i) {
      const int fd = ::open(fifo.c_str(), O_WRONLY | O_NONBLOCK);
      if (fd >= 0) ::close(fd);
      std::this_thread::sleep_for(std::chrono::milliseconds(100));
    }
  });
  EXPECT_EQ(load_file_error(fifo),
            fifo + ": error: cannot read the file: it is not a regular file (it is a FIFO)");
  const std::string main = write_temp(
      "includes_special.yaml",
      "mechanism: m\nparts:\n  a: {include: f.yaml}\n  b: {include: /dev/zero}\n"
      "subsystems:\n  leg: {part: a}\n");
  EXPECT_EQ(load_file_error(main),
            main + ":3:16: error: include 'f.yaml' is not a regular file (it is a FIFO)");
  done = true;
  writer.join();
  fs::remove(fifo);
}

// Duplicate names are found through an index: comparing every key with every other one took
// hours for 1.25 M parameters. 300 000 keys with a duplicate last take a few seconds through
// the index (mostly yaml-cpp's) and minutes by pairs; the budget leaves room for slow
// (sanitized) builds.
// Among many keys the duplicate is still found, at its line, naming the first. (The check is an
// index, O(n log n): 1.25 M parameters load in 45 s, where the pairwise check never finished;
// that is a speed, shown by measurement, not asserted by a timed test.)
TEST(LoadDescription, DuplicateKeysAmongManyAreFound) {
  const int n = 20000;
  std::string text = "mechanism: m\nsubsystems: {s: {coordinates: [q]}}\nparameters:\n";
  for (int i = 0; i < n; ++i) text += "  p" + std::to_string(i) + ": 1\n";
  text += "  p17: 2\n";
  EXPECT_EQ(load_error(text), "m.yaml:" + std::to_string(n + 4) +
                                  ":3: error: duplicate parameter 'p17' (first at 21:3)");
}

// ---- values at the parameters' defaults -----------------------------------------------------

// A one-link arm with a point mass and an assembly guess, its parameters' defaults and the
// expressions of the origin, the masses and the inertia given.
std::string arm_with(const std::string& parameters, const std::string& origin,
                     const std::string& mass, const std::string& inertia) {
  return "mechanism: m\nparameters: {g: 9.81, " + parameters +
         "}\ngravity: [0, -g]\nsubsystems:\n  arm:\n    coordinates: [th1]\n    frames:\n"
         "      B1: {parent: ground, angle: th1, origin: [" + origin + ", 0]}\n"
         "    bodies:\n      link: {frame: B1, mass: " + mass + ", inertia: " + inertia + "}\n"
         "    masses:\n      tip: {frame: B1, mass: " + mass + ", at: [1, 0]}\n"
         "assembly: {th1: " + origin + "}\n";
}

// Parameters keep their symbols in the kernels, but the description's defaults are the values
// they run with first: acos(c) with c = 2 computed NaN, a mass of default -1 made M indefinite.
TEST(LoadDescription, ValuesAtTheDefaults) {
  EXPECT_EQ(load_error(arm_with("c: 0.5, m: 1, J: 0.01", "acos(c)", "m", "J")), "no error");
  EXPECT_EQ(load_error(arm_with("c: 2, m: 1, J: 0.01", "acos(c)", "m", "J")),
            "m.yaml:8:49: error: expression is not real at the parameters' defaults: 'acos(c)' "
            "has an imaginary part");
  EXPECT_EQ(load_error(arm_with("c: 0, m: 1, J: 0.01", "exp(1000 - c)", "m", "J")),
            "m.yaml:8:49: error: expression is out of double's range at the parameters' defaults: "
            "'exp(1000-c)' is larger than 1.8e308");
  EXPECT_EQ(load_error(arm_with("c: 0, m: -1, J: 0.01", "c", "m", "J")),
            "m.yaml:10:31: error: the mass of body 'link' must not be negative, but is -1 at the "
            "parameters' defaults");
  EXPECT_EQ(load_error(arm_with("c: 0, m: 1, n: 2, J: 0.01", "c", "m - n", "J")),
            "m.yaml:10:31: error: the mass of body 'link' must not be negative, but is -1 at the "
            "parameters' defaults");
  EXPECT_EQ(load_error(arm_with("c: 0, m: 1, J: -0.25", "c", "m", "J")),
            "m.yaml:10:43: error: the inertia of body 'link' must not be negative, but is -0.25 "
            "at the parameters' defaults");
  // A mass of default 0 (a payload not yet there) is fine.
  EXPECT_EQ(load_error(arm_with("c: 0, m: 0, J: 0", "c", "m", "J")), "no error");
}

// A tensor written with parameters: positive semidefinite at the defaults.
TEST(LoadDescription, SpatialInertiaAtTheDefaults) {
  auto arm = [](const std::string& parameters) {
    return "mechanism: m\ndimensions: 3\nparameters: {" + parameters +
           "}\nsubsystems:\n  arm:\n    coordinates: [th1]\n"
           "    frames: {B1: {parent: ground, axis: z, angle: th1}}\n"
           "    bodies: {link: {frame: B1, mass: 1, inertia: {xx: J, yy: J, zz: K, xy: P}}}\n";
  };
  EXPECT_EQ(load_error(arm("J: 1, K: 1, P: 0.5")), "no error");
  EXPECT_EQ(load_error(arm("J: 1, K: 0, P: 1")), "no error");  // singular: semidefinite
  EXPECT_EQ(load_error(arm("J: 1, K: 1, P: 2")),
            "m.yaml:8:50: error: the inertia of body 'link' is not positive semidefinite at the "
            "parameters' defaults");
  EXPECT_EQ(load_error(arm("J: 1, K: -1, P: 0")),
            "m.yaml:8:69: error: the inertia of body 'link' (zz) must not be negative, but is -1 "
            "at the parameters' defaults");
}

// ---- names the emitted C++ cannot use ------------------------------------------------------

// Macros of the headers the kernels (and their users) include, names C++ reserves and the
// emitted code's own names broke the build of the emitted files.
TEST(Names, RefusedWithTheReason) {
  EXPECT_EQ(name_problem("NAN", "parameter"),
            "'NAN' is a macro of <cmath> and cannot name a parameter");
  EXPECT_EQ(name_problem("M_PI", "coordinate"),
            "'M_PI' is a macro of <cmath> and cannot name a coordinate");
  EXPECT_EQ(name_problem("RAND_MAX", "parameter"),
            "'RAND_MAX' is a macro of <cstdlib> and cannot name a parameter");
  EXPECT_EQ(name_problem("INT8_MAX", "parameter"),
            "'INT8_MAX' is a macro of <cstdint> and cannot name a parameter");
  EXPECT_EQ(name_problem("errno", "parameter"),
            "'errno' is a macro of <cerrno> and cannot name a parameter");
  for (const char* macro : {"INFINITY", "HUGE_VAL", "FP_NAN", "math_errhandling", "NULL", "EOF",
                            "DBL_MAX", "INT_MAX", "EDOM", "WEOF", "unix"})
    EXPECT_NE(name_problem(macro, "parameter").find("is a macro of"), std::string::npos) << macro;
  const std::string reserved =
      " is reserved in C++ (names with '__' or starting with '_' and a capital letter) and cannot "
      "name a parameter";
  for (const char* name : {"__LINE__", "__x", "_X", "a__b", "x__"})
    EXPECT_EQ(name_problem(name, "parameter"), std::string("'") + name + "'" + reserved);
  EXPECT_EQ(name_problem("class", "mechanism"),
            "'class' is a C++ keyword and cannot name a mechanism");
  EXPECT_EQ(name_problem("std", "mechanism"),
            "'std' would hide namespace std inside the mechanism's namespace and cannot name a "
            "mechanism");
  // Fine: names near the refused ones, and the emitted code's names where they are not in the
  // way (parameters are fields P.name of Params).
  for (const char* name : {"_x", "x_", "a_b", "M_PI2", "Nan", "nan", "l1", "P", "q", "Kernels",
                           "Params", "std", "M", "value"})
    EXPECT_EQ(name_problem(name, "parameter"), "") << name;
  EXPECT_EQ(name_problem("rr", "mechanism"), "");
}

// ---- the bad-description catalogue --------------------------------------------------------

std::vector<std::string> bad_files() {
  std::vector<std::string> files;
  for (const auto& e : fs::directory_iterator(fs::path(MECHGEN_TEST_DATA_DIR) / "bad"))
    if (e.path().extension() == ".yaml") files.push_back(e.path().string());
  std::sort(files.begin(), files.end());
  return files;
}

// "# expect: LINE:COL: error: message" on the first line.
std::string expected_error(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::string first;
  std::getline(in, first);
  const std::string prefix = "# expect: ";
  if (first.rfind(prefix, 0) != 0) return "(no '# expect:' line in " + path + ")";
  std::string expected = first.substr(prefix.size());
  // An error without a position (the whole file): `# expect: error: ...`.
  if (expected.rfind("error: ", 0) == 0) return path + ": " + expected;
  // An error in an included file names it relative to the bad file's folder:
  // `# expect: parts/x.yaml:3:5: error: ...`.
  if (!expected.empty() && !std::isdigit(static_cast<unsigned char>(expected[0])))
    return (fs::path(path).parent_path() / expected).string();
  return path + ":" + expected;
}

class BadDescription : public ::testing::TestWithParam<std::string> {};

TEST_P(BadDescription, FailsWithTheExpectedError) {
  const std::string& path = GetParam();
  try {
    load_description(path);
    FAIL() << path << " loaded without an error";
  } catch (const DescriptionError& e) {
    EXPECT_EQ(e.formatted(), expected_error(path));
  }
}

INSTANTIATE_TEST_SUITE_P(Catalogue, BadDescription, ::testing::ValuesIn(bad_files()),
                         [](const ::testing::TestParamInfo<std::string>& info) {
                           std::string name = fs::path(info.param).stem().string();
                           for (char& c : name)
                             if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
                           return name;
                         });

TEST(BadDescriptionCatalogue, HasAtLeastTwentyFiles) { EXPECT_GE(bad_files().size(), 20u); }

}  // namespace
}  // namespace mechgen
