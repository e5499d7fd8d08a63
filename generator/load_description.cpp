// load_description.cpp — a description file -> a validated Description: the file read and its
// YAML loaded (description_text, yaml_document), then the Reader's two passes (read() and its
// steps, here; the sections each in the file of their job, see description_reader.hpp).
#include "load_description.hpp"

#include <yaml-cpp/yaml.h>

#include <string>
#include <vector>

#include "description_reader.hpp"
#include "description_text.hpp"
#include "description_values.hpp"
#include "message_text.hpp"
#include "yaml_document.hpp"

namespace mechgen {

namespace loader {

Description Reader::read(const YAML::Node& root) {
  const Mark top{file_, 1, 1};
  d_.file = file_;
  d_.mark = top;
  Fields f(*this, root, top, "the description",
           {"mechanism", "summary", "dimensions", "parameters", "gravity", "parts", "subsystems",
            "actuators", "independent", "couplings", "distances", "constraints", "assembly",
            "balance", "forces"},
           {"mechanism", "subsystems"});
  read_header(f);
  // Pass 1: the names expressions may use.
  const std::vector<Entry> parameters = declare_parameters(f);
  if (const Entry* e = f.find("parts")) read_parts(*e);
  std::vector<Source> sources = declare_subsystems(f.get("subsystems"));
  // Pass 2: the values.
  ExpressionParser everywhere(d_);
  for (std::size_t i = 0; i < parameters.size(); ++i)
    read_parameter_default(parameters[i], d_.parameters[i], everywhere);
  for (const auto& p : d_.parameters) defaults_[p.symbol] = p.default_value;
  const Entry* gravity = f.find("gravity");
  d_.gravity = vector(gravity, gravity ? gravity->mark : top, "gravity", Allowed::parameters, everywhere);
  read_subsystem_values(sources, everywhere);
  read_joining_sections(f, top, everywhere);
  return std::move(d_);
}

// mechanism, summary, dimensions.
void Reader::read_header(const Fields& f) {
  const Entry& mechanism = f.get("mechanism");
  d_.name = scalar(mechanism.value, mechanism.mark, "mechanism");
  check_name(d_.name, mark(mechanism.value, mechanism.mark), "mechanism");
  if (const Entry* e = f.find("summary")) {
    d_.summary = scalar(e->value, e->mark, "summary");
    // The summary is copied into the emitted files' comments: one line, no control characters.
    for (char c : d_.summary)
      if (static_cast<unsigned char>(c) < 0x20 || c == 0x7f)
        fail(mark(e->value, e->mark), "summary must be one line of text; it contains the control character " +
                                          hex_byte(static_cast<unsigned char>(c)));
  }
  if (const Entry* e = f.find("dimensions")) {
    const std::string value = scalar(e->value, e->mark, "dimensions");
    if (value != "2" && value != "3")
      fail(mark(e->value, e->mark),
           "dimensions must be 2 (planar) or 3 (spatial), got " + quote(value));
    d_.planar = value == "2";
  }
}

// The parameters' names, as symbols (their defaults are read in pass 2); pi is the constant.
std::vector<Entry> Reader::declare_parameters(const Fields& f) {
  d_.symbols["pi"] = GiNaC::Pi;
  std::vector<Entry> parameters;
  if (const Entry* e = f.find("parameters"))
    parameters = map_entries(e->value, e->mark, "parameters", "parameter");
  for (const auto& p : parameters) {
    declare_symbol(p.key, p.mark, "parameter");
    d_.parameters.push_back({p.key, GiNaC::symbol(p.key), 0, p.mark});
    d_.symbols[p.key] = d_.parameters.back().symbol;
  }
  return parameters;
}

// Each subsystem's keys and coordinates (its values are read in pass 2).
std::vector<Reader::Source> Reader::declare_subsystems(const Entry& subsystems) {
  auto subsystem_entries =
      map_entries(subsystems.value, subsystems.mark, "subsystems", "subsystem");
  if (subsystem_entries.empty())
    fail(subsystems.mark, "subsystems must list at least one subsystem");
  std::vector<Source> sources(subsystem_entries.size());
  for (std::size_t i = 0; i < subsystem_entries.size(); ++i) {
    const Entry& e = subsystem_entries[i];
    check_name(e.key, e.mark, "subsystem");
    Subsystem s;
    s.name = e.key;
    s.mark = e.mark;
    std::string owner = "subsystem '" + e.key + "'";
    // An instance of a part has the key `part`; its other keys rename and place the part.
    bool instance = e.value.IsMap() && e.value["part"];
    if (instance) {
      sources[i].fields.emplace(
          *this, e.value, e.mark, owner,
          std::vector<std::string>{"part", "coordinates", "parameters", "base", "points",
                                   "masses"},
          std::vector<std::string>{"part"});
      read_instance_coordinates(e, sources[i], s);
    } else {
      sources[i].fields.emplace(
          *this, e.value, e.mark, owner,
          std::vector<std::string>{"coordinates", "speeds", "frames", "bodies", "masses",
                                   "points", "forces"},
          std::vector<std::string>{"coordinates"});
      read_coordinates(*sources[i].fields, s);
    }
    d_.subsystems.push_back(std::move(s));
  }
  return sources;
}

// Speeds, frames, bodies, masses and points of each subsystem, or its part's.
void Reader::read_subsystem_values(std::vector<Source>& sources, const ExpressionParser& everywhere) {
  for (std::size_t i = 0; i < d_.subsystems.size(); ++i) {
    Subsystem& s = d_.subsystems[i];
    ExpressionParser parser(d_, s);
    if (sources[i].part) {
      read_instance(sources[i], s, everywhere, parser);
      continue;
    }
    read_speeds(*sources[i].fields, s, parser);
    read_frames(*sources[i].fields, s, parser);
    read_elements(*sources[i].fields, s, parser);
    if (const Entry* e = sources[i].fields->find("forces")) {
      ForceScope scope{&s, {}};
      for (const Coordinate& c : s.coordinates) scope.written_coordinates.push_back(c.name);
      read_forces(*e, scope, parser);
    }
  }
}

// What joins the subsystems into one mechanism: actuators, independent coordinates, the
// constraints, the assembly guess and the balance.
void Reader::read_joining_sections(const Fields& f, const Mark& top, const ExpressionParser& everywhere) {
  if (const Entry* e = f.find("actuators")) read_actuators(*e);
  if (const Entry* e = f.find("independent")) {
    read_independent(*e);
  } else {
    for (const auto& s : d_.subsystems)
      for (const auto& c : s.coordinates) d_.independent.push_back(c.name);
  }
  if (const Entry* e = f.find("couplings")) read_couplings(*e);
  if (const Entry* e = f.find("distances")) read_distances(*e, everywhere);
  if (const Entry* e = f.find("constraints")) read_constraints(*e, everywhere);
  if (const Entry* e = f.find("assembly")) read_assembly(*e, everywhere);
  require_assembly_guess(f, top);
  if (const Entry* e = f.find("forces")) read_forces(*e, {}, everywhere);
  if (const Entry* e = f.find("balance")) read_balance(*e, everywhere);
}

void Reader::read_parameter_default(const Entry& e, Parameter& p, const ExpressionParser& parser) {
  std::string what = "the default of parameter '" + p.name + "'";
  Expr value = expression(e.value, e.mark, what, Allowed::constants, parser);
  auto v = finite_value(value.value);
  if (!v) fail(value.mark, what + " is not a finite real number");
  // Rational values stay exact; others (pi/2, sqrt(2)) are evaluated.
  bool rational = GiNaC::is_a<GiNaC::numeric>(value.value) &&
                  GiNaC::ex_to<GiNaC::numeric>(value.value).is_rational();
  p.default_value = rational ? GiNaC::ex_to<GiNaC::numeric>(value.value) : *v;
}

}  // namespace loader

using namespace loader;

Description parse_description(const std::string& text, const std::string& file) {
  std::string source;
  YAML::Node root = load_yaml(text, file, source, "a mechanism description", "a description");
  try {
    return Reader(file, source).read(root);
  } catch (const YAML::Exception& e) {  // not expected: the reader only inspects nodes
    throw DescriptionError({file, e.mark.line + 1, e.mark.column + 1}, "invalid YAML: " + e.msg);
  }
}

Description load_description(const std::string& path) {
  FileText file = read_text_file(path);
  if (!file.opened) throw DescriptionError({path, 0, 0}, "cannot open the file: " + file.problem);
  if (!file.text) throw DescriptionError({path, 0, 0}, "cannot read the file: it " + file.problem);
  return parse_description(*file.text, path);
}

}  // namespace mechgen
