#include "emit.hpp"

#include "c_text.hpp"
#include "model_outputs.hpp"
#include "generation_stamp.hpp"
#include "nesting.hpp"

#include "trig.hpp"

#include <kainjow/mustache.hpp>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cstring>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <set>
#include <sstream>
#include <stdexcept>

namespace mechgen {

using GiNaC::ex;
using GiNaC::matrix;
using kainjow::mustache::data;
using kainjow::mustache::mustache;

namespace {

// A template must be a regular file: a folder opens as an empty stream (an empty header, and
// exit 0), a FIFO would wait for a writer.
std::string read_template(const std::string& dir, const std::string& file) {
  const std::string path = dir + "/" + file;
  std::error_code ec;
  const std::filesystem::file_status status = std::filesystem::status(path, ec);
  if (std::filesystem::is_directory(status))
    throw std::runtime_error("cannot read template " + path + ": it is a directory");
  if (std::filesystem::exists(status) && !std::filesystem::is_regular_file(status))
    throw std::runtime_error("cannot read template " + path + ": it is not a regular file");
  if (!std::filesystem::exists(status))
    throw std::runtime_error("cannot read template " + path + ": no such file (--templates names the folder of " +
                             "kernel.hpp.mustache and kernel.cpp.mustache)");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error("cannot read template " + path + ": " + std::strerror(errno));
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

std::string render(const std::string& text, const data& context) {
  mustache tmpl{text};
  if (!tmpl.is_valid()) throw std::runtime_error("template error: " + tmpl.error_message());
  // {{value}} (every value but the pre-quoted lists in {{{value}}}) is C++ text, not HTML: made
  // safe for a comment, which leaves identifiers, numbers and generated code as they are.
  tmpl.set_custom_escape([](const std::string& s) { return comment_text(s); });
  return tmpl.render(context);
}

std::string quoted_list(const std::vector<std::string>& names) {
  std::string s;
  for (std::size_t i = 0; i < names.size(); ++i) s += (i ? ", " : "") + string_literal(names[i]);
  return s;
}

std::string int_list(const std::vector<int>& v) {
  std::string s;
  for (std::size_t i = 0; i < v.size(); ++i) s += (i ? ", " : "") + std::to_string(v[i]);
  return s;
}

// The header's constants: sizes, names, parameters and their defaults, the assembly guess.
void describe_mechanism(data& ctx, const MechanismModel& m, const EmitOptions& options) {
  ctx.set("mechanism", m.name);
  ctx.set("source", options.source_name);
  ctx.set("summary", m.summary.empty() ? m.name : m.summary);
  ctx.set("n_coordinates", std::to_string(m.coordinates.size()));
  ctx.set("n_independent", std::to_string(m.independent.size()));
  ctx.set("n_constraints", std::to_string(m.phi.rows()));
  ctx.set("n_actuators", std::to_string(m.actuators.size()));
  ctx.set("n_parameters", std::to_string(m.parameters.size()));
  ctx.set("n_points", std::to_string(m.point_names.size()));
  ctx.set("n_dimensions", std::to_string(m.dimensions));
  std::vector<std::string> names;
  for (const ModelCoordinate& c : m.coordinates) names.push_back(c.name);
  ctx.set("coordinate_names", quoted_list(names));
  names.clear();
  for (const ModelCoordinate& c : m.coordinates) names.push_back(c.unit);
  ctx.set("coordinate_units", quoted_list(names));
  ctx.set("independent_indices", int_list(m.independent));
  names.clear();
  std::vector<int> driven;
  for (const ModelActuator& a : m.actuators) {
    names.push_back(a.name);
    driven.push_back(a.coordinate);
  }
  ctx.set("actuator_names", quoted_list(names));
  ctx.set("actuator_coordinates", int_list(driven));
  names.clear();
  data params{data::type::list};
  for (std::size_t i = 0; i < m.parameters.size(); ++i) {
    names.push_back(m.parameters[i].name);
    data p;
    p.set("index", std::to_string(i));
    p.set("field", m.parameters[i].name);
    p.set("value", c_literal(m.parameters[i].default_value.to_double()));
    params << p;
  }
  ctx.set("parameter_names", quoted_list(names));
  ctx.set("parameters", params);
  ctx.set("point_names", quoted_list(m.point_names));
  ctx.set("has_regressor", m.has_regressor ? "true" : "false");
  ctx.set("regressor", data{m.has_regressor});
  ctx.set("n_base_parameters", std::to_string(m.base_parameter_names.size()));
  ctx.set("base_parameter_names", quoted_list(m.base_parameter_names));
  names.clear();
  for (const ConstraintRow& row : m.constraints) names.push_back(row.name);
  ctx.set("constraint_names", quoted_list(names));
  std::string guess;
  for (std::size_t i = 0; i < m.coordinates.size(); ++i) {
    const std::optional<ex>& at = m.coordinates[i].assembly_guess;
    const double value = at ? GiNaC::ex_to<GiNaC::numeric>(at->evalf()).to_double() : 0.0;
    guess += (i ? ", " : "") + c_literal(value);
  }
  ctx.set("assembly_guess", guess);

}

// How a kernel is declared, defined and called.
struct KernelSignature {
  std::string declaration, definition, arguments;
};

KernelSignature signature_of(const KernelSpec& s) {
  KernelSignature sig{"const Params& P", "[[maybe_unused]] const Params& P", "P"};
  if (s.uses_coordinates) {
    sig.declaration += ", const double* q";
    sig.definition += ", [[maybe_unused]] const double* q";
    sig.arguments += ", q";
  }
  if (s.uses_rates) {
    sig.declaration += ", const double* qd";
    sig.definition += ", [[maybe_unused]] const double* qd";
    sig.arguments += ", qd";
  }
  if (s.uses_accelerations) {
    sig.declaration += ", const double* qdd";
    sig.definition += ", [[maybe_unused]] const double* qdd";
    sig.arguments += ", qdd";
  }
  for (std::string_view array_name : s.arrays) {
    const std::string array(array_name);
    sig.declaration += ", double* " + array;
    // Outputs never overlap the inputs or each other: with __restrict the compiler keeps q and
    // P in registers across the stores (and can fuse sin and cos of one angle into sincos).
    sig.definition += ", [[maybe_unused]] double* __restrict " + array;
    sig.arguments += ", " + array;
  }
  return sig;
}

// One kernel's code: its own straight-line body, or a call of a larger kernel that computes
// its outputs too (`callee`, an index into the kernel list).
struct KernelCode {
  const KernelSpec* spec = nullptr;
  std::vector<const std::vector<int>*> outputs;  // the nodes of each array, row-major
  std::vector<std::string> body;
  OperationCounts counts;
  int callee = -1;
};

bool is_zero(const ExpressionGraph& graph, int id) {
  const Node& n = graph.node(id);
  return n.op == Op::number && n.exact.is_zero();
}

// A run of entries that are zero for every posture and parameter value: [first, end).
struct ZeroRun {
  std::size_t first, end;
  std::vector<std::string> lines;
};

// The zero entries of one array as runs, up to eight entries per chained assignment (`A[4] = A[5] =
// 0.0;`). Plain stores: std::fill_n compiles to `rep stos` on x86-64, and made the Delta with rods'
// constraint Jacobian 12 % slower (162 to 182 ns; plain stores 166 ns). Every kernel still writes
// every entry of its outputs, so callers need not clear them (docs/runtime.md).
std::vector<ZeroRun> zero_runs(const std::string& array, const std::vector<int>& ids, const ExpressionGraph& graph) {
  std::vector<ZeroRun> runs;
  for (std::size_t k = 0; k < ids.size(); ++k) {
    if (!is_zero(graph, ids[k])) continue;
    std::size_t end = k;
    while (end < ids.size() && is_zero(graph, ids[end])) ++end;
    ZeroRun run{k, end, {}};
    for (std::size_t z = k; z < end; ++z) {
      if ((z - k) % 8 == 0) run.lines.emplace_back();
      run.lines.back() += array + "[" + std::to_string(z) + "] = ";
      if ((z - k) % 8 == 7 || z + 1 == end) run.lines.back() += "0.0;";
    }
    runs.push_back(std::move(run));
    k = end;
  }
  return runs;
}

KernelCode own_code(const KernelSpec& s, const ExpressionGraph& graph,
                    const std::map<std::string_view, const matrix*>& form,
                    const std::map<const matrix*, std::vector<int>>& nodes) {
  KernelCode code;
  code.spec = &s;
  std::vector<std::pair<std::string, int>> targets;
  for (std::string_view array_name : s.arrays) {
    const std::string array(array_name);
    const std::vector<int>& ids = nodes.at(form.at(array_name));
    code.outputs.push_back(&ids);
    for (std::size_t k = 0; k < ids.size(); ++k)
      if (!is_zero(graph, ids[k])) targets.emplace_back(array + "[" + std::to_string(k) + "]", ids[k]);
  }
  const std::vector<ExpressionGraph::Statement> statements = graph.emit(targets, code.counts);
  // Each zero run goes next to its array's neighbouring entries, so a matrix reads in index
  // order: after the entry before it, or before the entry after it.
  std::map<std::string, std::size_t> assigned;
  for (std::size_t i = 0; i < statements.size(); ++i) assigned[statements[i].lhs] = i;
  std::vector<std::vector<std::string>> zeros_before(statements.size() + 1);
  for (std::size_t a = 0; a < s.arrays.size(); ++a) {
    const std::string array(s.arrays[a]);
    for (ZeroRun& run : zero_runs(array, *code.outputs[a], graph)) {
      std::size_t slot = statements.size();
      if (run.first > 0) slot = assigned.at(array + "[" + std::to_string(run.first - 1) + "]") + 1;
      else if (run.end < code.outputs[a]->size()) slot = assigned.at(array + "[" + std::to_string(run.end) + "]");
      for (std::string& line : run.lines) zeros_before[slot].push_back(std::move(line));
    }
  }
  for (std::size_t i = 0; i <= statements.size(); ++i) {
    for (std::string& line : zeros_before[i]) code.body.push_back(std::move(line));
    if (i < statements.size()) code.body.push_back(statements[i].lhs + " = " + statements[i].rhs + ";");
  }
  return code;
}

// For each array of `k`, the array of `callee` with the same entries; empty unless `callee`
// computes exactly the outputs of `k`, from no input `k` lacks.
std::vector<std::size_t> same_outputs(const KernelCode& k, const KernelCode& callee) {
  if (callee.outputs.size() != k.outputs.size() || (callee.spec->uses_rates && !k.spec->uses_rates) ||
      (callee.spec->uses_accelerations && !k.spec->uses_accelerations) ||
      (callee.spec->uses_coordinates && !k.spec->uses_coordinates))
    return {};
  std::vector<std::size_t> match;
  std::vector<bool> taken(callee.outputs.size(), false);
  for (const std::vector<int>* mine : k.outputs) {
    std::size_t j = 0;
    while (j < callee.outputs.size() && (taken[j] || *callee.outputs[j] != *mine)) ++j;
    if (j == callee.outputs.size()) return {};
    taken[j] = true;
    match.push_back(j);
  }
  return match;
}

// The body of `k` as a call of `callee`, its outputs passed in the callee's order.
std::string calling_body(const KernelCode& k, const KernelCode& callee) {
  const std::vector<std::size_t> match = same_outputs(k, callee);
  std::vector<std::string_view> arguments(match.size());
  for (std::size_t i = 0; i < match.size(); ++i) arguments[match[i]] = k.spec->arrays[i];
  std::string call = callee.spec->name + "(P" + (callee.spec->uses_coordinates ? ", q" : "") +
                     (callee.spec->uses_rates ? ", qd" : "") + (callee.spec->uses_accelerations ? ", qdd" : "");
  for (std::string_view a : arguments) call += ", " + std::string(a);
  return call + ");";
}

// A kernel whose outputs an earlier kernel computes exactly calls it instead of repeating its code
// (an open chain's M# is its M, and its reduced model its model). A kernel that computes more than
// asked is not called: its extra outputs cost more than their operation counts tell (reduced_model
// through reduced_dynamics took 30 % longer on the Delta with rods, for 6 % more operations).
void choose_callees(std::vector<KernelCode>& kernels) {
  for (std::size_t i = 0; i < kernels.size(); ++i)
    for (std::size_t j = 0; j < i && kernels[i].callee < 0; ++j)
      if (kernels[j].callee < 0 && !same_outputs(kernels[i], kernels[j]).empty() && kernels[i].body.size() > 1)
        kernels[i].callee = static_cast<int>(j);
}

data function_data(const KernelCode& k, const std::vector<KernelCode>& kernels) {
  const KernelSignature sig = signature_of(*k.spec);
  const KernelCode* callee = k.callee < 0 ? nullptr : &kernels[static_cast<std::size_t>(k.callee)];
  data body{data::type::list};
  for (const std::string& text : callee ? std::vector<std::string>{calling_body(k, *callee)} : k.body) {
    data line;
    line.set("line", text);
    body << line;
  }
  data f;
  f.set("function", k.spec->name);
  f.set("doc", k.spec->doc);
  f.set("signature", sig.declaration);
  f.set("definition", sig.definition);
  f.set("arguments", sig.arguments);
  f.set("operations", callee ? callee->counts.text() + ", by calling " + callee->spec->name + " (the same outputs)"
                             : k.counts.text());
  f.set("body", body);
  return f;
}

// Each kernel's signature and body, and its operation counts (a calling kernel's are its callee's).
data emit_functions(const MechanismModel& m, const ExpressionGraph& graph, const std::map<std::string_view, const matrix*>& form,
                    const std::map<const matrix*, std::vector<int>>& nodes, std::vector<FunctionStats>& stats) {
  std::vector<KernelCode> kernels;
  for (const KernelSpec& s : kernel_specs())
    if (emitted(s, m)) kernels.push_back(own_code(s, graph, form, nodes));
  choose_callees(kernels);
  data functions{data::type::list};
  for (const KernelCode& k : kernels) {
    functions << function_data(k, kernels);
    const KernelCode& work = k.callee < 0 ? k : kernels[static_cast<std::size_t>(k.callee)];
    stats.push_back({k.spec->name, work.counts});
  }
  return functions;
}

// Static balancing: the unknowns' closed forms, as text and as the body of balance(Params&).
void describe_balance(data& ctx, ExpressionGraph& graph, const MechanismModel& m, const EmitOptions& options,
                      const BalanceSolution* balance) {
  std::vector<std::string> unknown_names, closed_forms, fixed_by;
  data balance_body{data::type::list};
  std::string balance_operations = "none";
  auto tristate = [](const std::optional<bool>& b) { return std::string(!b ? "-1" : *b ? "1" : "0"); };
  ctx.set("parameters_folded", options.parameters_folded ? "true" : "false");
  ctx.set("mass_matrix_constant", balance ? tristate(balance->mass_matrix_constant) : "-1");
  ctx.set("velocity_terms_vanish", balance ? tristate(balance->velocity_terms_vanish) : "-1");
  if (balance) {
    ExpressionGraph plain;
    for (const ModelParameter& p : m.parameters) plain.bind(p.symbol, p.name);
    std::vector<std::pair<std::string, int>> targets;
    for (std::size_t i = 0; i < balance->unknowns.size(); ++i) {
      const std::string& name = balance->unknowns[i].name;
      unknown_names.push_back(name);
      closed_forms.push_back(name + " = " + plain.inline_text(plain.add(balance->closed_forms[i])));
      targets.emplace_back("P." + name, graph.add(balance->closed_forms[i]));
    }
    fixed_by = balance->fixed_by;
    OperationCounts counts;
    for (const auto& st : graph.emit(targets, counts)) {
      data line;
      line.set("line", st.lhs + " = " + st.rhs + ";");
      balance_body << line;
    }
    balance_operations = counts.text();
  }
  ctx.set("n_balance_unknowns", std::to_string(unknown_names.size()));
  ctx.set("balance_unknowns", quoted_list(unknown_names));
  ctx.set("balance_closed_forms", quoted_list(closed_forms));
  ctx.set("n_balance_fixed_by", std::to_string(fixed_by.size()));
  ctx.set("balance_fixed_by", quoted_list(fixed_by));
  ctx.set("balance_body", balance_body);
  ctx.set("balance_operations", balance_operations);

}

// The common-subexpression graph of one mechanism's kernels (one pass for all), and how an
// entry is prepared for it.
class KernelGraph {
 public:
  explicit KernelGraph(const MechanismModel& m) {
    for (std::size_t i = 0; i < m.coordinates.size(); ++i) {
      angles_.push_back(m.coordinates[i].symbol);
      graph.bind(m.coordinates[i].symbol, "q[" + std::to_string(i) + "]");
      graph.bind(m.coordinates[i].rate, "qd[" + std::to_string(i) + "]");
    }
    for (std::size_t j = 0; j < m.independent.size(); ++j)
      graph.bind(m.coordinates[static_cast<std::size_t>(m.independent[j])].acceleration, "qdd[" + std::to_string(j) + "]");
    for (const ModelParameter& p : m.parameters) {
      graph.bind(p.symbol, "P." + p.name);
      parameter_names_.insert(p.name);
    }
    keys_ = graph;  // same spellings; its structural hashes order factors deterministically
  }
  KernelGraph(const KernelGraph&) = delete;
  KernelGraph& operator=(const KernelGraph&) = delete;

  // Entries as they are emitted: sums nested, sines of sums through the angle-sum identities.
  std::vector<ex> prepare(std::vector<ex> entries) {
    const NestingRules rules{
        [&](const GiNaC::symbol& s) { return parameter_names_.count(s.get_name()) > 0; },
        [&](const ex& atom) {
          // Both hashes: atoms that print alike but differ (folded numbers) are different factors.
          const Node& n = keys_.node(keys_.add(atom));
          char key[33];
          std::snprintf(key, sizeof key, "%016llx%016llx", static_cast<unsigned long long>(n.hash),
                        static_cast<unsigned long long>(n.exact_hash));
          return std::string(key);
        }};
    for (ex& e : entries) e = nest(e, rules);
    return share_angle_sums(entries, angles_);
  }

  // Operations of straight-line code computing every entry of the matrices together.
  int cost(const std::vector<const matrix*>& mats) {
    std::vector<ex> entries = prepare(entries_of(mats));
    ExpressionGraph g = graph;
    std::vector<std::pair<std::string, int>> targets;
    for (std::size_t k = 0; k < entries.size(); ++k) targets.emplace_back("x[" + std::to_string(k) + "]", g.add(entries[k]));
    OperationCounts counts;
    g.emit(targets, counts);
    return counts.add + counts.mul + counts.div + counts.trig + counts.call;
  }

  static std::vector<ex> entries_of(const std::vector<const matrix*>& mats) {
    std::vector<ex> entries;
    for (const matrix* mat : mats)
      for (unsigned i = 0; i < mat->rows(); ++i)
        for (unsigned j = 0; j < mat->cols(); ++j) entries.push_back((*mat)(i, j));
    return entries;
  }

  ExpressionGraph graph;

 private:
  std::vector<GiNaC::symbol> angles_;
  ExpressionGraph keys_;
  std::set<std::string> parameter_names_;
};

// Whether the matrices hold at most 4000 expression nodes in all.
bool small(const std::vector<const matrix*>& mats) {
  std::size_t nodes = 0;
  std::function<void(const ex&)> count = [&](const ex& e) {
    if (++nodes > 4000) return;
    for (std::size_t i = 0; i < e.nops() && nodes <= 4000; ++i) count(e.op(i));
  };
  for (const matrix* mat : mats)
    for (unsigned i = 0; i < mat->rows(); ++i)
      for (unsigned j = 0; j < mat->cols(); ++j) count((*mat)(i, j));
  return nodes <= 4000;
}

// Each output in the form emitted: the exact one, or, for a group with nested forms (M, v, g and
// M#, v#, g#), whichever of the two is cheaper: the nested recursive one (m.evaluation) or the
// expanded one. The expanded form wins for two-link arms (rr: 47 operations against 60); it is
// not tried when it is large (it then loses by far and costs time to nest).
std::map<std::string_view, const matrix*> chosen_forms(const MechanismModel& m, KernelGraph& kernels) {
  std::map<std::string_view, const matrix*> form;
  for (const ModelOutput& o : model_outputs()) form[o.array] = &(m.*o.exact);
  for (const auto& group : evaluated_together()) {
    std::vector<const matrix*> nested, expanded;
    for (std::string_view array : group) {
      const ModelOutput& o = model_output(array);
      nested.push_back(&(m.evaluation.*o.nested));
      expanded.push_back(&(m.*o.exact));
    }
    const bool take_expanded = small(expanded) && kernels.cost(expanded) < kernels.cost(nested);
    for (std::size_t i = 0; i < group.size(); ++i) form[group[i]] = take_expanded ? expanded[i] : nested[i];
  }
  return form;
}

// Every matrix the kernels name, in the order they first name it, entered into the graph: the
// node of each entry, row-major.
std::map<const matrix*, std::vector<int>> output_nodes(const MechanismModel& m, KernelGraph& kernels,
                                                       const std::map<std::string_view, const matrix*>& form) {
  std::vector<const matrix*> matrices;
  for (const KernelSpec& s : kernel_specs())
    if (emitted(s, m))
      for (std::string_view array : s.arrays)
      if (std::find(matrices.begin(), matrices.end(), form.at(array)) == matrices.end())
        matrices.push_back(form.at(array));
  const std::vector<ex> entries = kernels.prepare(KernelGraph::entries_of(matrices));
  std::map<const matrix*, std::vector<int>> nodes;
  std::size_t next = 0;
  for (const matrix* mat : matrices) {
    std::vector<int>& ids = nodes[mat];
    for (unsigned k = 0; k < mat->rows() * mat->cols(); ++k) ids.push_back(kernels.graph.add(entries[next++]));
  }
  return nodes;
}

// The header and the source, rendered twice: with an empty stamp, to hash the two texts, then
// with that hash (the header defines it, the source checks it: see generation_stamp.hpp).
void render_files(EmittedKernels& out, data& ctx, const std::string& template_dir) {
  const std::string header_template = read_template(template_dir, "kernel.hpp.mustache");
  const std::string source_template = read_template(template_dir, "kernel.cpp.mustache");
  ctx.set("generation_stamp", "");
  ctx.set("generation_stamp", generation_stamp(render(header_template, ctx), render(source_template, ctx)));
  out.header = render(header_template, ctx);
  out.source = render(source_template, ctx);
}

}  // namespace

EmittedKernels emit_kernels(const MechanismModel& m, const EmitOptions& options, const BalanceSolution* balance) {
  const auto started = std::chrono::steady_clock::now();
  check_kernel_specs();
  KernelGraph kernels(m);
  const std::map<std::string_view, const matrix*> form = chosen_forms(m, kernels);
  const std::map<const matrix*, std::vector<int>> nodes = output_nodes(m, kernels, form);

  EmittedKernels out;
  out.header_name = m.name + ".hpp";
  out.source_name = m.name + ".cpp";
  data ctx;
  describe_mechanism(ctx, m, options);
  ctx.set("functions", emit_functions(m, kernels.graph, form, nodes, out.stats));
  describe_balance(ctx, kernels.graph, m, options, balance);

  const auto rendering = std::chrono::steady_clock::now();
  render_files(out, ctx, options.template_dir);
  auto ms = [](auto a, auto b) { return std::chrono::duration<double, std::milli>(b - a).count(); };
  out.cse_ms = ms(started, rendering);
  out.render_ms = ms(rendering, std::chrono::steady_clock::now());
  return out;
}

}  // namespace mechgen
