#include "shared_expressions.hpp"

#include <map>

namespace mechgen {

DECLARE_FUNCTION_1P(mechgen_shared)
REGISTER_FUNCTION(mechgen_shared, dummy())

GiNaC::ex shared(const GiNaC::ex& e) { return GiNaC::is_a<GiNaC::add>(e) ? mechgen_shared(e).hold() : e; }

bool is_shared(const GiNaC::ex& e) { return GiNaC::is_the_function<mechgen_shared_SERIAL>(e); }

namespace {

class Unshare : public GiNaC::map_function {
 public:
  GiNaC::ex operator()(const GiNaC::ex& e) override {
    if (e.nops() == 0) return e;
    if (auto it = memo_.find(e); it != memo_.end()) return it->second;
    const GiNaC::ex r = is_shared(e) ? (*this)(e.op(0)) : e.map(*this);
    memo_.emplace(e, r);
    return r;
  }

 private:
  std::map<GiNaC::ex, GiNaC::ex, GiNaC::ex_is_less> memo_;
};

class Substitute : public GiNaC::map_function {
 public:
  explicit Substitute(const GiNaC::exmap& map) : map_(map) {}
  GiNaC::ex operator()(const GiNaC::ex& e) override {
    if (auto it = map_.find(e); it != map_.end()) return it->second;
    if (e.nops() == 0) return e;
    if (auto it = memo_.find(e); it != memo_.end()) return it->second;
    const GiNaC::ex r = e.map(*this);
    memo_.emplace(e, r);
    return r;
  }

 private:
  const GiNaC::exmap& map_;
  std::map<GiNaC::ex, GiNaC::ex, GiNaC::ex_is_less> memo_;
};

}  // namespace

GiNaC::ex unshared(const GiNaC::ex& e) {
  Unshare u;
  return u(e);
}

GiNaC::ex substitute_shared(const GiNaC::ex& e, const GiNaC::exmap& map) {
  if (map.empty()) return e;
  Substitute s(map);
  return s(e);
}

}  // namespace mechgen
