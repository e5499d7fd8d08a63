// exam_paper_rr — the generator's derivation of the paper's RR arm and point mass against the
// paper's equations as corrected in docs/method.md §6, exactly (differences reduce to zero
// modulo sin^2 + cos^2 = 1). Numbers in the test names are the paper's equation numbers.
#include "exam_support.hpp"

using GiNaC::ex;
using GiNaC::lst;
using GiNaC::matrix;
using GiNaC::symbol;
using mechgen::exam::same;

namespace {

struct RR : mechgen::exam::Derived {
  RR() : Derived(MECHGEN_SOURCE_DIR "/mechanisms/rr.yaml") {}
  const mechgen::SubsystemModel& arm = model.subsystems.at(0);
  ex p(const std::string& name) const {
    for (const auto& qv : arm.p)
      if (qv.name == name) return qv.p;
    throw std::runtime_error("no quasi-velocity " + name);
  }
  ex rate(int i) const { return d.subsystems[0].coordinates[static_cast<std::size_t>(i)].rate; }
  ex acceleration(int i) const {
    return d.subsystems[0].coordinates[static_cast<std::size_t>(i)].acceleration;
  }
};

TEST(ExamPaperRR, QuasiVelocitiesAreThePapers21to22) {
  RR rr;
  std::vector<std::string> names;
  for (const auto& qv : rr.arm.p) names.push_back(qv.name);
  EXPECT_EQ(names, (std::vector<std::string>{"w1", "w2", "vx_link1", "vy_link1", "vx_link2", "vy_link2"}));
}

TEST(ExamPaperRR, PsiUpsilonAndGamma_25_26_31) {
  RR rr;
  const ex l1 = rr.sym("l1"), lg1 = rr.sym("lg1"), lg2 = rr.sym("lg2");
  const ex th1 = rr.sym("th1"), th2 = rr.sym("th2");
  const ex c1 = cos(th1), s1 = sin(th1), c2 = cos(th2), s2 = sin(th2);
  const ex c12 = cos(th1 + th2), s12 = sin(th1 + th2);
  EXPECT_TRUE(same(rr.arm.Psi, matrix(2, 2, lst{1, 0, 1, 1}), rr.angles()));
  EXPECT_TRUE(same(rr.arm.Psi_inv, matrix(2, 2, lst{1, 0, -1, 1}), rr.angles()));
  EXPECT_TRUE(same(rr.arm.Upsilon, matrix(4, 2, lst{0, 0, lg1, 0, l1 * s2, 0, l1 * c2 + lg2, lg2}), rr.angles()));
  // Gamma = blockdiag(Psi^-1, R1, R2) with q = [th1, th2, x1, y1, x2, y2] (31).
  const matrix Gamma(6, 6, lst{1, 0, 0, 0, 0, 0,  -1, 1, 0, 0, 0, 0,
                               0, 0, c1, -s1, 0, 0,  0, 0, s1, c1, 0, 0,
                               0, 0, 0, 0, c12, -s12,  0, 0, 0, 0, s12, c12});
  EXPECT_TRUE(same(rr.arm.Gamma, Gamma, rr.angles()));
}

TEST(ExamPaperRR, ConstraintMatricesAndBias_28_29) {
  RR rr;
  const ex l1 = rr.sym("l1"), lg1 = rr.sym("lg1"), lg2 = rr.sym("lg2");
  const ex c2 = cos(rr.sym("th2")), s2 = sin(rr.sym("th2"));
  const matrix A(4, 6, lst{0, 0, -1, 0, 0, 0,  lg1, 0, 0, -1, 0, 0,
                           l1 * s2, 0, 0, 0, -1, 0,  l1 * c2, lg2, 0, 0, 0, -1});
  EXPECT_TRUE(same(rr.arm.A, A, rr.angles()));
  const matrix C(6, 2, lst{1, 0,  0, 1,  0, 0,  lg1, 0,  l1 * s2, 0,  l1 * c2, lg2});
  EXPECT_TRUE(same(rr.arm.C, C, rr.angles()));
  EXPECT_TRUE(same(rr.arm.A.mul(rr.arm.C), matrix(4, 2), rr.angles()));
  const ex p1 = rr.p("w1"), p2 = rr.p("w2");
  // b of docs/method.md §4.1.
  const matrix b(4, 1, lst{0, 0, l1 * c2 * p1 * (p2 - p1), -l1 * s2 * p1 * (p2 - p1)});
  EXPECT_TRUE(same(rr.arm.b, b, rr.angles()));
}

TEST(ExamPaperRR, MassMatrixVelocityTermsGravity_38_39_40) {
  RR rr;
  const ex m1 = rr.sym("m1"), m2 = rr.sym("m2"), g = rr.sym("g");
  const ex th1 = rr.sym("th1"), th2 = rr.sym("th2");
  const ex wz1 = rr.p("w1"), wz2 = rr.p("w2");
  const ex vx1 = rr.p("vx_link1"), vy1 = rr.p("vy_link1"), vx2 = rr.p("vx_link2"), vy2 = rr.p("vy_link2");
  matrix M(6, 6);
  const ex diagonal[] = {rr.sym("Jz1"), rr.sym("Jz2"), m1, m1, m2, m2};
  for (unsigned i = 0; i < 6; ++i) M(i, i) = diagonal[i];
  EXPECT_TRUE(same(rr.arm.M, M, rr.angles()));
  const matrix v(6, 1, lst{0, 0, -m1 * wz1 * vy1, m1 * wz1 * vx1, -m2 * wz2 * vy2, m2 * wz2 * vx2});
  EXPECT_TRUE(same(rr.arm.v, v, rr.angles()));
  const matrix gv(6, 1, lst{0, 0, g * m1 * sin(th1), g * m1 * cos(th1), g * m2 * sin(th1 + th2), g * m2 * cos(th1 + th2)});
  EXPECT_TRUE(same(rr.arm.g, gv, rr.angles()));
}

TEST(ExamPaperRR, PrintedEq41IsWrongWhereErrataSays) {
  // docs/method.md §6: (41) prints m1 wz1 vy1 as the 4th velocity entry and g m1 s12 as the 5th
  // gravity entry; the derivation gives m1 wz1 vx1 and g m2 s12 (as in (39), (40)).
  RR rr;
  const ex printed_v4 = rr.sym("m1") * rr.p("w1") * rr.p("vy_link1");
  const ex printed_g5 = rr.sym("g") * rr.sym("m1") * sin(rr.sym("th1") + rr.sym("th2"));
  EXPECT_FALSE(mechgen::is_identically_zero(rr.arm.v(3, 0) - printed_v4, rr.angles()));
  EXPECT_FALSE(mechgen::is_identically_zero(rr.arm.g(4, 0) - printed_g5, rr.angles()));
}

TEST(ExamPaperRR, JointSpaceModelRewrittenEq47) {
  RR rr;
  const ex l1 = rr.sym("l1"), lg1 = rr.sym("lg1"), lg2 = rr.sym("lg2");
  const ex m1 = rr.sym("m1"), m2 = rr.sym("m2"), Jz1 = rr.sym("Jz1"), Jz2 = rr.sym("Jz2"), g = rr.sym("g");
  const ex th1 = rr.sym("th1"), th2 = rr.sym("th2"), d1 = rr.rate(0), d2 = rr.rate(1);
  const ex c2 = cos(th2), s2 = sin(th2);
  const matrix Mh(2, 2, lst{Jz1 + Jz2 + m1 * lg1 * lg1 + m2 * (l1 * l1 + 2 * l1 * lg2 * c2 + lg2 * lg2),
                            Jz2 + m2 * lg2 * (l1 * c2 + lg2),
                            Jz2 + m2 * lg2 * (l1 * c2 + lg2), Jz2 + m2 * lg2 * lg2});
  const matrix vh(2, 1, lst{-m2 * l1 * lg2 * s2 * (2 * d1 * d2 + d2 * d2), m2 * l1 * lg2 * s2 * d1 * d1});
  const matrix gh(2, 1, lst{g * (m1 * lg1 * cos(th1) + m2 * (l1 * cos(th1) + lg2 * cos(th1 + th2))),
                            g * m2 * lg2 * cos(th1 + th2)});
  EXPECT_TRUE(same(rr.model.Mr, Mh, rr.angles()));
  EXPECT_TRUE(same(rr.model.vr, vh, rr.angles()));
  EXPECT_TRUE(same(rr.model.gr, gh, rr.angles()));
  // g# = Psi^T C^T g (35 projected) equals the gradient of Ep that the kernels use.
  EXPECT_TRUE(same(rr.arm.Psi.transpose().mul(rr.arm.C.transpose()).mul(rr.arm.g), gh, rr.angles()));
}

TEST(ExamPaperRR, GibbsAppellInJointSpace) {
  // Independent route: S written in (q, q', q'') by p = C Psi q', p' = C (Psi q'' + Psi' q') + D.
  // Gibbs-Appell: dS/dq'' = M# q'' + v#, so M# is the Hessian of S and v# its gradient at q'' = 0.
  RR rr;
  const auto& a = rr.arm;
  GiNaC::exmap on_motion;
  const matrix qd(2, 1, lst{rr.rate(0), rr.rate(1)}), qdd(2, 1, lst{rr.acceleration(0), rr.acceleration(1)});
  const matrix p = a.C.mul(a.Psi).mul(qd);
  matrix D(6, 1);
  for (unsigned i = 0; i < 4; ++i) D(2 + i, 0) = a.b(i, 0);
  const matrix pd = a.C.mul(a.Psi.mul(qdd)).add(D);  // Psi is constant here
  for (unsigned i = 0; i < 6; ++i) {
    on_motion[a.p[i].p] = p(i, 0);
    on_motion[a.p[i].p_rate] = pd(i, 0);
  }
  // D holds p symbols itself: substitute twice.
  const ex S = a.S.subs(on_motion).subs(on_motion);
  matrix H(2, 2), grad(2, 1);
  GiNaC::exmap at_rest{{rr.acceleration(0), 0}, {rr.acceleration(1), 0}};
  for (unsigned i = 0; i < 2; ++i) {
    const symbol ai = GiNaC::ex_to<symbol>(rr.acceleration(static_cast<int>(i)));
    grad(i, 0) = S.diff(ai).subs(at_rest);
    for (unsigned j = 0; j < 2; ++j)
      H(i, j) = S.diff(ai).diff(GiNaC::ex_to<symbol>(rr.acceleration(static_cast<int>(j))));
  }
  EXPECT_TRUE(same(H, rr.model.Mr, rr.angles()));
  EXPECT_TRUE(same(grad, rr.model.vr, rr.angles()));
}

TEST(ExamPaperPointMass, Eq44) {
  const auto d = mechgen::load_description(MECHGEN_SOURCE_DIR "/mechanisms/point_mass.yaml");
  const auto model = mechgen::derive_mechanism(d);
  const ex m = d.symbols.at("m"), g = d.symbols.at("g");
  const std::vector<symbol> none;
  EXPECT_TRUE(same(model.Mr, matrix(2, 2, lst{m, 0, 0, m}), none));
  EXPECT_TRUE(same(model.vr, matrix(2, 1), none));
  EXPECT_TRUE(same(model.gr, matrix(2, 1, lst{0, m * g}), none));
  EXPECT_TRUE(same(model.subsystems[0].C, matrix(2, 2, lst{1, 0, 0, 1}), none));
  EXPECT_TRUE(same(model.Q, matrix(2, 2, lst{1, 0, 0, 1}), none));
}

}  // namespace
