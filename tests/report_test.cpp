// report_test.cpp — the derivation report (mechgen --report): the paper's quantities in its
// LaTeX (rr's M#, the balanced rr's counter-mass positions and constant M#), the term-count
// threshold, names and signs printed one way, and the same text whatever GiNaC's order.
#include "balancing.hpp"
#include "latex.hpp"
#include "load_description.hpp"
#include "mechanism_model.hpp"
#include "report.hpp"

#include <gtest/gtest.h>

#include <regex>
#include <vector>
#include <string>

namespace mechgen {
namespace {

using GiNaC::ex;

std::string report_of(const std::string& file) {
  const Description d = load_description(MECHGEN_SOURCE_DIR "/mechanisms/" + file);
  const MechanismModel m = derive_mechanism(d);
  if (!d.balance) return derivation_report(m, nullptr, nullptr, file);
  const BalanceSolution s = solve_balance(m);
  const MechanismModel b = balanced_model(m, s);
  return derivation_report(m, &s, &b, file);
}

// The text from the heading that starts with `title` to the next section heading.
std::string section(const std::string& report, const std::string& title) {
  const std::size_t start = report.find(title);
  if (start == std::string::npos) return "";
  const std::size_t end = report.find("\n## ", start + 1);
  return report.substr(start, end == std::string::npos ? std::string::npos : end - start);
}

TEST(Report, RRReducedMassMatrixIsTheSeeds) {
  const std::string reduced = section(report_of("rr.yaml"), ". Reduced model");
  ASSERT_FALSE(reduced.empty());
  // Seed, below (47): M#11 = Jz1 + Jz2 + m1 lg1^2 + m2 (l1^2 + 2 l1 lg2 c2 + lg2^2),
  // M#12 = M#21 = Jz2 + m2 lg2 (l1 c2 + lg2), M#22 = Jz2 + m2 lg2^2.
  const std::string m11 = "J_{z1} + J_{z2} + 2 l_{1} l_{g2} m_{2} \\cos(\\theta_{2}) + l_{1}^{2} m_{2} + "
                          "l_{g1}^{2} m_{1} + l_{g2}^{2} m_{2}";
  const std::string m12 = "J_{z2} + l_{1} l_{g2} m_{2} \\cos(\\theta_{2}) + l_{g2}^{2} m_{2}";
  const std::string m22 = "J_{z2} + l_{g2}^{2} m_{2}";
  EXPECT_NE(reduced.find("M^{\\#} = \\left[\\begin{array}{cc} " + m11 + " & " + m12 + " \\\\ " + m12 + " & " + m22 +
                         " \\end{array}\\right]"),
            std::string::npos)
      << reduced;
  // v#2 = m2 l1 lg2 s2 th1'^2, with the rates as dotted thetas.
  EXPECT_NE(reduced.find("\\\\ l_{1} l_{g2} m_{2} \\sin(\\theta_{2}) \\dot{\\theta}_{1}^{2} \\end{array}\\right]"),
            std::string::npos)
      << reduced;
}

TEST(Report, BalancedRRGivesTheCorrectedSolution57AndConstantMassMatrix59) {
  const std::string report = report_of("rr_balanced.yaml");
  const std::string balancing = section(report, ". Static balancing");
  ASSERT_FALSE(balancing.empty());
  // The paper's (57) as corrected (docs/method.md §6): L1 = -(m1 lg1 + (M2 + m2) l1) / M1, L2 = -m2 lg2 / M2.
  EXPECT_NE(balancing.find("L_{1} &= -\\frac{M_{2} l_{1} + l_{1} m_{2} + l_{g1} m_{1}}{M_{1}}"), std::string::npos)
      << balancing;
  EXPECT_NE(balancing.find("L_{2} &= -\\frac{l_{g2} m_{2}}{M_{2}}"), std::string::npos) << balancing;
  // One of the conditions solved: the coefficient of y1 fixes the multiplier of cm1's y coupling.
  EXPECT_NE(balancing.find("y_{1}: &\\quad M_{1} g + \\lambda_{2} = 0"), std::string::npos) << balancing;
  EXPECT_NE(balancing.find("the mass matrix is constant; the velocity terms vanish"), std::string::npos);
  // (59): M#12 = M#21 = M#22 = Jz2 + m2 (M2 + m2) lg2^2 / M2, and v# = g# = 0 (60)-(63).
  const std::string balanced = section(report, ". Balanced reduced model");
  EXPECT_NE(balanced.find("M^{\\#}_{1,2} = M^{\\#}_{2,1} = M^{\\#}_{2,2} &= "
                          "J_{z2} + \\frac{l_{g2}^{2} m_{2}^{2}}{M_{2}} + l_{g2}^{2} m_{2}"),
            std::string::npos)
      << balanced;
  EXPECT_NE(balanced.find("v^{\\#} = \\left[\\begin{array}{c} 0 \\\\ 0 \\end{array}\\right]"), std::string::npos) << balanced;
  EXPECT_NE(balanced.find("g^{\\#} = \\left[\\begin{array}{c} 0 \\\\ 0 \\end{array}\\right]"), std::string::npos) << balanced;
}

// The result first: a summary before section 1 with the model's shape and the balancing
// solution at the defaults; the parameter table with units and the unknowns marked.
TEST(Report, BalancedRRSummaryComesFirstAndTheTableMarksTheUnknowns) {
  const std::string report = report_of("rr_balanced.yaml");
  const std::size_t summary = report.find("\n## Summary\n"), first = report.find("\n## 1. Mechanism\n");
  ASSERT_NE(summary, std::string::npos);
  ASSERT_LT(summary, first);
  const std::string head = report.substr(summary, first - summary);
  EXPECT_NE(head.find("6 coordinates, 4 constraint equations (section 5), 2 independent: $\\theta_{1}$ (rad), "
                      "$\\theta_{2}$ (rad)"),
            std::string::npos)
      << head;
  EXPECT_NE(head.find("$M^{\\#}$ 2 × 2, $v^{\\#}$ and $g^{\\#}$ 2 × 1, $Q$ 2 × 2"), std::string::npos) << head;
  EXPECT_NE(head.find("with it $g^{\\#} = 0$ exactly"), std::string::npos) << head;
  // (57) at the defaults: L1 = -(1.2 * 0.25 + 0.25 * 0.8 + 0.1 * 1.0) / 2.5 = -0.24, L2 = -0.12 * 0.8 / 1.2 = -0.08.
  EXPECT_NE(head.find("L_{1} &= -\\frac{M_{2} l_{1} + l_{1} m_{2} + l_{g1} m_{1}}{M_{1}} \\approx -0.24"), std::string::npos)
      << head;
  EXPECT_NE(head.find("L_{2} &= -\\frac{l_{g2} m_{2}}{M_{2}} \\approx -0.08"), std::string::npos) << head;
  const std::string table = section(report, ". Mechanism");
  EXPECT_NE(table.find("| `L1` | $L_{1}$ | $\\mathrm{m}$ | -0.15 | **unknown**, balanced -0.24 |"), std::string::npos)
      << table;
  EXPECT_NE(table.find("| `M1` | $M_{1}$ | $\\mathrm{kg}$ | 2.5 | |"), std::string::npos) << table;
  EXPECT_NE(table.find("| `Jz1` | $J_{z1}$ | $\\mathrm{kg\\,m^{2}}$ | 0.006 | |"), std::string::npos) << table;
  EXPECT_NE(table.find("| `g` | $g$ | $\\mathrm{m/s^{2}}$ | 9.81 | |"), std::string::npos) << table;
}

TEST(Report, FiveBarComplementIsTheInverseLegJacobianAndLargeEntriesAreCounted) {
  const std::string report = report_of("five_bar.yaml");
  // docs/method.md §4.2: C = [I; J1^-1; J2^-1], J1^-1 = 1/(l1 l2 s12) [[l2 c112, l2 s112], ...].
  EXPECT_NE(report.find("\\\\ \\frac{\\cos(\\theta_{11} + \\theta_{12})}{l_{1} \\sin(\\theta_{12})} & "
                        "\\frac{\\sin(\\theta_{11} + \\theta_{12})}{l_{1} \\sin(\\theta_{12})} \\\\"),
            std::string::npos);
  // v# has hundreds of terms: given by its count, which is above the threshold.
  const std::string reduced = section(report, ". Reduced model");
  std::smatch match;
  const std::regex counted(R"(v\^\{\\#\} = \\left\[\\begin\{array\}\{c\} \\text\{\((\d+) terms\)\})");
  ASSERT_TRUE(std::regex_search(reduced, match, counted)) << reduced;
  EXPECT_GT(std::stoul(match[1].str()), report_max_terms);
}

// Spatial: frames by their rotation matrices, bodies by their tensors; the Delta's legs balanced
// alone, its g# the platform's weight.
TEST(Report, SpatialFramesTensorsAndTheDeltasLegsBalancedAlone) {
  const std::string arm = report_of("spatial_arm.yaml");
  EXPECT_NE(arm.find("R_{\\mathrm{upper}} &= \\left[\\begin{array}{ccc} \\cos(\\theta_{1}) \\cos(\\theta_{2}) & -\\sin(\\theta_{1}) & "
                     "\\cos(\\theta_{1}) \\sin(\\theta_{2})"),
            std::string::npos);
  EXPECT_EQ(arm.find("\\theta_{\\mathrm{upper}}"), std::string::npos);  // no planar absolute angle
  EXPECT_NE(arm.find("in the frame's axes turned by $a_{3}$ about $(1, 0, 0)$"), std::string::npos);
  const std::string delta = report_of("delta_balanced.yaml");
  const std::string balancing = section(delta, ". Static balancing");
  EXPECT_NE(balancing.find("Only the weight of `leg1`, `leg2`, `leg3` is balanced"), std::string::npos) << balancing;
  EXPECT_NE(balancing.find("L_{c1} &= -\\frac{l_{a} m_{b} + 2 l_{ga} m_{a}}{2 m_{c}}"), std::string::npos) << balancing;
  const std::string balanced = section(delta, ". Balanced reduced model");
  EXPECT_NE(balanced.find("g^{\\#} = \\left[\\begin{array}{c} 0 \\\\ 0 \\\\ \\frac{3}{2} g m_{b} + g m_{p} \\end{array}\\right]"),
            std::string::npos);
}

TEST(Report, SameTextWhateverTheSymbolOrder) {
  // Every load makes new symbols, which changes GiNaC's operand order; not the report's.
  EXPECT_EQ(report_of("rr_masses.yaml"), report_of("rr_masses.yaml"));
  EXPECT_EQ(report_of("five_bar.yaml"), report_of("five_bar.yaml"));
}

// The math displays of a report (the text between $$ lines).
std::vector<std::string> displays(const std::string& report) {
  std::vector<std::string> out;
  for (std::size_t at = report.find("$$\n"); at != std::string::npos;) {
    const std::size_t end = report.find("\n$$", at + 3);
    out.push_back(report.substr(at + 3, end - at - 3));
    at = report.find("$$\n", end + 3);
  }
  return out;
}

// Every display of the Delta's reduced model (entries of hundreds of terms, fractions of long
// sums) is numbered in order, shorter than the forges' limit, and made of lines that fit.
TEST(Report, DisplaysAreNumberedShortAndBrokenIntoLinesThatFit) {
  const std::string report = report_of("delta_balanced.yaml");
  const std::vector<std::string> shown = displays(report);
  ASSERT_GT(shown.size(), 50u);
  for (std::size_t k = 0; k < shown.size(); ++k) {
    const std::string& d = shown[k];
    EXPECT_LE(d.size(), report_max_math_chars) << d;
    std::string tag = " \\tag{";
    tag += std::to_string(k + 1);
    tag += "}";
    EXPECT_EQ(d.substr(d.size() - std::min(d.size(), tag.size())), tag);
    std::size_t start = 0;
    for (std::size_t end; start < d.size(); start = end + 1) {
      end = std::min(d.find('\n', start), d.size());
      const std::string row = d.substr(start, end - start);
      // An array's width is its widest row's, which latex_width does not measure (the report
      // does, cell by cell; the report_pdf tests see the typeset result).
      if (row.rfind("\\begin{aligned}", 0) == 0 || row.rfind("\\end{aligned}", 0) == 0 ||
          row.find("\\begin{array}") != std::string::npos)
        continue;
      EXPECT_LE(latex_width(row), report_line_width + 4) << row;  // + the "&" row's "\\"
    }
  }
  // The sentence before the subsystems' joint-space model closes its math ("= $" would not).
  EXPECT_EQ(report.find("= $ "), std::string::npos);
}

TEST(Latex, WidthCountsWhatIsTypeset) {
  EXPECT_DOUBLE_EQ(latex_width("a b"), 2);
  EXPECT_DOUBLE_EQ(latex_width("a + b"), 4);
  EXPECT_DOUBLE_EQ(latex_width("l_{g2}"), 1 + 0.7 * 2);
  EXPECT_DOUBLE_EQ(latex_width("\\frac{a b c}{d}"), 3.4);
  EXPECT_DOUBLE_EQ(latex_width("\\dot{\\theta}_{1}"), 1.7);
  EXPECT_DOUBLE_EQ(latex_width("\\left[\\begin{array}{cc} a & b \\end{array}\\right]"), 4);
}

TEST(Latex, LongSumsAndProductsBreakAtTheirSignsWithinTheWidth) {
  ex sum = 0;
  for (int i = 0; i < 30; ++i) {
    std::string name = "x";
    name += std::to_string(i);
    sum += GiNaC::symbol(name);
  }
  const GiNaC::symbol a("a"), b("b");
  LatexPrinter tex;
  for (const ex& e : {sum, a * sum, sum / (a + b)}) {
    const std::vector<std::string> lines = tex.lines(e, 30);
    ASSERT_GT(lines.size(), 2u) << e;
    for (std::size_t k = 0; k < lines.size(); ++k) {
      EXPECT_LE(latex_width(lines[k]), 30 + 12) << lines[k];  // + a \frac{1}{a + b} \Bigl( in front
      if (k > 0) {
        EXPECT_TRUE(lines[k].rfind("+ ", 0) == 0 || lines[k].rfind("- ", 0) == 0) << lines[k];
      }
    }
  }
  // Broken or not, the terms are the same, in the same order.
  std::string joined;
  for (const std::string& l : tex.lines(sum, 30)) joined += (joined.empty() ? "" : " ") + l;
  EXPECT_EQ(joined, tex(sum));
  EXPECT_EQ(tex.lines(a * sum, 30).front().rfind("a \\bigl(x_{0} + ", 0), 0u);
  EXPECT_EQ(tex.lines(sum / (a + b), 30).front().rfind("\\frac{1}{a + b} \\Bigl(x_{0} + ", 0), 0u);
  EXPECT_EQ(tex.lines(a + b, 30), std::vector<std::string>{"a + b"});
}

TEST(Latex, NamesFollowTheSeedsNotation) {
  EXPECT_EQ(latex_name("th1"), "\\theta_{1}");
  EXPECT_EQ(latex_name("th12"), "\\theta_{12}");
  EXPECT_EQ(latex_name("th1'"), "\\dot{\\theta}_{1}");
  EXPECT_EQ(latex_name("th1''"), "\\ddot{\\theta}_{1}");
  EXPECT_EQ(latex_name("Jz1"), "J_{z1}");
  EXPECT_EQ(latex_name("lg1"), "l_{g1}");
  EXPECT_EQ(latex_name("M1"), "M_{1}");
  EXPECT_EQ(latex_name("lambda2"), "\\lambda_{2}");
  EXPECT_EQ(latex_name("m_leg"), "m_{\\mathrm{leg}}");
  EXPECT_EQ(latex_name("g"), "g");
  EXPECT_EQ(latex_name("length"), "\\mathrm{length}");
  // Short names: the first letter indexed by the rest.
  EXPECT_EQ(latex_name("c2x"), "c_{2x}");
  EXPECT_EQ(latex_name("I3xy"), "I_{3xy}");
  EXPECT_EQ(latex_name("lga"), "l_{ga}");
  EXPECT_EQ(latex_name("Jax"), "J_{ax}");
  EXPECT_EQ(latex_name("links"), "\\mathrm{links}");  // five characters: a word
}

TEST(Latex, EqualExpressionsPrintAlike) {
  const GiNaC::symbol a("a"), b("b"), c("c");
  LatexPrinter tex;
  // A sum in a product takes the sign that makes its first term positive.
  EXPECT_EQ(tex((a - b) / (c - a)), tex((b - a) / (a - c)));
  EXPECT_EQ(tex((a - b) / (c - a)), "-\\frac{a - b}{a - c}");
  EXPECT_EQ(tex(GiNaC::numeric(1, 2) * a * GiNaC::pow(b + c, 2)), "\\frac{1}{2} a (b + c)^{2}");
  EXPECT_EQ(tex(-2 * a * b / c), "-\\frac{2 a b}{c}");
  EXPECT_EQ(tex(GiNaC::sqrt(a) + GiNaC::sin(b)), "\\sin(b) + \\sqrt{a}");
  tex.bind(a, "\\alpha");
  EXPECT_EQ(tex(2 * a), "2 \\alpha");
}

}  // namespace
}  // namespace mechgen
