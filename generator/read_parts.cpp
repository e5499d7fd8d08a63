// read_parts.cpp — parts (a subsystem body written once, inline or in its own file) and the
// subsystems that are instances of them: renamed coordinates, mapped parameters, a base frame.
#include <algorithm>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "description_reader.hpp"
#include "description_text.hpp"
#include "description_values.hpp"
#include "message_text.hpp"
#include "reader_messages.hpp"
#include "yaml_document.hpp"

namespace mechgen::loader {

// parts: name -> {include: FILE} or an inline subsystem body. Only the keys and the
// coordinates are read here; the expressions are read for each instance, in its symbols.
void Reader::read_parts(const Entry& e) {
  auto entries = map_entries(e.value, e.mark, "parts", "part");
  parts_.reserve(entries.size());
  for (const auto& entry : entries) parts_.push_back(read_part(entry));
}

Reader::Part Reader::read_part(const Entry& entry) {
  check_name(entry.key, entry.mark, "part");
  const std::string owner = "part '" + entry.key + "'";
  Part part;
  part.name = entry.key;
  part.mark = entry.mark;
  part.file = file_;
  part.source = source_;
  YAML::Node body = entry.value;
  Mark body_mark = entry.mark;
  if (body.IsMap() && body["include"]) {
    body = include_part(body, entry.mark, owner, part);
    body_mark = {part.file, 1, 1};
  }
  InFile in(*this, part.file, part.source);
  refuse_nested_parts(body, body_mark, owner);
  part.fields.emplace(*this, body, body_mark, owner,
                      std::vector<std::string>{"coordinates", "speeds", "frames", "bodies",
                                               "masses", "points", "forces"},
                      std::vector<std::string>{"coordinates"});
  read_part_coordinates(part, owner);
  return part;
}

// {include: FILE}: the body is FILE's one document (relative to the including file); `part`
// takes the file's name and text.
YAML::Node Reader::include_part(const YAML::Node& body, const Mark& where,
                                const std::string& owner, Part& part) {
  Fields k(*this, body, where, owner + " (a part given by include: has no other key)",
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
  part.file = path.string();
  return load_yaml(*file.text, part.file, part.source, "a part (one subsystem body)",
                   "a part file");
}

// A part is one subsystem body: include: and parts: inside it are refused by name, at the key.
void Reader::refuse_nested_parts(const YAML::Node& body, const Mark& body_mark,
                                 const std::string& owner) {
  if (!body.IsMap()) return;
  for (const char* nested : {"include", "parts"})
    if (body[nested])
      for (auto it = body.begin(); it != body.end(); ++it)
        if (it->first.IsScalar() && it->first.Scalar() == nested)
          fail(mark(it->first, body_mark),
               "a part is one subsystem body and cannot include other parts ('" +
                   std::string(nested) + "' in " + owner + ")");
}

// The part's coordinates, named as its expressions use them.
void Reader::read_part_coordinates(Part& part, const std::string& owner) {
  const Entry& c = part.fields->get("coordinates");
  for (const auto& item : coordinate_list(c, owner)) {
    Mark m = mark(item, c.mark);
    std::string name = scalar(item, m, "a coordinate");
    check_name(name, m, "coordinate");
    for (const auto& [other, first] : part.coordinates)
      if (other == name)
        fail(m, "duplicate coordinate '" + name + "' in " + owner + " (first at " + at(first) +
                    ")");
    part.coordinates.emplace_back(name, m);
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
  const Description symbols = instance_symbols(src, s, everywhere);
  ExpressionParser parser(symbols, symbols.subsystems[0]);
  {
    InFile in(*this, part.file, part.source);
    // Speeds share the mechanism-wide namespace: an instance's are prefixed with its name.
    read_speeds(*part.fields, s, parser, s.name + "_");
    read_frames(*part.fields, s, parser);
    read_elements(*part.fields, s, parser);
    if (const Entry* e = part.fields->find("forces"))
      read_forces(*e, {&s, src.part_coordinates}, parser);
  }
  if (const Entry* b = f.find("base")) place_on_base(*b, part, s, everywhere);
  // points: and masses: extra points and point masses of this instance, on the part's frames
  // (points also on base or ground).
  if (f.find("points") || f.find("masses")) read_elements(f, s, own);
}

// The part's names in an instance: its coordinates are the instance's; its other symbols are
// the mechanism's parameters of the same name unless parameters: maps them. The one subsystem
// of the result is the scope of the part's expressions.
Description Reader::instance_symbols(const Source& src, const Subsystem& s,
                                     const ExpressionParser& everywhere) {
  const Part& part = *src.part;
  const std::string owner = "subsystem '" + s.name + "'";
  Description symbols;
  symbols.symbols["pi"] = GiNaC::Pi;
  for (const auto& p : d_.parameters) symbols.symbols[p.name] = p.symbol;
  if (const Entry* pe = src.fields->find("parameters"))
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
  return symbols;
}

// base: a fixed frame in the mechanism's ground that replaces the part's ground.
void Reader::place_on_base(const Entry& b, const Part& part, Subsystem& s,
                           const ExpressionParser& everywhere) {
  const std::string owner = "subsystem '" + s.name + "'";
  std::string what = "the base of " + owner;
  Fields k(*this, b.value, b.mark, what, {"origin", "angle", "axis"}, {});
  refuse_axis_if_planar(k, what);
  for (const Frame& fr : s.frames)
    if (fr.name == "base")
      fail(fr.mark, "frame 'base' of part '" + part.name + "' clashes with the base frame of " +
                        owner + " (placed by base:); rename the frame");
  Frame base;
  base.name = "base";
  base.parent = "ground";
  base.mark = b.mark;
  base.origin =
      vector(k.find("origin"), b.mark, "the origin of " + what, Allowed::parameters, everywhere);
  if (const Entry* a = k.find("angle"))
    base.angle =
        expression(a->value, a->mark, "the angle of " + what, Allowed::parameters, everywhere);
  if (const Entry* axis = k.find("axis"))
    base.axis = unit_vector(*axis, "the axis of " + what, everywhere);
  else
    base.axis = vec(zero(b.mark), zero(b.mark), {1, b.mark}, b.mark);
  base.direction = vec({1, b.mark}, zero(b.mark), zero(b.mark), b.mark);
  for (Frame& fr : s.frames)
    if (fr.parent == "ground") fr.parent = "base";
  for (Point& p : s.points)
    if (p.frame == "ground") p.frame = "base";
  s.frames.insert(s.frames.begin(), std::move(base));
}

}  // namespace mechgen::loader
