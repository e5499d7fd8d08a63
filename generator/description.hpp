// description.hpp — a mechanism description as plain values, after parsing and validation.
//
// Every element carries the Mark (file, line, column) it came from, so that later stages
// (derivation, balancing) can still point a user at the offending YAML. Expressions are
// GiNaC expressions over the symbols of one SymbolTable: the same name is always the same
// symbol, so that terms cancel.
#pragma once

#include <ginac/ginac.h>

#include <map>
#include <optional>
#include <string>
#include <vector>

namespace mechgen {

struct Mark {
  std::string file;
  int line = 0;    // 1-based; 0 = unknown
  int column = 0;  // 1-based
};

struct Expr {
  GiNaC::ex value;
  Mark mark;
};

// Vectors are always stored with three components; planar descriptions give two and the
// third is 0 (the kinematics core is 3D; planar is the case where every rotation is about z).
struct Vec3 {
  Expr x, y, z;
  Mark mark;
};

struct Parameter {
  std::string name;
  GiNaC::symbol symbol;
  GiNaC::numeric default_value;  // exact (decimals are read as fractions)
  Mark mark;
};

struct Coordinate {
  std::string name;
  GiNaC::symbol symbol;       // q
  GiNaC::symbol rate;         // q' (dq/dt)
  GiNaC::symbol acceleration; // q'' (d2q/dt2)
  Mark mark;
};

// A quasi-velocity p#_i = expression linear in the coordinate rates (docs/method.md §1.2).
struct Speed {
  std::string name;
  Expr definition;
};

enum class JointKind { fixed, revolute, prismatic };

// A frame placed in its parent: translate by origin (+ offset * direction), then rotate by
// angle about axis. Position of the frame's origin and the direction are in the parent's basis.
struct Frame {
  std::string name;
  std::string parent;  // "ground" for the inertial frame
  Vec3 origin;
  std::optional<Expr> angle;       // rotation about axis (revolute-like; any expression)
  Vec3 axis;                       // unit vector, parent basis; planar: [0, 0, 1]
  std::optional<Expr> offset;      // translation along direction (prismatic-like)
  Vec3 direction;                  // unit vector, parent basis
  Mark mark;
};

// A central inertia tensor, symmetric; entries in the body's inertia basis.
struct InertiaTensor {
  Expr xx, yy, zz, xy, xz, yz;
};

// The tensor as a symmetric 3x3 matrix in its own inertia basis. Here rather than in the
// kinematics because the loader checks numeric tensors with it and must not need the derivation.
inline GiNaC::matrix inertia_matrix(const InertiaTensor& t) {
  return GiNaC::matrix(3, 3, GiNaC::lst{t.xx.value, t.xy.value, t.xz.value, t.xy.value, t.yy.value,
                                        t.yz.value, t.xz.value, t.yz.value, t.zz.value});
}

struct RigidBody {
  std::string name;
  std::string frame;
  Expr mass;
  Vec3 com;      // centre of mass in the frame's coordinates
  Expr inertia;  // planar: central moment of inertia about z (= tensor.zz)
  // Spatial: the central inertia tensor in a basis rotated from the frame's by orientation_angle
  // about orientation_axis (0 about z: the frame's own basis). Planar: only zz is used.
  InertiaTensor tensor;
  Vec3 orientation_axis;
  Expr orientation_angle;
  Mark mark;
};

struct PointMass {
  std::string name;
  std::string frame;
  Expr mass;
  Vec3 at;  // position in the frame's coordinates
  Mark mark;
};

struct Point {
  std::string name;
  std::string frame;
  Vec3 at;
  Mark mark;
};

// Forces beyond gravity (docs/format.md, Forces). Springs are conservative: their potential
// energy joins gravity's. A spring of one subsystem names that subsystem's points and
// coordinates; one of the whole mechanism (between subsystems) names points "subsystem.point".
// Linear spring between two points: Ep = 1/2 k (|a - b| - L0)^2 (L0 = 0: 1/2 k |a - b|^2).
struct Spring {
  std::string name;
  std::string point_a, point_b;
  Expr stiffness;    // k, parameters only
  Expr free_length;  // L0, parameters only; 0 when not written
  Mark mark;
};

// Torsion spring on a coordinate, or between two (the angle is the second minus the first):
// Ep = 1/2 k (angle - rest_angle)^2.
struct TorsionSpring {
  std::string name;
  std::vector<std::string> coordinates;  // one or two; the mechanism's names
  Expr angle;                            // q, or q2 - q1
  Expr stiffness;
  Expr rest_angle;
  Mark mark;
};

// One list per kind: the derivation treats each kind its own way (springs: potential energy).
struct Forces {
  std::vector<Spring> springs;
  std::vector<TorsionSpring> torsion_springs;
  bool empty() const { return springs.empty() && torsion_springs.empty(); }
};

struct Subsystem {
  std::string name;
  std::vector<Coordinate> coordinates;
  std::vector<Speed> speeds;  // empty: p# = q'
  std::vector<Frame> frames;  // in dependency order (a parent before its children)
  std::vector<RigidBody> bodies;
  std::vector<PointMass> masses;
  std::vector<Point> points;
  Forces forces;  // those acting within this subsystem only (its own points and coordinates)
  Mark mark;
};

struct Actuator {
  std::string name;
  std::string coordinate;
  Mark mark;
};

// "Point a of one subsystem coincides with point b of another" (one equation per dimension).
// Points are named "subsystem.point".
struct Coupling {
  std::string point_a, point_b;
  Mark mark;
};

// "Points a and b stay at the distance length" (one equation |r_a - r_b|^2 = length^2): a rod
// with a spherical joint at each end.
struct Distance {
  std::string point_a, point_b;
  Expr length;
  Mark mark;
};

// Static balancing (docs/method.md §3): parameters to solve for so that gravity does no work in any
// posture, and optional extra equations fixing the free parameters of a family of solutions.
struct Balance {
  std::vector<std::string> unknowns;  // parameter names, in the order given
  std::vector<Mark> unknown_marks;
  std::vector<Expr> fix;              // each expression = 0, in parameters
  // The subsystems whose weight is balanced; empty: the whole mechanism on its constraints.
  // Listed: each listed subsystem's own potential energy must be constant in its coordinates
  // (the others' weight stays in g#).
  std::vector<std::string> subsystems;
  Mark mark;
};

struct Description {
  std::string file;
  std::string name;     // C identifier; the kernels' namespace
  std::string summary;
  bool planar = true;   // dimensions 2: every rotation about z, every vector in the x-y plane
  std::vector<Parameter> parameters;
  Vec3 gravity;
  std::vector<Subsystem> subsystems;
  std::vector<Actuator> actuators;
  std::vector<std::string> independent;  // coordinate names; default: all
  Mark independent_mark;                 // the `independent` key; line 0 when not written
  std::vector<Coupling> couplings;
  std::vector<Distance> distances;
  std::vector<Expr> constraints;         // free-form phi_j(q) = 0
  std::optional<Balance> balance;
  // Forces between subsystems (points "subsystem.point"); forces written at the top level within
  // one subsystem are moved to it.
  Forces forces;
  // Assembly guess for closed chains: coordinate -> number (exact when rational, else
  // evaluated), with the parameters at their defaults. Coordinates not listed have no guess.
  std::map<std::string, Expr> assembly;
  Mark mark;

  // The one symbol table of this description (parameters, coordinates, rates).
  GiNaC::symtab symbols;
};

}  // namespace mechgen
