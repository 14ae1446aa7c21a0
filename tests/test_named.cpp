// Tests for the one vocabulary of scheme names (interaction/named.hpp): each name and each type
// once in the table, the names of the variants, the dispatch to the type of a name, its message
// for an unknown name, and every program's subset (shock tubes, plate impacts, debris clouds)
// drawn from the table.
#include <doctest/doctest.h>

#include <hvsph/dimension/cartesian.hpp>
#include <hvsph/interaction/named.hpp>
#include <hvsph/scene/debris_cloud.hpp>
#include <hvsph/scene/plate_impact.hpp>
#include <hvsph/scene/shock_tube_run.hpp>
#include <set>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <vector>

#include "unity_namespace.hpp"

namespace HVSPH_UNITY_ID {

namespace {

// The aliases next to Standard (interaction/standard.hpp).
static_assert(
    std::is_same_v<hvsph::Standard<>,
                   hvsph::Standard<hvsph::MonaghanViscosity, hvsph::ArtificialConductivity>>);
static_assert(std::is_same_v<hvsph::StandardNoHeatFlux,
                             hvsph::Standard<hvsph::MonaghanViscosity, hvsph::NoHeatFlux>>);
static_assert(std::is_same_v<hvsph::StandardNoViscosity,
                             hvsph::Standard<hvsph::NoViscosity, hvsph::ArtificialConductivity>>);
static_assert(std::is_same_v<hvsph::StandardNoDissipation,
                             hvsph::Standard<hvsph::NoViscosity, hvsph::NoHeatFlux>>);

// Names of types, at compile time (std::get by type: each type is in the table once).
static_assert(std::string_view(hvsph::interaction_name<hvsph::Riemann>()) == "riemann");
static_assert(std::string_view(hvsph::interaction_name<hvsph::RiemannNoCohesion>()) ==
              "riemann-nc");
static_assert(std::string_view(hvsph::interaction_name<hvsph::StandardNoHeatFlux>()) ==
              "standard-no-heat-flux");

//! The name with_interaction_named gives `f` for `name`, and that it gave the entry of its type.
template <class List = hvsph::NamedInteractions>
std::string dispatched(const std::string& name) {
  const auto name_of = []<class I>(const hvsph::NamedInteraction<I>& entry) {
    CHECK(&entry == &hvsph::named_interaction<I>());
    return std::string(hvsph::interaction_name<I>());
  };
  return hvsph::with_interaction_named<List>(name, name_of);
}

std::string message_of(const std::string& name, const char* parameter) {
  try {
    hvsph::with_interaction_named<hvsph::PlateImpactInteractions>(
        name, [](const auto&) {}, parameter);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

//! The names of a per-program table (shock_tube_schemes(), plate_impact_schemes()).
template <class Table>
std::vector<std::string> names_of(const Table& table) {
  std::vector<std::string> out;
  for (const auto& entry : table) out.emplace_back(entry.name);
  return out;
}

template <class List>
std::vector<std::string> names_of_list() {
  std::vector<std::string> out;
  for (const hvsph::SchemeName& s : hvsph::scheme_names<List>()) out.emplace_back(s.name);
  return out;
}

}  // namespace

TEST_CASE("named: every name once, each with a description, and the dispatch finds it") {
  const std::vector<hvsph::SchemeName> all = hvsph::scheme_names();
  CHECK(all.size() == std::tuple_size_v<std::remove_cvref_t<decltype(hvsph::named_interactions)>>);
  std::set<std::string> seen;
  for (const hvsph::SchemeName& s : all) {
    CAPTURE(std::string(s.name));
    CHECK(seen.insert(s.name).second);
    CHECK(std::string(s.description).size() > 10);
    CHECK(dispatched(s.name) == s.name);
    CHECK(hvsph::has_scheme_named(s.name));
  }
  CHECK(hvsph::joined_scheme_names() ==
        "standard, standard-no-heat-flux, riemann, riemann-kc, riemann2, riemann2-kc, "
        "riemann-nc, riemann-kc-nc, riemann2-nc, riemann-sum, riemann2-sum, riemann2s-sum, "
        "riemann-hf-sum, riemann2-hf-sum, riemann-hllc-sum, riemann-exact-sum, riemann-hybrid-nc, "
        "riemann-hybrid-cd");
}

TEST_CASE("named: the variants' names say what they are") {
  using hvsph::interaction_name;
  CHECK(std::string(interaction_name<hvsph::Standard<>>()) == "standard");
  CHECK(std::string(interaction_name<hvsph::Riemann>()) == "riemann");  // the seed's acoustic p*
  CHECK(std::string(interaction_name<hvsph::RiemannKinematic>()) == "riemann-kc");
  CHECK(std::string(interaction_name<hvsph::Riemann2>()) == "riemann2");
  CHECK(std::string(interaction_name<hvsph::Riemann2Kinematic>()) == "riemann2-kc");
  CHECK(std::string(interaction_name<hvsph::RiemannNoCohesion>()) == "riemann-nc");
  CHECK(std::string(interaction_name<hvsph::RiemannKinematicNoCohesion>()) == "riemann-kc-nc");
  CHECK(std::string(interaction_name<hvsph::Riemann2NoCohesion>()) == "riemann2-nc");
  CHECK(std::string(interaction_name<hvsph::RiemannSum>()) == "riemann-sum");
  CHECK(std::string(interaction_name<hvsph::Riemann2Sum>()) == "riemann2-sum");
  CHECK(std::string(interaction_name<hvsph::Riemann2SwitchedSum>()) == "riemann2s-sum");
  CHECK(std::string(interaction_name<hvsph::RiemannConductingSum>()) == "riemann-hf-sum");
  CHECK(std::string(interaction_name<hvsph::Riemann2ConductingSum>()) == "riemann2-hf-sum");
  CHECK(std::string(interaction_name<hvsph::RiemannHllcSum>()) == "riemann-hllc-sum");
  CHECK(std::string(interaction_name<hvsph::RiemannExactSum>()) == "riemann-exact-sum");
  CHECK(std::string(interaction_name<hvsph::RiemannHybridNoCohesion>()) == "riemann-hybrid-nc");
  CHECK(std::string(interaction_name<hvsph::RiemannHybridCompression>()) == "riemann-hybrid-cd");
}

TEST_CASE("named: an unknown name names the parameter, the value and the valid names") {
  CHECK(message_of("riemann-acoustic", "--interaction") ==
        "--interaction: unknown interaction 'riemann-acoustic' (known: standard, riemann, "
        "riemann-kc, riemann2, riemann-sum, riemann-hybrid-nc, riemann-hybrid-cd)");
  // A name of the table that the subset does not compile is unknown to it.
  CHECK(message_of("riemann-nc", "interaction.scheme")
            .starts_with("interaction.scheme: unknown interaction 'riemann-nc' (known: "));
  CHECK_THROWS_AS(hvsph::require_scheme_named<hvsph::DebrisCloudInteractions>("riemann2-kc"),
                  std::invalid_argument);
  CHECK_NOTHROW(hvsph::require_scheme_named<hvsph::DebrisCloudInteractions>("riemann-nc"));
  CHECK(dispatched<hvsph::DebrisCloudInteractions>("riemann") == "riemann");
}

TEST_CASE("named: every program's subset is drawn from the one table") {
  CHECK(names_of(hvsph::shock_tube_schemes()) == names_of_list<hvsph::ShockTubeInteractions>());
  CHECK(names_of(hvsph::plate_impact_schemes()) == names_of_list<hvsph::PlateImpactInteractions>());
  CHECK(names_of(hvsph::shock_tube_schemes()) ==
        std::vector<std::string>{"standard", "riemann", "riemann-kc", "riemann2", "riemann2-kc",
                                 "riemann-sum", "riemann2-sum", "riemann2s-sum", "riemann-hf-sum",
                                 "riemann2-hf-sum", "riemann-hllc-sum", "riemann-exact-sum"});
  CHECK(names_of(hvsph::plate_impact_schemes()) ==
        std::vector<std::string>{"standard", "riemann", "riemann-kc", "riemann2", "riemann-sum",
                                 "riemann-hybrid-nc", "riemann-hybrid-cd"});
  CHECK(names_of_list<hvsph::DebrisCloudInteractions>() ==
        std::vector<std::string>{"standard", "riemann-nc", "riemann-kc-nc", "riemann2-nc",
                                 "riemann", "riemann-hybrid-nc"});
  for (const hvsph::ShockTubeScheme& s : hvsph::shock_tube_schemes()) {
    CHECK(std::string(s.description) ==
          hvsph::with_interaction_named(s.name, []<class I>(const hvsph::NamedInteraction<I>& e) {
            return std::string(e.description);
          }));
  }
}

TEST_CASE("named: a scene's table of runs over a list of the user's own") {
  using Mine = hvsph::InteractionList<hvsph::RiemannSum, hvsph::Standard<>>;
  CHECK(names_of(hvsph::shock_tube_schemes<Mine>()) ==
        std::vector<std::string>{"riemann-sum", "standard"});
  // the same compiled run as the default table's
  const bool same_run =
      hvsph::shock_tube_scheme<Mine>("standard").run == hvsph::shock_tube_scheme("standard").run;
  CHECK(same_run);
  std::string message;
  try {
    (void)hvsph::plate_impact_scheme<Mine>("riemann");  // in the default table, not in Mine
  } catch (const std::invalid_argument& e) {
    message = e.what();
  }
  CHECK(message.find("riemann-sum, standard") != std::string::npos);
}

}  // namespace HVSPH_UNITY_ID
