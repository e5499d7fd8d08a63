// exam_paper_five_bar — the five-bar's constraint matrices (docs/method.md §4.2: the paper's
// five-bar section as corrected in §6) from the generator's coupling of two rr-arm instances and
// an effector point, exactly.
#include "exam_support.hpp"

using GiNaC::ex;
using GiNaC::lst;
using GiNaC::matrix;
using GiNaC::symbol;
using mechgen::exam::same;

namespace {

struct FiveBar : mechgen::exam::Derived {
  FiveBar() : Derived(MECHGEN_SOURCE_DIR "/mechanisms/five_bar.yaml") {}
  // Leg i's Jacobian J_i = d(tip)/d(q_i1, q_i2) (docs/method.md §4.2).
  matrix J(int i) const {
    const ex l1 = sym("l1"), l2 = sym("l2");
    const ex a = sym("th" + std::to_string(i) + "1"), b = sym("th" + std::to_string(i) + "2");
    return matrix(2, 2, lst{-(l1 * sin(a) + l2 * sin(a + b)), -l2 * sin(a + b),
                            l1 * cos(a) + l2 * cos(a + b), l2 * cos(a + b)});
  }
  matrix J_inverse(int i) const {
    const ex l1 = sym("l1"), l2 = sym("l2");
    const ex a = sym("th" + std::to_string(i) + "1"), b = sym("th" + std::to_string(i) + "2");
    const ex det = l1 * l2 * sin(b);
    return matrix(2, 2, lst{l2 * cos(a + b) / det, l2 * sin(a + b) / det,
                            -(l1 * cos(a) + l2 * cos(a + b)) / det, -(l1 * sin(a) + l2 * sin(a + b)) / det});
  }
};

TEST(ExamPaperFiveBar, CoordinatesInThePapersOrder) {
  FiveBar f;
  std::vector<std::string> names;
  for (const auto& c : f.model.coordinates) names.push_back(c.name);
  EXPECT_EQ(names, (std::vector<std::string>{"x", "y", "th11", "th12", "th21", "th22"}));
  EXPECT_EQ(f.model.independent, (std::vector<int>{0, 1}));
}

TEST(ExamPaperFiveBar, ConstraintJacobianAsCorrected) {
  // docs/method.md §6, "Five-bar, constraints": A = [[I, -J1, 0], [I, 0, -J2]] (leg-2 rows as
  // corrected).
  FiveBar f;
  const matrix J1 = f.J(1), J2 = f.J(2);
  const matrix A(4, 6, lst{1, 0, -J1(0, 0), -J1(0, 1), 0, 0,
                           0, 1, -J1(1, 0), -J1(1, 1), 0, 0,
                           1, 0, 0, 0, -J2(0, 0), -J2(0, 1),
                           0, 1, 0, 0, -J2(1, 0), -J2(1, 1)});
  EXPECT_TRUE(same(f.model.A, A, f.angles()));
}

TEST(ExamPaperFiveBar, ConstraintBiasHasTheCorrectedSign) {
  // docs/method.md §6, "Five-bar, constraints": A q'' = -b with b = A' q' (the paper prints +b).
  FiveBar f;
  const ex l1 = f.sym("l1"), l2 = f.sym("l2");
  matrix b(4, 1);
  for (int i = 1; i <= 2; ++i) {
    const ex a = f.sym("th" + std::to_string(i) + "1"), c = f.sym("th" + std::to_string(i) + "2");
    const ex da = f.rate("th" + std::to_string(i) + "1"), dc = f.rate("th" + std::to_string(i) + "2");
    b(2 * (i - 1), 0) = l1 * cos(a) * da * da + l2 * cos(a + c) * (da + dc) * (da + dc);
    b(2 * (i - 1) + 1, 0) = l1 * sin(a) * da * da + l2 * sin(a + c) * (da + dc) * (da + dc);
  }
  EXPECT_TRUE(same(f.model.b, b, f.angles()));
  matrix printed(4, 1);  // the paper's sign: A q'' = +b
  for (unsigned i = 0; i < 4; ++i) printed(i, 0) = -b(i, 0);
  EXPECT_FALSE(same(f.model.b, printed, f.angles()));
}

TEST(ExamPaperFiveBar, ComplementHasTheInverseJacobianStructure) {
  // docs/method.md §4.2: C = [I; J1^-1; J2^-1], with the first row of J1^-1 as corrected in §6.
  FiveBar f;
  const matrix J1i = f.J_inverse(1), J2i = f.J_inverse(2);
  const matrix C(6, 2, lst{1, 0, 0, 1, J1i(0, 0), J1i(0, 1), J1i(1, 0), J1i(1, 1),
                           J2i(0, 0), J2i(0, 1), J2i(1, 0), J2i(1, 1)});
  EXPECT_TRUE(same(f.model.C, C, f.angles()));
  EXPECT_TRUE(same(f.model.A.mul(f.model.C), matrix(4, 2), f.angles()));
  // D = [0; J1^-1 b1; J2^-1 b2] (q'' = C q#'' + D).
  const matrix b1(2, 1, lst{f.model.b(0, 0), f.model.b(1, 0)}), b2(2, 1, lst{f.model.b(2, 0), f.model.b(3, 0)});
  const matrix D1 = J1i.mul(b1), D2 = J2i.mul(b2);
  EXPECT_TRUE(same(f.model.D, matrix(6, 1, lst{0, 0, D1(0, 0), D1(1, 0), D2(0, 0), D2(1, 0)}), f.angles()));
}

TEST(ExamPaperFiveBar, ActuationIsTheActuatedRowsOfC) {
  // Q = C^T E with E picking th11 and th21: Q = [[C31, C51], [C32, C52]] (docs/method.md §4.2).
  FiveBar f;
  const matrix& C = f.model.C;
  EXPECT_TRUE(same(f.model.Q, matrix(2, 2, lst{C(2, 0), C(4, 0), C(2, 1), C(4, 1)}), f.angles()));
}

}  // namespace
