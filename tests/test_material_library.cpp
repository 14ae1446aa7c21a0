// The material library (include/hvsph/material/library.hpp): the solids and the ideal gases that
// examples, tests and hvsph-run's scene files name. Every entry has a source; the names are
// unique across both tables (a scene names either kind the same way); the lookups find every
// entry and refuse unknown names listing the known ones; each entry's EOS carries its parameters.
#include <doctest/doctest.h>

#include <hvsph/material/library.hpp>

#include <set>
#include <stdexcept>
#include <string>

#include "unity_namespace.hpp"

namespace HVSPH_UNITY_ID {

TEST_CASE("every library material and gas has a unique name, a description and a source") {
  std::set<std::string> names;
  for (const hvsph::Material& m : hvsph::material_library()) {
    CHECK(names.insert(m.name).second);
    CHECK(std::string(m.description).size() > 0);
    CHECK(std::string(m.source).size() > 0);
    CHECK(&hvsph::find_material(m.name) == &m);
  }
  for (const hvsph::Gas& g : hvsph::gas_library()) {
    CHECK(names.insert(g.name).second);
    CHECK(std::string(g.description).size() > 0);
    CHECK(std::string(g.source).size() > 0);
    CHECK(&hvsph::find_gas(g.name) == &g);
  }
}

TEST_CASE("a library gas's EOS is the ideal gas of its gamma") {
  for (const hvsph::Gas& g : hvsph::gas_library()) {
    const hvsph::IdealGas eos = g.eos();
    CHECK(eos.gamma == g.gamma);
    const double rho = 2.0, e = 3.0;
    // Toro 2009, eq. 1.9: p = (γ - 1) ρ e
    CHECK(eos.state(rho, e).pressure == doctest::Approx((g.gamma - 1.0) * rho * e));
  }
  CHECK(hvsph::find_gas("ideal-gas").gamma == 1.4);
  CHECK(hvsph::find_gas("monatomic-gas").gamma == 5.0 / 3.0);
}

TEST_CASE("an unknown gas is refused with the known names") {
  try {
    hvsph::find_gas("argon");
    FAIL("find_gas accepted an unknown name");
  } catch (const std::invalid_argument& e) {
    CHECK(std::string(e.what()) == "unknown gas 'argon' (known: ideal-gas, monatomic-gas)");
  }
}

}  // namespace HVSPH_UNITY_ID
