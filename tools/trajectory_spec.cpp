// trajectory_spec.cpp — see trajectory_spec.hpp.
#include "tools/trajectory_spec.hpp"

#include "tools/assignments.hpp"
#include "tools/built_in_model.hpp"

#include <algorithm>
#include <cmath>
#include <optional>
#include <stdexcept>
#include <string_view>
#include <vector>

namespace mechgen::tools {

namespace {

using runtime::Model;

// A spec's K=V keys, taken one by one; what is left afterwards is unknown.
class SpecKeys {
 public:
  explicit SpecKeys(std::optional<std::string_view> text) {
    if (text) keys_ = parse_assignments({std::string(*text)}, "--trajectory");
  }
  bool has(const char* key) const {
    return std::any_of(keys_.begin(), keys_.end(), [&](const Assignment& a) { return a.name == key; });
  }
  double take_or(const char* key, double fallback) {
    const auto it = std::find_if(keys_.begin(), keys_.end(), [&](const Assignment& a) { return a.name == key; });
    if (it == keys_.end()) return fallback;
    const double v = it->value;
    keys_.erase(it);
    return v;
  }
  // "unknown key 'w' for --trajectory <what>" when any key is left.
  void expect_empty(const std::string& what) const {
    if (!keys_.empty()) throw InputError("unknown key '" + keys_.front().name + "' for --trajectory " + what);
  }

 private:
  std::vector<Assignment> keys_;
};

// "KIND:K=V,..." -> KIND (trimmed) and the text after the colon (none without one; "KIND:" has an
// empty list, which parse_assignments refuses).
std::pair<std::string, std::optional<std::string_view>> split_kind(std::string_view spec) {
  const auto colon = spec.find(':');
  if (colon == std::string_view::npos) return {std::string(trim(spec)), std::nullopt};
  return {std::string(trim(spec.substr(0, colon))), spec.substr(colon + 1)};
}

Eigen::VectorXd independent_guess(const Model& model) {
  Eigen::VectorXd rest(model.n_independent());
  for (int i = 0; i < model.n_independent(); ++i)
    rest(i) = model.assembly_guess()[static_cast<std::size_t>(
        model.independent_indices()[static_cast<std::size_t>(i)])];
  return rest;
}

// The name of the point in "point:NAME,...", checked against the model's points.
std::string point_name(const Model& model, std::string_view name_text) {
  const std::string name(trim(name_text));
  if (name.empty())
    throw InputError("--trajectory point: needs a point name (point:NAME,circle:... or point:NAME,line:...)");
  if (runtime::index_of(model.point_names(), name) < 0) {
    std::string known;
    for (std::string_view p : model.point_names()) known += (known.empty() ? "" : ", ") + std::string(p);
    throw InputError("unknown point '" + name + "' in --trajectory for " + std::string(model.name()) +
                     " (points: " + (known.empty() ? "none" : known) + ")");
  }
  return name;
}

// The target of "point:NAME,SHAPE:K=V,..." from its keys (`what`: "point:NAME,SHAPE" for messages).
runtime::PointTarget point_target(const Model& model, const std::string& shape, const std::string& what,
                                  SpecKeys& keys) {
  auto take = [&](const char* key) {
    if (!keys.has(key)) throw InputError("--trajectory " + what + " needs " + key);
    return keys.take_or(key, 0.0);
  };
  // A spatial model's paths take a third coordinate (cz; az, bz): the circle is horizontal, at
  // height cz, the line any segment. A planar model has no third coordinate to give.
  const bool spatial = model.n_dimensions() == 3;
  for (const char* key : {"cz", "az", "bz"})
    if (!spatial && keys.has(key))
      throw InputError("--trajectory " + what + ": '" + key + "' is for spatial mechanisms; " +
                       std::string(model.name()) + " is planar");
  const auto point3 = [&](const char* x, const char* y, const char* z) {
    Eigen::VectorXd v(model.n_dimensions());
    v(0) = take(x);
    v(1) = take(y);
    if (spatial) {
      if (!keys.has(z))
        throw InputError("--trajectory " + what + " needs " + z + ": " + std::string(model.name()) + " is spatial");
      v(2) = take(z);
    }
    return v;
  };
  try {
    if (shape == "circle") {
      const Eigen::VectorXd centre = point3("cx", "cy", "cz");
      const double r = take("r"), f = keys.take_or("f", 1.0);
      return runtime::PointTarget::circle(centre, r, f);
    }
    if (shape == "line") {
      const Eigen::VectorXd a = point3("ax", "ay", "az"), b = point3("bx", "by", "bz");
      return runtime::PointTarget::line(a, b, keys.take_or("T", 1.0));
    }
  } catch (const std::invalid_argument& e) {
    throw InputError(std::string("--trajectory: ") + e.what());
  }
  throw InputError("unknown point path '" + shape + "' in --trajectory (paths: circle, line)");
}

// spec = point:NAME,SHAPE:K=V,...
TrajectorySpec parse_point_spec(const Model& model, const std::string& spec) {
  const std::string_view body = std::string_view(spec).substr(std::string_view("point:").size());
  const auto comma = body.find(',');
  PointSpec point{point_name(model, body.substr(0, comma)), {}};
  if (comma == std::string_view::npos)
    throw InputError("--trajectory point:" + point.point + " needs a path: point:" + point.point +
                     ",circle:... or point:" + point.point + ",line:...");
  const auto [shape, key_text] = split_kind(body.substr(comma + 1));
  const std::string what = "point:" + point.point + "," + shape;
  SpecKeys keys(key_text);
  point.target = point_target(model, shape, what, keys);
  const double offset = keys.take_or("offset", 0.0);
  keys.expect_empty(what);
  return {spec, offset, std::move(point)};
}

}  // namespace

bool effector_position(const Model& model) {
  if (model.n_independent() < 2) return false;
  const std::span<const std::string_view> units = model.coordinate_units();
  if (units.empty()) return false;  // a hand-written kernel set that does not say
  const std::span<const int> independent = model.independent_indices();
  return units[static_cast<std::size_t>(independent[0])] == "m" && units[static_cast<std::size_t>(independent[1])] == "m";
}

TrajectorySpec parse_trajectory_spec(const Model& model, const std::string& spec_in) {
  const bool effector = effector_position(model);
  const std::string spec = !spec_in.empty() ? spec_in : effector ? "circle" : "sine";
  if (spec.starts_with("point:")) return parse_point_spec(model, spec);
  const auto [kind, key_text] = split_kind(spec);
  SpecKeys keys(key_text);
  const Eigen::VectorXd rest = independent_guess(model);
  const double size = effector ? 0.05 : 0.5;  // m or rad: circle radius, sine amplitude, quintic step
  TrajectorySpec out{spec, 0.0, CircleSpec{}};
  if (kind == "circle") {
    if (model.n_independent() < 2) throw InputError("--trajectory circle needs two independent coordinates");
    const double cx = keys.take_or("cx", rest(0)), cy = keys.take_or("cy", rest(1));
    const double r = keys.take_or("r", size), f = keys.take_or("f", 1.0);
    out.shape = CircleSpec{cx, cy, r, f};
    out.offset = keys.take_or("offset", effector ? 0.01 : 0.05);
  } else if (kind == "sine") {
    const double amp = keys.take_or("amp", size), f = keys.take_or("f", 0.5);
    out.shape = SineSpec{amp, f, keys.take_or("bias", std::nan(""))};
    out.offset = keys.take_or("offset", effector ? 0.01 : 0.05);
  } else if (kind == "quintic") {
    const double delta = keys.take_or("delta", size), T = keys.take_or("T", 1.0);
    out.shape = QuinticSpec{delta, T};
    out.offset = keys.take_or("offset", 0.0);
    if (!(T > 0)) throw InputError("--trajectory quintic: T must be positive");
  } else {
    throw InputError("unknown trajectory '" + kind + "' in --trajectory (trajectories: circle, sine, quintic, point)");
  }
  keys.expect_empty(kind);
  return out;
}

TrajectoryChoice make_trajectory(const Model& model, const TrajectorySpec& spec) {
  TrajectoryChoice out;
  out.offset = spec.offset;
  out.spec = spec.text;
  const Eigen::VectorXd rest = independent_guess(model);
  const Eigen::Index n = rest.size();
  if (const auto* c = std::get_if<CircleSpec>(&spec.shape)) {
    out.trajectory = std::make_unique<runtime::Circle>(rest, 0, 1, c->cx, c->cy, c->r, c->f);
  } else if (const auto* s = std::get_if<SineSpec>(&spec.shape)) {
    const Eigen::VectorXd bias = std::isnan(s->bias) ? rest : Eigen::VectorXd::Constant(n, s->bias);
    out.trajectory = std::make_unique<runtime::JointSine>(bias, Eigen::VectorXd::Constant(n, s->amp),
                                                          Eigen::VectorXd::Constant(n, s->f), Eigen::VectorXd::Zero(n));
  } else if (const auto* q = std::get_if<QuinticSpec>(&spec.shape)) {
    out.trajectory = std::make_unique<runtime::Quintic>(rest, rest.array() + q->delta, 0.0, q->T);
  } else {
    const auto& p = std::get<PointSpec>(spec.shape);
    try {
      auto path = std::make_unique<runtime::PointPath>(model, p.point, p.target);
      out.point = path.get();
      out.trajectory = std::move(path);
    } catch (const std::exception& e) {
      throw InputError("--trajectory " + spec.text + ": " + e.what());
    }
  }
  return out;
}

}  // namespace mechgen::tools
