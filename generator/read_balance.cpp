// read_balance.cpp — the balance section: the parameters to solve for, the conditions that fix the
// ones left free, and the subsystems balanced.
#include <algorithm>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "description_reader.hpp"
#include "message_text.hpp"
#include "reader_messages.hpp"

namespace mechgen::loader {

// balance: [P, ...] or {unknowns: [P, ...], fix: [expr, ...], subsystems: [S, ...]}.
void Reader::read_balance(const Entry& e, const ExpressionParser& parser) {
  const std::string shape =
      "a list of parameters [L1, L2] or a map {unknowns: [L1, L2], fix: [...]}";
  const YAML::Node& value = e.value;
  if (!value.IsNull() && !value.IsSequence() && !value.IsMap())
    fail(mark(value, e.mark), "balance must be " + shape + ", got " + kind_of(value));
  Balance b;
  b.mark = e.mark;
  const Entry* unknowns = &e;
  std::optional<Fields> k;
  if (value.IsMap()) {
    k.emplace(*this, value, e.mark, "balance",
              std::vector<std::string>{"unknowns", "fix", "subsystems"},
              std::vector<std::string>{"unknowns"});
    unknowns = &k->get("unknowns");
  }
  read_balance_unknowns(*unknowns, unknowns == &e ? "balance" : "the unknowns of balance", b);
  if (const Entry* fix = k ? k->find("fix") : nullptr) read_balance_fixes(*fix, parser, b);
  if (const Entry* only = k ? k->find("subsystems") : nullptr) read_balanced_subsystems(*only, b);
  d_.balance = std::move(b);
}

// The unknowns: parameters, each listed once. `what` names the list ("balance" when it is the
// whole section).
void Reader::read_balance_unknowns(const Entry& unknowns, const std::string& what, Balance& b) {
  const YAML::Node& list = unknowns.value;
  if (!list.IsNull() && !list.IsSequence())
    fail(mark(list, unknowns.mark), what + " must be a list of parameters, got " + kind_of(list));
  if (list.IsNull() || list.size() == 0)
    fail(unknowns.mark, what + " must list at least one parameter to solve for");
  for (const auto& item : list) {
    Mark m = mark(item, unknowns.mark);
    std::string name = scalar(item, m, "a balance unknown");
    require_balance_parameter(name, m);
    for (std::size_t i = 0; i < b.unknowns.size(); ++i)
      if (b.unknowns[i] == name)
        fail(m, "parameter '" + name + "' is listed twice in balance (first at " +
                    at(b.unknown_marks[i]) + ")");
    b.unknowns.push_back(name);
    b.unknown_marks.push_back(m);
  }
}

// A balance unknown must be a parameter; say what else it is, or which parameter it may mean.
void Reader::require_balance_parameter(const std::string& name, const Mark& m) {
  if (std::any_of(d_.parameters.begin(), d_.parameters.end(),
                  [&](const Parameter& x) { return x.name == name; }))
    return;
  auto declared = symbols_.find(name);
  if (declared != symbols_.end())
    fail(m, "balance unknown " + quote(name) + " is a " + declared->second.kind +
                ", not a parameter; balance solves for parameters");
  std::vector<std::string> parameters;
  for (const auto& x : d_.parameters) parameters.push_back(x.name);
  fail(m, "balance unknown " + quote(name) + " is not a parameter" + did_you_mean(name, parameters));
}

// fix: expressions (each = 0) in the parameters; each must involve an unknown.
void Reader::read_balance_fixes(const Entry& fix, const ExpressionParser& parser, Balance& b) {
  const std::set<std::string> unknown_names(b.unknowns.begin(), b.unknowns.end());
  const YAML::Node& fixes = fix.value;
  if (!fixes.IsNull() && !fixes.IsSequence())
    fail(mark(fixes, fix.mark),
         "the fix of balance must be a list of expressions (each = 0), got " + kind_of(fixes));
  for (const auto& item : fixes) {
    Mark m = mark(item, fix.mark);
    Expr x = expression(item, m, "a balance fix", Allowed::parameters, parser);
    bool has_unknown = false;
    for (auto it = x.value.preorder_begin(); it != x.value.preorder_end(); ++it)
      if (GiNaC::is_a<GiNaC::symbol>(*it) &&
          unknown_names.count(GiNaC::ex_to<GiNaC::symbol>(*it).get_name()))
        has_unknown = true;
    if (!has_unknown)
      fail(x.mark, "balance fix " + quote(item.Scalar()) +
                       " does not depend on any balance unknown (" + names_list(b.unknowns) + ")");
    b.fix.push_back(std::move(x));
  }
}

// subsystems: the ones balanced (all when absent), each a subsystem, listed once.
void Reader::read_balanced_subsystems(const Entry& only, Balance& b) {
  const YAML::Node& names = only.value;
  if (!names.IsSequence() || names.size() == 0)
    fail(mark(names, only.mark), "the subsystems of balance must be a list of subsystem names");
  for (const auto& item : names) {
    Mark m = mark(item, only.mark);
    std::string name = scalar(item, m, "a balanced subsystem");
    if (std::none_of(d_.subsystems.begin(), d_.subsystems.end(),
                     [&](const Subsystem& x) { return x.name == name; }))
      fail(m, "balance names unknown subsystem " + quote(name));
    if (std::find(b.subsystems.begin(), b.subsystems.end(), name) != b.subsystems.end())
      fail(m, "subsystem '" + name + "' is listed twice in balance");
    b.subsystems.push_back(name);
  }
}

}  // namespace mechgen::loader
