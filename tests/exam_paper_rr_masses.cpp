// exam_paper_rr_masses — the rr arm coupled to two counter-masses (the paper's eqs. 48-56;
// docs/method.md §3, §6): the reduced model of the coupled mechanism equals the paper's (49)-(56)
// exactly.
#include "exam_support.hpp"

using GiNaC::ex;
using GiNaC::lst;
using GiNaC::matrix;
using GiNaC::symbol;

namespace {

struct RRMasses : mechgen::exam::Derived {
  RRMasses() : Derived(MECHGEN_SOURCE_DIR "/mechanisms/rr_masses.yaml") {}
};

bool zero(const ex& e, const std::vector<symbol>& angles) { return mechgen::is_identically_zero(e, angles); }

TEST(ExamPaperRRMasses, ReducedModel_49_to_56) {
  RRMasses r;
  const ex l1 = r.sym("l1"), lg1 = r.sym("lg1"), lg2 = r.sym("lg2"), m1 = r.sym("m1"), m2 = r.sym("m2");
  const ex Jz1 = r.sym("Jz1"), Jz2 = r.sym("Jz2"), g = r.sym("g");
  const ex M1 = r.sym("M1"), M2 = r.sym("M2"), L1 = r.sym("L1"), L2 = r.sym("L2");
  const ex th1 = r.sym("th1"), th2 = r.sym("th2"), d1 = r.rate("th1"), d2 = r.rate("th2");
  const ex c1 = cos(th1), c2 = cos(th2), s2 = sin(th2), c12 = cos(th1 + th2);
  const ex k = M2 * L2 + m2 * lg2;
  const matrix Mh(2, 2, lst{Jz1 + Jz2 + M1 * L1 * L1 + M2 * L2 * L2 + m1 * lg1 * lg1 + m2 * lg2 * lg2 +
                                (M2 + m2) * l1 * l1 + 2 * l1 * c2 * k,
                            Jz2 + M2 * L2 * (l1 * c2 + L2) + m2 * lg2 * (l1 * c2 + lg2),
                            Jz2 + M2 * L2 * (l1 * c2 + L2) + m2 * lg2 * (l1 * c2 + lg2),
                            Jz2 + M2 * L2 * L2 + m2 * lg2 * lg2});
  const matrix vh(2, 1, lst{-k * l1 * s2 * d2 * (2 * d1 + d2), k * l1 * s2 * d1 * d1});
  const matrix gh(2, 1, lst{g * ((M1 * L1 + m1 * lg1 + (M2 + m2) * l1) * c1 + k * c12), g * k * c12});
  ASSERT_EQ(r.model.Mr.rows(), 2u);
  for (unsigned i = 0; i < 2; ++i) {
    EXPECT_TRUE(zero(r.model.vr(i, 0) - vh(i, 0), r.angles())) << "v#" << i + 1 << ": " << r.model.vr(i, 0);
    EXPECT_TRUE(zero(r.model.gr(i, 0) - gh(i, 0), r.angles())) << "g#" << i + 1 << ": " << r.model.gr(i, 0);
    for (unsigned j = 0; j < 2; ++j)
      EXPECT_TRUE(zero(r.model.Mr(i, j) - Mh(i, j), r.angles())) << "M#" << i + 1 << j + 1;
  }
}

TEST(ExamPaperRRMasses, ComplementSpansTheNullSpaceOfA) {
  RRMasses r;
  const matrix AC = r.model.A.mul(r.model.C);
  for (unsigned i = 0; i < AC.rows(); ++i)
    for (unsigned j = 0; j < AC.cols(); ++j) EXPECT_TRUE(zero(AC(i, j), r.angles())) << i << "," << j;
}

}  // namespace
