// description_reader.hpp — the Reader: a description's YAML -> Description, validated (internal to
// the loader; load_description.hpp is the interface).
//
// Reading happens in two passes: first every name that expressions can use (parameters,
// coordinates of all subsystems), then the values, so that an expression's error can tell an
// unknown name from one used where it is not allowed. The Reader's methods are defined in the
// file of their job, named at each group below.
#pragma once

#include <yaml-cpp/yaml.h>

#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "description.hpp"
#include "diagnostic.hpp"
#include "expression_parser.hpp"

namespace mechgen::loader {

// One key: value pair of a YAML map.
struct Entry {
  std::string key;
  Mark mark;  // of the key
  YAML::Node value;
};

// What a name is, for the clash checks of one namespace.
struct Declared {
  std::string kind;  // "parameter", "coordinate", ...
  Mark mark;
};

class Reader {
 public:
  Reader(std::string file, std::string source)
      : file_(std::move(file)), source_(std::move(source)) {}

  Description read(const YAML::Node& root);

 private:
  // ---- description_reader.cpp: fields, names and values of any section ----

  // The keys of one map, checked against the ones it may have.
  class Fields {
   public:
    Fields(Reader& r, const YAML::Node& map, const Mark& where, const std::string& owner,
           const std::vector<std::string>& known, const std::vector<std::string>& required);
    const Entry* find(const std::string& key) const {
      for (const auto& e : entries_)
        if (e.key == key) return &e;
      return nullptr;
    }
    const Entry& get(const std::string& key) const { return *find(key); }  // for required keys
   private:
    std::vector<Entry> entries_;
  };

  // A node's place; `fallback` (the key's) for an empty value, which yaml-cpp marks at the
  // next token.
  Mark mark(const YAML::Node& n, const Mark& fallback) const {
    auto m = n.Mark();
    if (m.line < 0 || n.IsNull()) return fallback;
    return {file_, m.line + 1, m.column + 1};
  }
  [[noreturn]] void fail(const Mark& m, const std::string& message) const {
    throw DescriptionError(m, message);
  }
  // A mark as "LINE:COL", or "FILE:LINE:COL" in another file (relative to the current one's).
  std::string where(const Mark& m) const;

  std::vector<Entry> map_entries(const YAML::Node& map, const Mark& where, const std::string& what,
                                 const std::string& item);
  std::string scalar(const YAML::Node& n, const Mark& where, const std::string& what);
  void check_name(const std::string& name, const Mark& m, const std::string& kind);
  void declare_symbol(const std::string& name, const Mark& m, const std::string& kind);
  Expr expression(const YAML::Node& n, const Mark& where, const std::string& what, Allowed allowed,
                  const ExpressionParser& parser);
  Vec3 vector(const Entry* e, const Mark& where, const std::string& what, Allowed allowed,
              const ExpressionParser& parser);
  void check_positive(const Expr& e, const YAML::Node& n, const std::string& what);
  void check_not_negative(const Expr& e, const YAML::Node& n, const std::string& what);
  void check_sign(const Expr& e, const YAML::Node& n, const std::string& what, bool strict);
  Vec3 unit_vector(const Entry& e, const std::string& what, const ExpressionParser& parser);

  // ---- load_description.cpp: the steps of read() ----

  // A subsystem body defined once under parts: (inline or in its own file).
  struct Part {
    std::string name;
    Mark mark;
    std::string file;    // the file the body is written in
    std::string source;  // that file's text
    std::optional<Fields> fields;
    std::vector<std::pair<std::string, Mark>> coordinates;  // the part's own names
  };
  // Where a subsystem's content comes from: its own keys, or an instance of a part.
  struct Source {
    std::optional<Fields> fields;  // the subsystem's keys (an instance's keys for an instance)
    const Part* part = nullptr;
    std::vector<std::string> part_coordinates;  // instance: the part's name of each coordinate
  };
  void read_header(const Fields& f);
  std::vector<Entry> declare_parameters(const Fields& f);
  std::vector<Source> declare_subsystems(const Entry& subsystems);
  void read_subsystem_values(std::vector<Source>& sources, const ExpressionParser& everywhere);
  void read_joining_sections(const Fields& f, const Mark& top, const ExpressionParser& everywhere);
  void read_parameter_default(const Entry& e, Parameter& p, const ExpressionParser& parser);

  // ---- read_subsystem.cpp: coordinates, speeds, frames ----
  void read_coordinates(const Fields& f, Subsystem& s);
  const YAML::Node& coordinate_list(const Entry& e, const std::string& owner);
  void add_coordinate(const std::string& name, const Mark& m, Subsystem& s);
  void read_speeds(const Fields& f, Subsystem& s, const ExpressionParser& parser,
                   const std::string& prefix = "");
  void read_frames(const Fields& f, Subsystem& s, const ExpressionParser& parser);
  Frame read_frame(const Entry& entry, const ExpressionParser& parser, Mark& parent_mark);
  void refuse_axis_if_planar(const Fields& k, const std::string& owner);

  // ---- read_elements.cpp: bodies, point masses, points ----
  void read_elements(const Fields& f, Subsystem& s, const ExpressionParser& parser);
  using ElementNames = std::map<std::string, Declared>;  // a subsystem's bodies, masses, points
  void declare_element(ElementNames& names, const Entry& e, const std::string& kind);
  std::string element_frame(const Fields& k, const std::string& owner, bool ground_ok,
                            const Subsystem& s);
  RigidBody read_body(const Entry& entry, const Subsystem& s, const ExpressionParser& parser);
  PointMass read_point_mass(const Entry& entry, const Subsystem& s, const ExpressionParser& parser);
  Point read_point(const Entry& entry, const Subsystem& s, const ExpressionParser& parser);
  void read_inertia(const Entry& e, const std::string& owner, RigidBody& b,
                    const ExpressionParser& parser);
  void read_orientation(const Entry& e, const std::string& owner, RigidBody& b,
                        const ExpressionParser& parser);

  // ---- read_parts.cpp: parts and their instances ----
  // Reads nodes of another file (a part's): marks and columns refer to it while alive.
  class InFile {
   public:
    InFile(Reader& r, const std::string& file, const std::string& source)
        : r_(r), file_(std::move(r.file_)), source_(std::move(r.source_)) {
      r.file_ = file;
      r.source_ = source;
    }
    ~InFile() {
      r_.file_ = std::move(file_);
      r_.source_ = std::move(source_);
    }
    InFile(const InFile&) = delete;
    InFile& operator=(const InFile&) = delete;

   private:
    Reader& r_;
    std::string file_, source_;
  };
  void read_parts(const Entry& e);
  Part read_part(const Entry& entry);
  YAML::Node include_part(const YAML::Node& body, const Mark& where, const std::string& owner,
                          Part& part);
  void refuse_nested_parts(const YAML::Node& body, const Mark& body_mark, const std::string& owner);
  void read_part_coordinates(Part& part, const std::string& owner);
  void read_instance_coordinates(const Entry& e, Source& src, Subsystem& s);
  void read_instance(Source& src, Subsystem& s, const ExpressionParser& everywhere,
                     const ExpressionParser& own);
  Description instance_symbols(const Source& src, const Subsystem& s,
                               const ExpressionParser& everywhere);
  void place_on_base(const Entry& b, const Part& part, Subsystem& s,
                     const ExpressionParser& everywhere);

  // ---- read_joining.cpp: what joins the subsystems ----
  void read_actuators(const Entry& e);
  void read_independent(const Entry& e);
  void read_couplings(const Entry& e);
  std::string point_name(const YAML::Node& item, const Mark& where, const std::string& what);
  void read_distances(const Entry& e, const ExpressionParser& parser);
  void read_constraints(const Entry& e, const ExpressionParser& parser);
  void read_assembly(const Entry& e, const ExpressionParser& parser);
  void require_assembly_guess(const Fields& f, const Mark& top);

  // ---- read_balance.cpp ----
  void read_balance(const Entry& e, const ExpressionParser& parser);
  void read_balance_unknowns(const Entry& unknowns, const std::string& what, Balance& b);
  void require_balance_parameter(const std::string& name, const Mark& m);
  void read_balance_fixes(const Entry& fix, const ExpressionParser& parser, Balance& b);
  void read_balanced_subsystems(const Entry& only, Balance& b);

  // ---- read_forces.cpp ----
  // Whose forces: a subsystem's (its points; its coordinates by the names the section is written
  // in, a part's own names for a part) or, with no subsystem, the whole mechanism's.
  struct ForceScope {
    Subsystem* subsystem = nullptr;
    std::vector<std::string> written_coordinates;
  };
  void read_forces(const Entry& e, const ForceScope& scope, const ExpressionParser& parser);
  std::string force_type(const Entry& entry);
  Expr force_value(const Fields& k, const std::string& key, const std::string& what,
                   const Mark& where, const ExpressionParser& parser, bool signed_ok);
  Spring read_spring(const Entry& entry, const ForceScope& scope, const ExpressionParser& parser);
  std::string force_point(const YAML::Node& item, const Mark& where, const ForceScope& scope,
                          const std::string& owner);
  TorsionSpring read_torsion_spring(const Entry& entry, const ForceScope& scope,
                                    const ExpressionParser& parser);
  const Coordinate& force_coordinate(const YAML::Node& item, const Mark& where,
                                     const ForceScope& scope, const std::string& owner);
  void place_spring(Spring s, const ForceScope& scope);
  void place_torsion_spring(TorsionSpring t, const ForceScope& scope);

  std::string file_;
  std::string source_;
  std::vector<std::string> force_names_;  // every force's, qualified: one namespace
  Description d_;
  std::map<std::string, Declared> symbols_;      // parameters, coordinates, speeds: one namespace
  std::map<std::string, std::string> owner_of_;  // coordinate -> subsystem
  std::vector<Part> parts_;  // stable: reserved before filling (Sources point into it)
  GiNaC::exmap defaults_;    // parameter -> default value, once pass 2 has read them
};

}  // namespace mechgen::loader
