#include "input_files.hpp"

#include <algorithm>
#include <filesystem>
#include <stdexcept>

namespace mechgen {

std::vector<std::string> input_files(const Description& d) {
  std::vector<std::string> files;
  auto add = [&](const Mark& m) {
    if (!m.file.empty() && std::find(files.begin(), files.end(), m.file) == files.end()) files.push_back(m.file);
  };
  add({d.file, 1, 1});
  // An included part's elements are marked in the part file: every element of every subsystem.
  for (const Subsystem& s : d.subsystems) {
    add(s.mark);
    for (const Coordinate& c : s.coordinates) add(c.mark);
    for (const Frame& f : s.frames) add(f.mark);
    for (const RigidBody& b : s.bodies) add(b.mark);
    for (const PointMass& m : s.masses) add(m.mark);
    for (const Point& p : s.points) add(p.mark);
  }
  return files;
}

std::string input_list(const std::vector<std::string>& files) {
  std::string list;
  for (const std::string& f : files) {
    if (f.find('\n') != std::string::npos) throw std::runtime_error("--inputs: a file name holds a newline");
    list += std::filesystem::absolute(f).lexically_normal().string();
    list += '\n';
  }
  return list;
}

}  // namespace mechgen
