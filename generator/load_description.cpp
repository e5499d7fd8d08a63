// load_description.cpp — YAML -> Description, validated, with file:line:col errors.
//
// Reading happens in two passes: first every name that expressions can use (parameters,
// coordinates of all subsystems), then the values, so that an expression's error can tell an
// unknown name from one used where it is not allowed.
#include "load_description.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <filesystem>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "cpp_names.hpp"
#include "description_reader.hpp"
#include "description_text.hpp"
#include "description_values.hpp"
#include "message_text.hpp"
#include "reader_messages.hpp"
#include "yaml_document.hpp"

namespace mechgen {

namespace loader {

// ---- the description -----------------------------------------------------------------------

Description Reader::read(const YAML::Node& root) {
  const Mark top{file_, 1, 1};
  d_.file = file_;
  d_.mark = top;
  Fields f(*this, root, top, "the description",
           {"mechanism", "summary", "dimensions", "parameters", "gravity", "parts", "subsystems",
            "actuators", "independent", "couplings", "distances", "constraints", "assembly",
            "balance"},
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
                                   "points"},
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

// ---- parts and instances ----------------------------------------------------------------

// parts: name -> {include: FILE} or an inline subsystem body. Only the keys and the
// coordinates are read here; the expressions are read for each instance, in its symbols.
void Reader::read_parts(const Entry& e) {
  auto entries = map_entries(e.value, e.mark, "parts", "part");
  parts_.reserve(entries.size());
  const std::vector<std::string> body_keys = {"coordinates", "speeds", "frames",
                                              "bodies",      "masses", "points"};
  for (const auto& entry : entries) {
    check_name(entry.key, entry.mark, "part");
    std::string owner = "part '" + entry.key + "'";
    Part part;
    part.name = entry.key;
    part.mark = entry.mark;
    part.file = file_;
    part.source = source_;
    YAML::Node body = entry.value;
    Mark body_mark = entry.mark;
    if (body.IsMap() && body["include"]) {
      Fields k(*this, body, entry.mark, owner + " (a part given by include: has no other key)",
               {"include"}, {"include"});
      const Entry& inc = k.get("include");
      std::string name = scalar(inc.value, inc.mark, "the include of " + owner);
      Mark m = mark(inc.value, inc.mark);
      if (name.empty()) fail(m, "the include of " + owner + " is empty");
      std::filesystem::path path = std::filesystem::path(name);
      if (path.is_relative()) path = std::filesystem::path(file_).parent_path() / path;
      FileText file = read_text_file(path.string());
      if (!file.opened) fail(m, "cannot open include " + quote(name) + ": " + file.problem);
      if (!file.text) fail(m, "include " + quote(name) + " " + file.problem);
      const std::string& text = *file.text;
      part.file = path.string();
      body = load_yaml(text, part.file, part.source, "a part (one subsystem body)", "a part file");
      body_mark = {part.file, 1, 1};
    }
    InFile in(*this, part.file, part.source);
    if (body.IsMap())
      for (const char* nested : {"include", "parts"})
        if (body[nested])
          for (auto it = body.begin(); it != body.end(); ++it)
            if (it->first.IsScalar() && it->first.Scalar() == nested)
              fail(mark(it->first, body_mark),
                   "a part is one subsystem body and cannot include other parts ('" +
                       std::string(nested) + "' in " + owner + ")");
    part.fields.emplace(*this, body, body_mark, owner, body_keys,
                        std::vector<std::string>{"coordinates"});
    // The part's coordinates, named as its expressions use them.
    const Entry& c = part.fields->get("coordinates");
    if (!c.value.IsNull() && !c.value.IsSequence())
      fail(mark(c.value, c.mark), "the coordinates of " + owner +
                                      " must be a sequence [q1, q2, ...], got " + kind_of(c.value));
    if (c.value.IsNull() || c.value.size() == 0) fail(c.mark, owner + " has no coordinates");
    for (const auto& item : c.value) {
      Mark m = mark(item, c.mark);
      std::string name = scalar(item, m, "a coordinate");
      check_name(name, m, "coordinate");
      for (const auto& [other, first] : part.coordinates)
        if (other == name)
          fail(m, "duplicate coordinate '" + name + "' in " + owner + " (first at " + at(first) +
                      ")");
      part.coordinates.emplace_back(name, m);
    }
    parts_.push_back(std::move(part));
  }
}

// Pass 1 of an instance: its part and the names of its coordinates.
void Reader::read_instance_coordinates(const Entry& e, Source& src, Subsystem& s) {
  const Fields& f = *src.fields;
  const Entry& pe = f.get("part");
  std::string name = scalar(pe.value, pe.mark, "the part of subsystem '" + s.name + "'");
  auto part = std::find_if(parts_.begin(), parts_.end(),
                           [&](const Part& p) { return p.name == name; });
  if (part == parts_.end()) {
    std::vector<std::string> known;
    for (const auto& p : parts_) known.push_back(p.name);
    fail(mark(pe.value, pe.mark),
         "unknown part " + quote(name) +
             (known.empty() ? " (the description has no parts:)" : " (parts: " + names_list(known) + ")"));
  }
  src.part = &*part;
  std::vector<std::string> part_names;
  for (const auto& c : part->coordinates) part_names.push_back(c.first);

  std::map<std::string, std::pair<std::string, Mark>> renamed;
  if (const Entry* c = f.find("coordinates"))
    for (const auto& r : map_entries(c->value, c->mark, "the coordinates of subsystem '" + s.name +
                                                            "' (part coordinate: new name)",
                                     "coordinate")) {
      if (std::find(part_names.begin(), part_names.end(), r.key) == part_names.end())
        fail(r.mark, "part '" + part->name + "' has no coordinate " + quote(r.key) +
                         " (coordinates of " +
                         part->name + ": " + names_list(part_names) + ")");
      std::string to = scalar(r.value, r.mark, "the new name of coordinate '" + r.key + "'");
      renamed[r.key] = {to, mark(r.value, r.mark)};
    }
  for (const auto& pc : part_names) {
    auto it = renamed.find(pc);
    if (it != renamed.end()) {
      add_coordinate(it->second.first, it->second.second, s);
    } else {
      auto clash = symbols_.find(pc);
      if (clash != symbols_.end())
        fail(e.mark, "coordinate '" + pc + "' of part '" + part->name + "' keeps its name in subsystem '" +
                         s.name + "', but '" + pc + "' is already the " + clash->second.kind + " at " +
                         where(clash->second.mark) + "; rename it under coordinates:");
      add_coordinate(pc, e.mark, s);
    }
    src.part_coordinates.push_back(pc);
  }
}

// Pass 2 of an instance: the part's body in the instance's symbols, then its placement and its
// own points.
void Reader::read_instance(Source& src, Subsystem& s, const ExpressionParser& everywhere,
                           const ExpressionParser& own) {
  const Fields& f = *src.fields;
  const Part& part = *src.part;
  const std::string owner = "subsystem '" + s.name + "'";

  // The part's names: its coordinates are the instance's; its other symbols are the
  // mechanism's parameters of the same name unless parameters: maps them.
  Description symbols;
  symbols.symbols["pi"] = GiNaC::Pi;
  for (const auto& p : d_.parameters) symbols.symbols[p.name] = p.symbol;
  if (const Entry* pe = f.find("parameters"))
    for (const auto& m : map_entries(pe->value, pe->mark, "the parameters of " + owner,
                                     "part parameter")) {
      check_name(m.key, m.mark, "parameter");
      if (std::find(src.part_coordinates.begin(), src.part_coordinates.end(), m.key) !=
          src.part_coordinates.end())
        fail(m.mark, "'" + m.key + "' is a coordinate of part '" + part.name +
                         "', not a parameter; rename coordinates under coordinates:");
      symbols.symbols[m.key] = expression(m.value, m.mark,
                                          "the value of part parameter '" + m.key + "' in " + owner,
                                          Allowed::parameters, everywhere)
                                   .value;
    }
  Subsystem scope;
  scope.name = s.name;
  for (std::size_t i = 0; i < s.coordinates.size(); ++i) {
    Coordinate c = s.coordinates[i];
    c.name = src.part_coordinates[i];
    symbols.symbols[c.name] = c.symbol;
    symbols.symbols[c.name + "'"] = c.rate;
    scope.coordinates.push_back(std::move(c));
  }
  symbols.subsystems.push_back(std::move(scope));
  ExpressionParser parser(symbols, symbols.subsystems[0]);
  {
    InFile in(*this, part.file, part.source);
    // Speeds share the mechanism-wide namespace: an instance's are prefixed with its name.
    read_speeds(*part.fields, s, parser, s.name + "_");
    read_frames(*part.fields, s, parser);
    read_elements(*part.fields, s, parser);
  }

  // base: a fixed frame in the mechanism's ground that replaces the part's ground.
  if (const Entry* b = f.find("base")) {
    std::string what = "the base of " + owner;
    Fields k(*this, b->value, b->mark, what, {"origin", "angle", "axis"}, {});
    if (const Entry* axis = k.find("axis"); axis && d_.planar)
      fail(axis->mark, what + " has an axis, but the description is planar (every frame rotates "
                              "about z); write 'dimensions: 3' at the top for a spatial mechanism");
    for (const Frame& fr : s.frames)
      if (fr.name == "base")
        fail(fr.mark, "frame 'base' of part '" + part.name + "' clashes with the base frame of " +
                          owner + " (placed by base:); rename the frame");
    Frame base;
    base.name = "base";
    base.parent = "ground";
    base.mark = b->mark;
    base.origin = vector(k.find("origin"), b->mark, "the origin of " + what, Allowed::parameters,
                         everywhere);
    if (const Entry* a = k.find("angle"))
      base.angle = expression(a->value, a->mark, "the angle of " + what, Allowed::parameters,
                              everywhere);
    if (const Entry* axis = k.find("axis"))
      base.axis = unit_vector(*axis, "the axis of " + what, everywhere);
    else
      base.axis = vec(zero(b->mark), zero(b->mark), {1, b->mark}, b->mark);
    base.direction = vec({1, b->mark}, zero(b->mark), zero(b->mark), b->mark);
    for (Frame& fr : s.frames)
      if (fr.parent == "ground") fr.parent = "base";
    for (Point& p : s.points)
      if (p.frame == "ground") p.frame = "base";
    s.frames.insert(s.frames.begin(), std::move(base));
  }

  // points: and masses: extra points and point masses of this instance, on the part's frames
  // (points also on base or ground).
  if (f.find("points") || f.find("masses")) read_elements(f, s, own);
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
