// spatial_derivation_test — the spatial Gibbs-Appell derivation (S with the omega x I omega term,
// body-basis velocities, inertia orientation) against routes written out here:
//   - planar is the special case: rr.yaml written as a spatial description gives rr's model;
//   - spatial_arm's M#, v#, g# equal Lagrange's equations of the kinetic energy built from the
//     rotation matrices (omega from R^T R', not the generator's recursion), exactly;
//   - the Delta's complement solves its velocity constraints exactly (A C = 0, A D + b = 0), and
//     the trigonometric reduction of its entries keeps their value (it once took numerator and
//     denominator from two normalisations and, in some runs, flipped the sign);
//   - balancing the whole Delta by counter-masses on the legs fails, naming the platform's weight.
#include "balancing.hpp"
#include "exam_support.hpp"
#include "kinematics.hpp"
#include "shared_expressions.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

namespace {

using GiNaC::ex;
using GiNaC::matrix;
using mechgen::exam::Derived;

// Every entry of a - b vanishes identically: reduced modulo sin^2 + cos^2 = 1 over the
// coordinates, or (angles offset by a parameter, the forearm's a3) with every product of sines
// and cosines turned into sums. Both are identities, so 0 is a proof. A failure reports the
// entry and its value at one point (the expressions run to pages).
::testing::AssertionResult same(const matrix& a, const matrix& b, const Derived& x) {
  GiNaC::exmap at;
  double value = 0.3;
  for (const GiNaC::symbol& q : x.angles()) at[q] = value += 0.41;
  for (const mechgen::ModelCoordinate& c : x.model.coordinates) at[c.rate] = value -= 0.77;
  for (const mechgen::Parameter& p : x.d.parameters) at[p.symbol] = p.default_value;
  for (unsigned i = 0; i < a.rows(); ++i)
    for (unsigned j = 0; j < a.cols(); ++j) {
      const ex d = a(i, j) - b(i, j);
      if (!mechgen::linearize_trig(d, x.angles()).is_zero() && !mechgen::is_identically_zero(d, x.angles()))
        return ::testing::AssertionFailure() << "entry (" << i << "," << j << ") differs by "
                                             << GiNaC::evalf(d.subs(at)) << " at one state";
    }
  return ::testing::AssertionSuccess();
}

// b's symbols replaced by a's of the same name (two descriptions, two symbol tables).
GiNaC::exmap rename(const Derived& from, const Derived& to) {
  GiNaC::exmap m;
  for (const auto& [name, value] : from.d.symbols)
    if (to.d.symbols.count(name) && GiNaC::is_a<GiNaC::symbol>(value)) m[value] = to.d.symbols.at(name);
  for (const mechgen::ModelCoordinate& c : from.model.coordinates) {
    if (!to.d.symbols.count(c.name)) continue;  // only in `from`: stays its own symbol
    const mechgen::Coordinate& f = from.coordinate(c.name);
    const mechgen::Coordinate& t = to.coordinate(c.name);
    m[f.rate] = t.rate;
    m[f.acceleration] = t.acceleration;
  }
  return m;
}

matrix subs(const matrix& x, const GiNaC::exmap& m) {
  matrix r(x.rows(), x.cols());
  for (unsigned i = 0; i < x.rows(); ++i)
    for (unsigned j = 0; j < x.cols(); ++j) r(i, j) = x(i, j).subs(m);
  return r;
}

TEST(SpatialDerivation, PlanarIsTheSpecialCase) {
  const Derived planar(MECHGEN_SOURCE_DIR "/mechanisms/rr.yaml");
  const Derived spatial(MECHGEN_TEST_DATA_DIR "/spatial/rr_spatial.yaml");
  ASSERT_FALSE(spatial.d.planar);
  const GiNaC::exmap to_planar = rename(spatial, planar);
  EXPECT_TRUE(same(subs(spatial.model.Mr, to_planar), planar.model.Mr, planar)) << "M#";
  EXPECT_TRUE(same(subs(spatial.model.vr, to_planar), planar.model.vr, planar)) << "v#";
  EXPECT_TRUE(same(subs(spatial.model.gr, to_planar), planar.model.gr, planar)) << "g#";
  // The kernels' forms too: the spatial recursion's against the planar derivation.
  for (const auto* e : {&spatial.model.evaluation.Mr, &spatial.model.evaluation.vr, &spatial.model.evaluation.gr}) {
    matrix plain(e->rows(), e->cols());
    for (unsigned i = 0; i < e->rows(); ++i)
      for (unsigned j = 0; j < e->cols(); ++j) plain(i, j) = mechgen::unshared((*e)(i, j));
    const matrix& want = e == &spatial.model.evaluation.Mr   ? planar.model.Mr
                         : e == &spatial.model.evaluation.vr ? planar.model.vr
                                                             : planar.model.gr;
    EXPECT_TRUE(same(subs(plain, to_planar), want, planar));
  }
}

// A spatial coupling is three equations; holding a point mass at the pendulum's tip by one gives
// the pendulum carrying that mass (M# = M + m J^T J and so on), exactly.
TEST(SpatialDerivation, SpatialCouplingHoldsAPointMassLikeTheArmCarryingIt) {
  const Derived serial(MECHGEN_TEST_DATA_DIR "/spatial/pendulum_serial.yaml");
  const Derived coupled(MECHGEN_TEST_DATA_DIR "/spatial/pendulum_coupled.yaml");
  ASSERT_EQ(coupled.model.phi.rows(), 3u);
  const GiNaC::exmap to_serial = rename(coupled, serial);
  EXPECT_TRUE(same(subs(coupled.model.Mr, to_serial), serial.model.Mr, serial)) << "M#";
  EXPECT_TRUE(same(subs(coupled.model.vr, to_serial), serial.model.vr, serial)) << "v#";
  EXPECT_TRUE(same(subs(coupled.model.gr, to_serial), serial.model.gr, serial)) << "g#";
}

matrix rotation_about(int axis, const ex& a) {
  const ex c = GiNaC::cos(a), s = GiNaC::sin(a);
  if (axis == 0) return matrix(3, 3, GiNaC::lst{1, 0, 0, 0, c, -s, 0, s, c});
  if (axis == 1) return matrix(3, 3, GiNaC::lst{c, 0, s, 0, 1, 0, -s, 0, c});
  return matrix(3, 3, GiNaC::lst{c, -s, 0, s, c, 0, 0, 0, 1});
}

matrix column(const ex& x, const ex& y, const ex& z) { return matrix(3, 1, GiNaC::lst{x, y, z}); }

// Lagrange's equations of T = sum 1/2 m |r_G'|^2 + 1/2 w.I w and V = -sum m g.r_G, with each
// link's rotation R written as a product of elementary rotations and its angular velocity (body
// basis) read off the skew matrix R^T R'.
TEST(SpatialDerivation, SpatialArmEqualsLagrangeFromRotationMatrices) {
  const Derived x(MECHGEN_SOURCE_DIR "/mechanisms/spatial_arm.yaml");
  auto p = [&](const char* name) { return x.sym(name); };
  const std::vector<mechgen::ModelCoordinate>& q = x.model.coordinates;
  ASSERT_EQ(q.size(), 3u);
  const ex th1 = q[0].symbol, th2 = q[1].symbol, th3 = q[2].symbol;

  // Products of sines and cosines as sums (an identity) keep the expressions small.
  const std::vector<GiNaC::symbol> angles = x.angles();
  auto linear = [&](const matrix& m) {
    matrix r(m.rows(), m.cols());
    for (unsigned i = 0; i < m.rows(); ++i)
      for (unsigned j = 0; j < m.cols(); ++j) r(i, j) = mechgen::linearize_trig(m(i, j), angles);
    return r;
  };
  const matrix R1 = rotation_about(2, th1);
  const matrix R2 = linear(R1.mul(rotation_about(1, th2)));
  const matrix R3 = linear(R2.mul(rotation_about(1, th3)));
  const matrix o2 = column(0, 0, p("h"));
  const matrix o3 = o2.add(R2.mul(column(p("l2"), 0, 0)));
  struct Link {
    matrix R, origin, com, I;
    ex m;
  };
  auto tensor = [&](const std::string& k) {
    auto e = [&](const std::string& s) { return p(("I" + k + s).c_str()); };
    return matrix(3, 3, GiNaC::lst{e("xx"), e("xy"), e("xz"), e("xy"), e("yy"), e("yz"), e("xz"), e("yz"), e("zz")});
  };
  const matrix Rb = rotation_about(0, p("a3"));  // the forearm's inertia axes in its frame
  const std::vector<Link> links{
      {R1, column(0, 0, 0), column(0, 0, p("c1z")), tensor("1"), p("m1")},
      {R2, o2, column(p("c2x"), p("c2y"), p("c2z")), tensor("2"), p("m2")},
      {R3, o3, column(p("c3x"), p("c3y"), p("c3z")), Rb.mul(tensor("3")).mul(Rb.transpose()), p("m3")}};

  auto dt = [&](const ex& e) { return mechgen::time_derivative(e, x.d.subsystems[0].coordinates); };
  ex T = 0, V = 0;
  for (const Link& l : links) {
    const matrix r = linear(l.origin.add(l.R.mul(l.com)));
    matrix rd(3, 1), Rd(3, 3);
    for (unsigned i = 0; i < 3; ++i) rd(i, 0) = dt(r(i, 0));
    for (unsigned i = 0; i < 3; ++i)
      for (unsigned j = 0; j < 3; ++j) Rd(i, j) = dt(l.R(i, j));
    const matrix W = linear(l.R.transpose().mul(Rd));  // [w]x in the body basis
    const matrix w = column(W(2, 1), W(0, 2), W(1, 0));
    T += ex(1) / 2 * l.m * rd.transpose().mul(rd)(0, 0) + ex(1) / 2 * w.transpose().mul(l.I).mul(w)(0, 0);
    V += l.m * p("g") * r(2, 0);  // gravity [0, 0, -g]
  }
  T = mechgen::linearize_trig(T, angles);
  matrix M(3, 3), v(3, 1), g(3, 1);
  GiNaC::exmap no_acceleration;
  for (const auto& c : q) no_acceleration[x.coordinate(c.name).acceleration] = 0;
  for (unsigned i = 0; i < 3; ++i) {
    const ex dT = T.diff(q[i].rate);
    for (unsigned j = 0; j < 3; ++j) M(i, j) = dT.diff(q[j].rate);
    v(i, 0) = mechgen::linearize_trig((dt(dT) - T.diff(q[i].symbol)).subs(no_acceleration), angles);
    g(i, 0) = V.diff(q[i].symbol);
  }
  EXPECT_TRUE(same(x.model.Mr, M, x)) << "M#";
  EXPECT_TRUE(same(x.model.vr, v, x)) << "v#";
  EXPECT_TRUE(same(x.model.gr, g, x)) << "g#";
}

TEST(SpatialDerivation, DeltaComplementSolvesTheVelocityConstraints) {
  const Derived x(MECHGEN_SOURCE_DIR "/mechanisms/delta.yaml");
  const mechgen::MechanismModel& m = x.model;
  ASSERT_EQ(m.phi.rows(), 3u);
  ASSERT_EQ(m.C.cols(), 3u);
  const matrix AC = m.A.mul(m.C);
  for (unsigned i = 0; i < AC.rows(); ++i)
    for (unsigned j = 0; j < AC.cols(); ++j) EXPECT_TRUE(GiNaC::normal(AC(i, j)).is_zero()) << "A C (" << i << "," << j << ")";
  // On the motion q' = C q#': A q'' + b = A (C q#'' + D) + b = A D + b = 0.
  GiNaC::exmap on_motion;
  matrix independent_rates(3, 1);
  for (unsigned j = 0; j < 3; ++j) independent_rates(j, 0) = m.coordinates[m.independent[j]].rate;
  const matrix rates = m.C.mul(independent_rates);
  for (unsigned k = 0; k < m.coordinates.size(); ++k) on_motion[m.coordinates[k].rate] = rates(k, 0);
  const matrix residual = m.A.mul(m.D).add(m.b);
  for (unsigned i = 0; i < 3; ++i)
    EXPECT_TRUE(GiNaC::normal(residual(i, 0).subs(on_motion)).is_zero()) << "A D + b, row " << i;
}

TEST(SpatialDerivation, TrigonometricReductionKeepsTheDeltaComplementsValue) {
  const Derived x(MECHGEN_SOURCE_DIR "/mechanisms/delta.yaml");
  const mechgen::TrigBasis basis = mechgen::make_trig_basis(x.angles());
  GiNaC::exmap at, back;
  double value = 0.11;
  for (std::size_t i = 0; i < basis.angles.size(); ++i, value += 0.17) {
    at[basis.angles[i]] = value;
    back[basis.s[i]] = GiNaC::sin(basis.angles[i]);
    back[basis.c[i]] = GiNaC::cos(basis.angles[i]);
  }
  for (const mechgen::Parameter& p : x.d.parameters) at[p.symbol] = p.default_value;
  // Each entry reduced several times: the flip depended on GiNaC's order inside one normalisation.
  for (int repeat = 0; repeat < 4; ++repeat)
    for (unsigned i = 0; i < x.model.C.rows(); ++i)
      for (unsigned j = 0; j < x.model.C.cols(); ++j) {
        const ex e = x.model.C(i, j);
        const double want = GiNaC::ex_to<GiNaC::numeric>(GiNaC::evalf(e.subs(at))).to_double();
        const ex reduced = mechgen::trig_reduce(e, basis).subs(back);
        const double got = GiNaC::ex_to<GiNaC::numeric>(GiNaC::evalf(reduced.subs(at))).to_double();
        EXPECT_NEAR(got, want, 1e-12 * std::max(1.0, std::abs(want))) << "C(" << i << "," << j << ")";
      }
}

TEST(SpatialDerivation, CounterMassesOnTheLegsCannotBalanceThePlatform) {
  std::ifstream in(MECHGEN_SOURCE_DIR "/mechanisms/delta_balanced.yaml");
  std::stringstream text;
  text << in.rdbuf();
  std::string source = text.str();
  const std::string only_legs = "  subsystems: [leg1, leg2, leg3]\n";
  const auto at = source.find(only_legs);
  ASSERT_NE(at, std::string::npos);
  source.erase(at, only_legs.size());
  const std::string file = MECHGEN_SOURCE_DIR "/mechanisms/delta_balanced.yaml";  // parts resolve beside it
  const mechgen::Description d = mechgen::parse_description(source, file);
  const mechgen::MechanismModel m = mechgen::derive_mechanism(d);
  try {
    mechgen::solve_balance(m);
    FAIL() << "balancing the whole Delta succeeded";
  } catch (const mechgen::DescriptionError& e) {
    EXPECT_NE(std::string(e.what()).find("the coefficient of z in the potential energy"), std::string::npos) << e.what();
  }
  // With the legs only, the closed form of each counter-mass's place.
  const Derived legs(file);
  const mechgen::BalanceSolution s = mechgen::solve_balance(legs.model);
  ASSERT_EQ(s.closed_forms.size(), 3u);
  const ex expected = -(legs.sym("ma") * legs.sym("lga") + legs.sym("mb") * legs.sym("la") / 2) / legs.sym("mc");
  for (const ex& c : s.closed_forms) EXPECT_TRUE(GiNaC::normal(c - expected).is_zero()) << c;
}

}  // namespace
