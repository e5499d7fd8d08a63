// exam_paper_balancing — static balancing solved by the generator against the paper's (57)-(64)
// as corrected in docs/method.md §6, exactly; and the refusals of unknowns that cannot balance.
#include "balancing.hpp"
#include "diagnostic.hpp"
#include "load_description.hpp"
#include "mechanism_model.hpp"
#include "trig.hpp"

#include <gtest/gtest.h>

using GiNaC::ex;

namespace {

struct Balanced {
  explicit Balanced(const std::string& file)
      : d(mechgen::load_description(file)), model(mechgen::derive_mechanism(d)),
        solution(mechgen::solve_balance(model)), balanced(mechgen::balanced_model(model, solution)) {}
  mechgen::Description d;
  mechgen::MechanismModel model;
  mechgen::BalanceSolution solution;
  mechgen::MechanismModel balanced;
  ex sym(const std::string& name) const { return d.symbols.at(name); }
  ex closed_form(const std::string& name) const {
    for (std::size_t i = 0; i < solution.unknowns.size(); ++i)
      if (solution.unknowns[i].name == name) return solution.closed_forms[i];
    throw std::runtime_error("no unknown " + name);
  }
  std::vector<GiNaC::symbol> angles() const {
    std::vector<GiNaC::symbol> a;
    for (const auto& c : model.coordinates) a.push_back(c.symbol);
    return a;
  }
};

bool equal(const ex& a, const ex& b) { return GiNaC::normal(a - b).is_zero(); }

TEST(ExamPaperBalancing, RRCounterMassPositionsAreCorrected57) {
  Balanced b(MECHGEN_SOURCE_DIR "/mechanisms/rr_balanced.yaml");
  const ex l1 = b.sym("l1"), l2 = b.sym("l2"), lg1 = b.sym("lg1"), lg2 = b.sym("lg2");
  const ex m1 = b.sym("m1"), m2 = b.sym("m2"), M1 = b.sym("M1"), M2 = b.sym("M2");
  EXPECT_TRUE(equal(b.closed_form("L2"), -m2 * lg2 / M2));
  EXPECT_TRUE(equal(b.closed_form("L1"), -(m1 * lg1 + (M2 + m2) * l1) / M1));
  // docs/method.md §6, (57): the printed L1 = -(M2 l1 + m1 lg1 + m2 l2)/M1 is wrong (equal only
  // at l2 = l1).
  EXPECT_FALSE(equal(b.closed_form("L1"), -(M2 * l1 + m1 * lg1 + m2 * l2) / M1));
  EXPECT_TRUE(b.solution.fixed_by.empty());
}

TEST(ExamPaperBalancing, BalancedRRHasTheConstantMassMatrix58to59AndNoVelocityTerms) {
  Balanced b(MECHGEN_SOURCE_DIR "/mechanisms/rr_balanced.yaml");
  const ex l1 = b.sym("l1"), lg1 = b.sym("lg1"), lg2 = b.sym("lg2"), m1 = b.sym("m1"), m2 = b.sym("m2");
  const ex M1 = b.sym("M1"), M2 = b.sym("M2"), Jz1 = b.sym("Jz1"), Jz2 = b.sym("Jz2");
  const ex M11 = Jz1 + Jz2 + m1 * lg1 * lg1 + (M2 + m2) * l1 * l1 + m2 * (M2 + m2) * lg2 * lg2 / M2 +
                 GiNaC::pow(m1 * lg1 + (M2 + m2) * l1, 2) / M1;  // (58) as corrected
  const ex M12 = Jz2 + m2 * (M2 + m2) * lg2 * lg2 / M2;           // (59)
  const auto& Mr = b.balanced.Mr;
  EXPECT_TRUE(equal(Mr(0, 0), M11)) << Mr(0, 0);
  EXPECT_TRUE(equal(Mr(0, 1), M12));
  EXPECT_TRUE(equal(Mr(1, 0), M12));
  EXPECT_TRUE(equal(Mr(1, 1), M12));
  for (unsigned i = 0; i < 2; ++i) {
    EXPECT_TRUE(b.balanced.vr(i, 0).is_zero()) << b.balanced.vr(i, 0);  // (60)-(63): exactly 0
    // Consistency only: a wholly balanced model's g# is set to 0 by construction (the check that
    // can fail is the one below, on the unbalanced g#).
    EXPECT_TRUE(b.balanced.gr(i, 0).is_zero());
  }
  EXPECT_EQ(b.solution.mass_matrix_constant, std::optional<bool>(true));
  EXPECT_EQ(b.solution.velocity_terms_vanish, std::optional<bool>(true));
  // Independently of the shortcut g# = 0: the unbalanced g# = C^T g with the solution put in.
  GiNaC::exmap put_in{{b.sym("L1"), b.closed_form("L1")}, {b.sym("L2"), b.closed_form("L2")}};
  for (unsigned i = 0; i < 2; ++i)
    EXPECT_TRUE(mechgen::is_identically_zero(b.model.gr(i, 0).subs(put_in), b.angles()));
}

TEST(ExamPaperBalancing, FiveBarSharesThePayloadEquallyBetweenTheLegs) {
  Balanced b(MECHGEN_SOURCE_DIR "/mechanisms/five_bar_balanced.yaml");
  const ex l1 = b.sym("l1"), l2 = b.sym("l2"), lg1 = b.sym("lg1"), lg2 = b.sym("lg2");
  const ex m1 = b.sym("m1"), m2 = b.sym("m2"), mP = b.sym("mP");
  for (const char* leg : {"1", "2"}) {
    const std::string i = leg;
    const ex Mprox = b.sym("M" + i + "1"), Mdist = b.sym("M" + i + "2");
    // Each leg carries half the payload at its tip: the rr balance with m2 lg2 + mP/2 l2 on link 2.
    EXPECT_TRUE(equal(b.closed_form("L" + i + "2"), -(m2 * lg2 + mP / 2 * l2) / Mdist));
    EXPECT_TRUE(equal(b.closed_form("L" + i + "1"), -(m1 * lg1 + (m2 + Mdist + mP / 2) * l1) / Mprox));
  }
  ASSERT_EQ(b.solution.fixed_by.size(), 1u);
  EXPECT_NE(b.solution.fixed_by[0].find("shared equally"), std::string::npos);
  // The balanced model's g# is 0 by construction; the unbalanced g# = C^T g with the closed forms
  // put in must vanish identically (in every coordinate: C^T A^T = 0 holds off the constraints too).
  GiNaC::exmap put_in;
  for (const auto& u : b.solution.unknowns) put_in[u.symbol] = b.closed_form(u.name);
  for (unsigned i = 0; i < b.model.gr.rows(); ++i)
    EXPECT_TRUE(mechgen::is_identically_zero(b.model.gr(i, 0).subs(put_in), b.angles())) << "g#[" << i << "]";
}

std::string error_of(const std::string& file) {
  try {
    Balanced b(file);
  } catch (const mechgen::DescriptionError& e) {
    return e.formatted();
  }
  return "";
}

TEST(ExamPaperBalancing, UnknownsThatCannotBalanceAreRefusedNamingTheCondition) {
  // Only L1 unknown: link 2's counter-mass stays where it is, and M2 L2 + m2 lg2 = 0 is unmet.
  const std::string e = error_of(MECHGEN_TEST_DATA_DIR "/balance/rr_only_L1.yaml");
  EXPECT_NE(e.find("rr_only_L1.yaml:47:1: error: cannot balance with unknowns [L1]: the condition "
                   "g*L2*M2 + g*lg2*m2 = 0"), std::string::npos) << e;
  EXPECT_NE(e.find("cannot be met"), std::string::npos) << e;
}

TEST(ExamPaperBalancing, AFamilyWithAFreeParameterNamesIt) {
  // Two counter-masses on link 2 for one condition: L2 and L3 trade off.
  const std::string e = error_of(MECHGEN_TEST_DATA_DIR "/balance/rr_two_on_link2.yaml");
  EXPECT_NE(e.find("error: balancing leaves a family of solutions: L3 free; fix them with balance.fix"),
            std::string::npos) << e;
}

}  // namespace
