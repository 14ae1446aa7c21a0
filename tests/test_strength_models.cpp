// The strength models that depend on the state (docs/physics.md §8, eqs. S11-S15): the
// temperature of a Mie-Grüneisen solid, Steinberg-Guinan's pressure, temperature, hardening and
// melt, Johnson-Cook's hardening, rate guard and thermal softening, Johnson-Cook failure's strain
// to fracture, Grady-Kipp's flaws and crack growth, their library parameters and their refusals
// of bad parameters. Formulas only: the
// waves they make are in test_strength_waves.cpp.
#include <doctest/doctest.h>

#include "support.hpp"

#include <hvsph/eos/mie_gruneisen.hpp>
#include <hvsph/material/grady_kipp.hpp>
#include <hvsph/material/johnson_cook.hpp>
#include <hvsph/material/johnson_cook_failure.hpp>
#include <hvsph/material/library.hpp>
#include <hvsph/material/steinberg_guinan.hpp>
#include <hvsph/material/temperature.hpp>

#include <array>
#include <cmath>
#include <cstdint>
#include <string>

#include "unity_namespace.hpp"

namespace HVSPH_UNITY_ID {

namespace {
//! e on the isentrope through (ρ0, 0) at ρ, by RK4 on de/dρ = p/ρ² (an integration of its own,
//! in ρ, against the table's in η).
double isentrope_by_rk4(const hvsph::MieGruneisen& eos, double rho) {
  const int steps = 20000;
  const double d = (rho - eos.rho0) / steps;
  const auto f = [&eos](double r, double e) { return eos.state(r, e).pressure / (r * r); };
  double r = eos.rho0, e = 0.0;
  for (int k = 0; k < steps; ++k) {
    const double k1 = f(r, e), k2 = f(r + 0.5 * d, e + 0.5 * d * k1);
    const double k3 = f(r + 0.5 * d, e + 0.5 * d * k2), k4 = f(r + d, e + d * k3);
    e += d / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
    r += d;
  }
  return e;
}
}  // namespace

TEST_CASE("the temperature of a Mie-Gruneisen solid: T0 at rest, T_s on its isentrope (S11)") {
  const hvsph::Material& al = hvsph::find_material("al6061-t6");
  // Without the tensile cut-off: the isentrope in expansion is the EOS's linear branch.
  const hvsph::MieGruneisen eos(al.rho0, al.c0, al.s, al.gamma0);
  const double cv = al.steinberg_guinan.specific_heat;
  const hvsph::MieGruneisenTemperature temperature(eos, cv, 300.0);
  CHECK(temperature(al.rho0, 0.0) == doctest::Approx(300.0).epsilon(1e-12));
  for (const double eta : {-0.5, -0.1, 0.1, 0.3, 0.5}) {
    const double rho = al.rho0 / (1.0 - eta);
    const double e_s = isentrope_by_rk4(eos, rho);
    CAPTURE(eta);
    CHECK(temperature.isentrope_energy(eta) == doctest::Approx(e_s).epsilon(1e-5));
    CHECK(temperature(rho, e_s) ==
          doctest::Approx(300.0 * std::exp(al.gamma0 * eta)).epsilon(1e-4));
    // Heat c_v ΔT more is ΔT hotter; on the Hugoniot, above the isentrope: a shock heats.
    CHECK(temperature(rho, e_s + 100.0 * cv) - temperature(rho, e_s) ==
          doctest::Approx(100.0).epsilon(1e-9));
    if (eta > 0.0) CHECK(temperature(rho, eos.hugoniot_energy(rho)) > temperature(rho, e_s));
  }
}

TEST_CASE("the Hugoniot melts where S11 and S13 put it, and counting all of e as heat would not") {
  // The figures of docs/physics.md §8, S11: 6061-T6 and copper on their Hugoniots at η = 0.35 are
  // solid, at η = 0.40 molten; at 6061-T6's η = 0.3 (66 GPa) T of S11 is below the melt and
  // T0 + e/c_v above it.
  for (const char* name : {"al6061-t6", "copper"}) {
    const hvsph::Material& m = hvsph::find_material(name);
    const hvsph::MieGruneisen eos = m.eos();
    const hvsph::SteinbergGuinan sg = m.steinberg_guinan_strength();
    const auto at = [&](double eta) {
      const double rho = m.rho0 / (1.0 - eta), e = eos.hugoniot_energy(rho);
      return std::array<double, 4>{eos.state(rho, e).pressure, sg.temperature()(rho, e),
                                   sg.melt_temperature(rho, m.rho0),
                                   300.0 + e / m.steinberg_guinan.specific_heat};
    };
    for (const double eta : {0.30, 0.35, 0.40}) {
      const auto [p, t, melt, all_heat] = at(eta);
      MESSAGE(std::string(name), " on its Hugoniot at eta ", eta, ": p ", p, " GPa, T ", t,
              " K (all of e as heat ", all_heat, " K), melt ", melt, " K");
    }
    CHECK(at(0.35)[1] < at(0.35)[2]);
    CHECK(at(0.40)[1] > at(0.40)[2]);
  }
  const hvsph::Material& al = hvsph::find_material("al6061-t6");
  const auto al_eos = al.eos();
  const double rho = al.rho0 / 0.7, e = al_eos.hugoniot_energy(rho);
  const hvsph::SteinbergGuinan sg = al.steinberg_guinan_strength();
  CHECK(sg.temperature()(rho, e) < sg.melt_temperature(rho, al.rho0));
  CHECK(300.0 + e / al.steinberg_guinan.specific_heat > sg.melt_temperature(rho, al.rho0));
}

TEST_CASE("Steinberg-Guinan: G0 and Y0 at rest, stiffer under pressure, softer hot, 0 at melt") {
  const hvsph::Material& al = hvsph::find_material("al6061-t6");
  const hvsph::MieGruneisen eos = al.eos();
  const hvsph::SteinbergGuinan sg = al.steinberg_guinan_strength();
  const hvsph::SteinbergGuinanParameters& q = sg.parameters();
  CHECK(sg.shear_modulus_at(eos, {al.rho0, 0.0}) == doctest::Approx(q.shear_modulus));
  CHECK(sg.melt_temperature(al.rho0, al.rho0) == doctest::Approx(q.melt_temperature));
  // The melt rises with compression (eq. S13, a = 1.5, γ0 = 1.97).
  CHECK(sg.melt_temperature(1.2 * al.rho0, al.rho0) > q.melt_temperature);

  // On the isentrope at η = 0.05: G/G0 = 1 + A p/χ^{1/3} - B (T_s - 300) (eq. S12).
  const double rho = al.rho0 / 0.95;
  const double e_s = sg.temperature().isentrope_energy(0.05);
  const double p = eos.state(rho, e_s).pressure;
  const double t_s = 300.0 * std::exp(al.gamma0 * 0.05);
  CHECK(sg.shear_modulus_at(eos, {rho, e_s}) / q.shear_modulus ==
        doctest::Approx(1.0 + q.pressure_coefficient * p / std::cbrt(rho / al.rho0) -
                        q.temperature_coefficient * (t_s - 300.0))
            .epsilon(1e-9));
  CHECK(sg.shear_modulus_at(eos, {rho, e_s}) > q.shear_modulus);

  // Heated at ρ0 to T_m0 - 1 K: softer but solid; at T_m0 + 1 K molten: no G, no yield.
  const double e_below = (q.melt_temperature - 1.0 - 300.0) * q.specific_heat;
  const double e_above = (q.melt_temperature + 1.0 - 300.0) * q.specific_heat;
  CHECK(sg.shear_modulus_at(eos, {al.rho0, e_below}) > 0.0);
  CHECK(sg.shear_modulus_at(eos, {al.rho0, e_below}) < q.shear_modulus);
  CHECK(sg.shear_modulus_at(eos, {al.rho0, e_above}) == 0.0);
  const hvsph::PackedTensor s{0.5, 0.1, 0.0, -0.2, 0.0, -0.3};
  const hvsph::PlasticReturn molten = sg.plastic_correction(eos, s, {al.rho0, e_above});
  for (const double component : molten.stress) CHECK(component == 0.0);
  CHECK(molten.plastic_strain == 0.0);

  // Work hardening Y0 (1 + β ε_p)^n, capped at Y_max: √(3 J2) of the returned deviator.
  const auto yield_at = [&](double plastic_strain) {
    const hvsph::PackedTensor big{5.0, 0.0, 0.0, -2.5, 0.0, -2.5};
    const hvsph::PlasticReturn r = sg.plastic_correction(eos, big, {al.rho0, 0.0, plastic_strain});
    return std::sqrt(3.0 * hvsph::second_invariant(r.stress));
  };
  CHECK(yield_at(0.0) == doctest::Approx(q.yield_stress).epsilon(1e-12));
  CHECK(yield_at(0.1) ==
        doctest::Approx(q.yield_stress * std::pow(1.0 + q.hardening * 0.1, q.hardening_exponent))
            .epsilon(1e-12));
  CHECK(yield_at(100.0) == doctest::Approx(q.max_yield_stress).epsilon(1e-12));
}

TEST_CASE("Johnson-Cook: A at rest, rate hardening above the reference rate only, 0 at melt") {
  const hvsph::Material& cu = hvsph::find_material("copper");
  const hvsph::JohnsonCook jc = cu.johnson_cook_strength();
  const hvsph::JohnsonCookParameters& q = jc.parameters();
  CHECK(jc.yield_stress(cu.rho0, 0.0, 0.0, 0.0) == doctest::Approx(q.static_yield_stress));
  // The rate term is held at 1 below ε̇0: no softening, no log of 0.
  CHECK(jc.yield_stress(cu.rho0, 0.0, 0.0, 0.01 * q.reference_rate) ==
        doctest::Approx(q.static_yield_stress));
  CHECK(jc.yield_stress(cu.rho0, 0.0, 0.2, 1e4 * q.reference_rate) ==
        doctest::Approx(
            (q.static_yield_stress + q.hardening_modulus * std::pow(0.2, q.hardening_exponent)) *
            (1.0 + q.rate_coefficient * std::log(1e4)))
            .epsilon(1e-12));
  // Half-way to melt in T*: (1 - 0.5^m); at melt nothing.
  const double cv = q.specific_heat;
  const double half = 0.5 * (q.melt_temperature - q.room_temperature) * cv;
  CHECK(jc.yield_stress(cu.rho0, half, 0.0, 0.0) ==
        doctest::Approx(q.static_yield_stress * (1.0 - std::pow(0.5, q.softening_exponent)))
            .epsilon(1e-6));
  CHECK(jc.yield_stress(cu.rho0, 2.0 * half + cv, 0.0, 0.0) == 0.0);
}

TEST_CASE("Johnson-Cook failure: the strain to fracture falls with triaxiality (S15)") {
  const hvsph::Material& cu = hvsph::find_material("copper");
  const hvsph::MieGruneisen eos = cu.eos();
  const hvsph::JohnsonCookFailure failure = cu.johnson_cook_failure_model();
  const hvsph::JohnsonCookFailureParameters& d = failure.parameters();
  const hvsph::MaterialPoint rest{cu.rho0, 0.0};
  // pure shear (σ* = 0) and uniaxial tension (σ* = 1/3, p = -σ_eq/3), room temperature, slow
  CHECK(failure.fracture_strain(rest, 0.0, 0.3) == doctest::Approx(d.d1 + d.d2));
  CHECK(failure.fracture_strain(rest, -0.1, 0.3) ==
        doctest::Approx(d.d1 + d.d2 * std::exp(d.d3 / 3.0)));
  CHECK(failure.fracture_strain(rest, -0.3, 0.3) < failure.fracture_strain(rest, 0.3, 0.3));
  // the rate factor above ε̇0 = 1 /s only, and heat makes copper more ductile (D5 > 0)
  const hvsph::MaterialPoint fast{cu.rho0, 0.0, 0.0, 1e4 * cu.johnson_cook.reference_rate};
  CHECK(failure.fracture_strain(fast, 0.0, 0.3) ==
        doctest::Approx((d.d1 + d.d2) * (1.0 + d.d4 * std::log(1e4))));
  const double half = 0.5 * (cu.johnson_cook.melt_temperature - cu.johnson_cook.room_temperature) *
                      cu.johnson_cook.specific_heat;
  CHECK(failure.fracture_strain({cu.rho0, half}, 0.0, 0.3) ==
        doctest::Approx((d.d1 + d.d2) * (1.0 + 0.5 * d.d5)).epsilon(1e-6));
  // damage grows by Δε_p/ε_f, and only with plastic flow
  CHECK(
      failure.damage_increment(eos, rest, 0.3, 0.01) ==
      doctest::Approx(0.01 / failure.fracture_strain(rest, eos.state(cu.rho0, 0.0).pressure, 0.3)));
  CHECK(failure.damage_increment(eos, rest, 0.3, 0.0) == 0.0);
}

TEST_CASE("Grady-Kipp: flaws drawn by particle id, with the Weibull statistics (S16)") {
  // The counter-based draw: in (0, 1), the same for the same key, uniform over many keys.
  CHECK(hvsph::counter_uniform(7, 42, 3) == hvsph::counter_uniform(7, 42, 3));
  CHECK(hvsph::counter_uniform(7, 42, 3) != hvsph::counter_uniform(8, 42, 3));
  CHECK(hvsph::counter_uniform(7, 42, 3) != hvsph::counter_uniform(7, 43, 3));
  double mean = 0.0, smallest = 1.0, largest = 0.0;
  const int draws = 100000;
  for (int k = 0; k < draws; ++k) {
    const double u = hvsph::counter_uniform(1, static_cast<std::uint64_t>(k), 0);
    mean += u / draws;
    smallest = std::min(smallest, u);
    largest = std::max(largest, u);
  }
  CHECK(mean == doctest::Approx(0.5).epsilon(0.01));  // σ of the mean: 0.0009
  CHECK(smallest > 0.0);
  CHECK(largest < 1.0);

  // Weibull: particles of volume V hold on average k V ε^m flaws below ε.
  const hvsph::Material& al = hvsph::find_material("al6061-t6");
  const double mass = al.rho0 * 1e-3, volume = 1e-3, m = 6.0, strain = 2e-3;
  const double k = 2.0 / (volume * std::pow(strain, m));  // two flaws below ε on average
  const hvsph::GradyKipp gk(al.eos(), al.shear_modulus(), {k, m, 16, 5});
  const int particles = 20000;
  double flaws = 0.0;
  int unsorted = 0;
  for (int id = 0; id < particles; ++id) {
    const auto i = static_cast<std::uint32_t>(id);
    flaws += gk.active_flaws(i, mass, strain);
    unsorted += gk.flaw_strain(i, mass, 0) >= gk.flaw_strain(i, mass, 1);  // weakest first
  }
  CHECK(unsorted == 0);
  CHECK(flaws / particles == doctest::Approx(2.0).epsilon(0.03));  // σ: 0.5 %
  CHECK(gk.active_flaws(3, mass, gk.flaw_strain(3, mass, 4)) == 5);

  // The local strain σ_1/E of uniaxial tension σ: S = σ diag(2/3, -1/3, -1/3), p = -σ/3.
  const double sigma = 0.2;
  const hvsph::PackedTensor tension{2.0 / 3.0 * sigma, 0.0, 0.0, -sigma / 3.0, 0.0, -sigma / 3.0};
  CHECK(gk.local_strain(-sigma / 3.0, tension) ==
        doctest::Approx(sigma / gk.young_modulus()).epsilon(1e-12));
  CHECK(gk.local_strain(1.0, {}) == 0.0);  // compression: no flaw is active
  // Crack growth: c_g/R_s with an active flaw, below the cap n_a/n_f only.
  CHECK(gk.damage_rate(0.0, 0, 6.4, 0.012) == 0.0);
  CHECK(gk.damage_rate(0.0, 1, 6.4, 0.012) == doctest::Approx(0.4 * 6.4 / 0.012));
  CHECK(gk.damage_rate(std::cbrt(1.0 / 16.0), 1, 6.4, 0.012) == 0.0);
  CHECK(gk.damage_rate(std::cbrt(1.0 / 16.0), 2, 6.4, 0.012) > 0.0);
}

TEST_CASE("the strength models refuse bad parameters, naming them, before any work") {
  const hvsph::Material& al = hvsph::find_material("al6061-t6");
  hvsph::SteinbergGuinanParameters sg = al.steinberg_guinan;
  sg.max_yield_stress = 0.1;
  CHECK(what_of([&] { hvsph::SteinbergGuinan(al.eos(), sg); }) ==
        "SteinbergGuinan: max_yield_stress must be >= yield_stress, got 0.1");
  sg = al.steinberg_guinan;
  sg.hardening = -1.0;
  CHECK(what_of([&] { hvsph::SteinbergGuinan(al.eos(), sg); }) ==
        "SteinbergGuinan: hardening must be >= 0, got -1");
  sg = al.steinberg_guinan;
  sg.specific_heat = 0.0;
  CHECK(what_of([&] { hvsph::SteinbergGuinan(al.eos(), sg); }) ==
        "MieGruneisenTemperature: specific_heat must be > 0, got 0");
  hvsph::JohnsonCookParameters jc = al.johnson_cook;
  jc.melt_temperature = 200.0;
  CHECK(what_of([&] { hvsph::JohnsonCook(al.eos(), al.shear_modulus(), jc); }) ==
        "JohnsonCook: melt_temperature must be > room_temperature, got 200");
  CHECK(contains(what_of([] { hvsph::find_material("steel").johnson_cook_strength(); }),
                 "steel: johnson_cook"));
  CHECK(contains(what_of([] { hvsph::find_material("al6061-t6").johnson_cook_failure_model(); }),
                 "al6061-t6: johnson_cook_failure"));
  const hvsph::Material& cu = hvsph::find_material("copper");
  hvsph::JohnsonCookFailureParameters d = cu.johnson_cook_failure;
  d.d3 = std::nan("");
  CHECK(what_of([&] { hvsph::JohnsonCookFailure(cu.eos(), d, 294.0, 1356.0, 1e-6, 3.83e-4); }) ==
        "JohnsonCookFailure: d3 must be finite, got nan");
  CHECK(what_of([&] {
          hvsph::GradyKipp(cu.eos(), cu.shear_modulus(), {0.0, 6.0});
        }) == "GradyKipp: weibull_coefficient must be > 0, got 0");
  CHECK(what_of([&] {
          hvsph::GradyKipp(cu.eos(), cu.shear_modulus(), {1e20, 6.0, 0});
        }) == "GradyKipp: flaws_per_particle must be in [1, 1000], got 0");
}

TEST_CASE("every library solid has Steinberg-Guinan parameters that build, with their source") {
  for (const hvsph::Material& m : hvsph::material_library()) {
    CAPTURE(std::string(m.name));
    const hvsph::SteinbergGuinan sg = m.steinberg_guinan_strength();
    CHECK(std::string(m.specific_heat_source).size() > 0);
    if (m.johnson_cook.static_yield_stress > 0.0) {
      CHECK(std::string(m.johnson_cook_source).size() > 0);
      CHECK(m.johnson_cook_strength().yield_stress(m.rho0, 0.0, 0.0, 0.0) ==
            m.johnson_cook.static_yield_stress);
    }
  }
}

}  // namespace HVSPH_UNITY_ID
