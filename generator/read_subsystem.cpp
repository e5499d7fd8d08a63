// read_subsystem.cpp — a subsystem's coordinates, speeds (quasi-velocities) and frames.
#include <map>
#include <string>
#include <vector>

#include "description_reader.hpp"
#include "description_values.hpp"
#include "message_text.hpp"
#include "reader_messages.hpp"

namespace mechgen::loader {

void Reader::read_coordinates(const Fields& f, Subsystem& s) {
  const Entry& e = f.get("coordinates");
  for (const auto& item : coordinate_list(e, "subsystem '" + s.name + "'")) {
    Mark m = mark(item, e.mark);
    add_coordinate(scalar(item, m, "a coordinate"), m, s);
  }
}

// The coordinates [q1, q2, ...] of `owner` (a subsystem or a part): a sequence, not empty.
const YAML::Node& Reader::coordinate_list(const Entry& e, const std::string& owner) {
  if (!e.value.IsNull() && !e.value.IsSequence())
    fail(mark(e.value, e.mark), "the coordinates of " + owner +
                                    " must be a sequence [q1, q2, ...], got " + kind_of(e.value));
  if (e.value.IsNull() || e.value.size() == 0) fail(e.mark, owner + " has no coordinates");
  return e.value;
}

void Reader::add_coordinate(const std::string& name, const Mark& m, Subsystem& s) {
  declare_symbol(name, m, "coordinate");
  Coordinate c{name, GiNaC::symbol(name), GiNaC::symbol(name + "'"), GiNaC::symbol(name + "''"),
               m};
  d_.symbols[name] = c.symbol;
  d_.symbols[name + "'"] = c.rate;
  owner_of_[name] = s.name;
  s.coordinates.push_back(std::move(c));
}

// Quasi-velocities: one per coordinate, linear and homogeneous in the rates, independent.
void Reader::read_speeds(const Fields& f, Subsystem& s, const ExpressionParser& parser,
                         const std::string& prefix) {
  const Entry* e = f.find("speeds");
  if (!e) return;
  std::string owner = "subsystem '" + s.name + "'";
  auto entries = map_entries(e->value, e->mark, "speeds", "speed");
  if (entries.size() != s.coordinates.size())
    fail(e->mark, owner + " has " + std::to_string(s.coordinates.size()) + " coordinate" +
                      (s.coordinates.size() == 1 ? "" : "s") + " but " +
                      std::to_string(entries.size()) + " speed" + (entries.size() == 1 ? "" : "s") +
                      "; give one speed per coordinate");
  GiNaC::matrix jacobian(s.coordinates.size(), s.coordinates.size());
  GiNaC::exmap no_rates;
  for (const auto& c : s.coordinates) no_rates[c.rate] = 0;
  for (std::size_t i = 0; i < entries.size(); ++i) {
    const std::string name = prefix + entries[i].key;
    declare_symbol(name, entries[i].mark, "speed");
    std::string what = "speed '" + name + "'";
    Expr def = expression(entries[i].value, entries[i].mark, what, Allowed::rates, parser);
    try {
      for (const auto& a : s.coordinates)
        for (const auto& b : s.coordinates)
          if (!def.value.diff(a.rate).diff(b.rate).normal().is_zero())
            fail(def.mark,
                 what + " must be linear in the rates, but " + a.name + "' appears nonlinearly");
      if (!def.value.subs(no_rates).normal().is_zero())
        fail(def.mark, what + " has a term without a rate; a speed combines rates, as in " +
                           s.coordinates[0].name + "' + ...");
      for (std::size_t j = 0; j < s.coordinates.size(); ++j)
        jacobian(i, j) = def.value.diff(s.coordinates[j].rate);
    } catch (const DescriptionError&) {
      throw;
    } catch (const std::exception& x) {
      fail(def.mark, what + " cannot be checked: " + x.what());
    }
    s.speeds.push_back({name, def});
  }
  if (jacobian.determinant().normal().is_zero())
    fail(e->mark, "the speeds of " + owner +
                      " are not independent (their Jacobian with respect to the rates is "
                      "singular)");
}

namespace {

// Every frame's parent is ground or another frame of the subsystem, and no chain of parents
// comes back to where it started.
void check_parents(const std::vector<Frame>& frames, const std::vector<Mark>& parent_marks,
                   const std::map<std::string, std::size_t>& index) {
  for (std::size_t i = 0; i < frames.size(); ++i) {
    const Frame& fr = frames[i];
    if (fr.parent == fr.name)
      throw DescriptionError(parent_marks[i], "frame '" + fr.name + "' is its own parent");
    if (fr.parent != "ground" && !index.count(fr.parent))
      throw DescriptionError(parent_marks[i],
                             "frame '" + fr.name + "' has unknown parent " + quote(fr.parent));
  }
  // A frame is on a cycle when following its parents leads back to it.
  for (std::size_t i = 0; i < frames.size(); ++i) {
    std::string path = frames[i].name;
    std::size_t j = i;
    for (std::size_t steps = 0; steps < frames.size() && frames[j].parent != "ground"; ++steps) {
      j = index.at(frames[j].parent);
      path += " -> " + frames[j].name;
      if (j == i)
        throw DescriptionError(parent_marks[i], "frames form a cycle: " + path +
                                                    " (every chain of parents must end at 'ground')");
    }
  }
}

// Parents before children; otherwise in the order written.
std::vector<Frame> parents_first(const std::vector<Frame>& frames,
                                 const std::map<std::string, std::size_t>& index) {
  std::vector<Frame> ordered;
  std::vector<bool> placed(frames.size(), false);
  auto place = [&](auto&& self, std::size_t i) -> void {
    if (placed[i]) return;
    if (frames[i].parent != "ground") self(self, index.at(frames[i].parent));
    placed[i] = true;
    ordered.push_back(frames[i]);
  };
  for (std::size_t i = 0; i < frames.size(); ++i) place(place, i);
  return ordered;
}

}  // namespace

void Reader::read_frames(const Fields& f, Subsystem& s, const ExpressionParser& parser) {
  const Entry* e = f.find("frames");
  if (!e) return;
  std::vector<Frame> frames;
  std::vector<Mark> parent_marks;
  for (const auto& entry : map_entries(e->value, e->mark, "frames", "frame"))
    frames.push_back(read_frame(entry, parser, parent_marks.emplace_back()));
  std::map<std::string, std::size_t> index;
  for (std::size_t i = 0; i < frames.size(); ++i) index[frames[i].name] = i;
  check_parents(frames, parent_marks, index);
  for (Frame& fr : parents_first(frames, index)) s.frames.push_back(std::move(fr));
}

// One frame: its parent (named; checked once all are read), where it is and how it moves.
Frame Reader::read_frame(const Entry& entry, const ExpressionParser& parser, Mark& parent_mark) {
  check_name(entry.key, entry.mark, "frame");
  if (entry.key == "ground")
    fail(entry.mark, "'ground' is reserved: it is the fixed frame every chain starts from");
  std::string owner = "frame '" + entry.key + "'";
  Fields k(*this, entry.value, entry.mark, owner,
           {"parent", "origin", "angle", "offset", "direction", "axis"}, {"parent"});
  refuse_axis_if_planar(k, owner);
  Frame fr;
  fr.name = entry.key;
  fr.mark = entry.mark;
  const Entry& parent = k.get("parent");
  fr.parent = scalar(parent.value, parent.mark, "the parent of " + owner);
  parent_mark = mark(parent.value, parent.mark);
  fr.origin =
      vector(k.find("origin"), entry.mark, "the origin of " + owner, Allowed::coordinates, parser);
  if (const Entry* a = k.find("angle"))
    fr.angle = expression(a->value, a->mark, "the angle of " + owner, Allowed::coordinates, parser);
  if (const Entry* o = k.find("offset"))
    fr.offset = expression(o->value, o->mark, "the offset of " + owner, Allowed::coordinates, parser);
  if (const Entry* axis = k.find("axis"))
    fr.axis = unit_vector(*axis, "the axis of " + owner, parser);
  else
    fr.axis = vec(zero(entry.mark), zero(entry.mark), {1, entry.mark}, entry.mark);
  const Entry* dir = k.find("direction");
  if (dir && !fr.offset)
    fail(dir->mark, owner + " has a direction but no offset (direction is the axis of a "
                            "prismatic joint)");
  if (dir)
    fr.direction = unit_vector(*dir, "the direction of " + owner, parser);
  else
    fr.direction = vec({1, entry.mark}, zero(entry.mark), zero(entry.mark), entry.mark);
  return fr;
}

// A planar description's frames all rotate about z: an axis is refused at its key.
void Reader::refuse_axis_if_planar(const Fields& k, const std::string& owner) {
  if (const Entry* axis = k.find("axis"); axis && d_.planar)
    fail(axis->mark, owner + " has an axis, but the description is planar (every frame rotates "
                             "about z); write 'dimensions: 3' at the top for a spatial mechanism");
}

}  // namespace mechgen::loader
