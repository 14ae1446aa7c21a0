#pragma once
// The scene file of hvsph-run (docs/scene-files.md): a JSON document read with nlohmann-json
// into a plain Scene (scene.hpp), checked key by key. Every problem found becomes one message
// that names its place in the file ("materials[1].c0: must be > 0, got -5"); all of them are
// collected and reported together, and no run starts while there is one. nlohmann-json stays
// in the runner: the library (include/hvsph) does not depend on it.
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <limits>
#include <optional>
#include <string>
#include <system_error>
#include <utility>
#include <vector>

#include <hvsph/detail/checks.hpp>
#include <hvsph/detail/named.hpp>
#include <hvsph/interaction/named.hpp>
#include <hvsph/material/library.hpp>
#include <hvsph/scene/debris_cloud.hpp>

#include "scene.hpp"

namespace runner {

using Json = nlohmann::json;

namespace detail {

//! A JSON value as a message shows it (a string without its quotes).
inline std::string shown(const Json& v) { return v.is_string() ? v.get<std::string>() : v.dump(); }

inline std::string number_text(double v) { return hvsph::detail::to_text(v); }

//! nlohmann's text of a JSON error, without its "[json.exception.parse_error.101] " prefix.
inline std::string json_error_text(const std::exception& e) {
  const std::string what = e.what();
  const std::size_t close = what.find("] ");
  if (what.rfind("[json.exception.", 0) != 0 || close == std::string::npos) return what;
  return what.substr(close + 2);
}

//! 1-based line and column of byte offset `byte` of `text`.
inline std::pair<std::size_t, std::size_t> line_column(const std::string& text, std::size_t byte) {
  std::size_t line = 1, column = 1;
  for (std::size_t k = 0; k < std::min(byte, text.size()); ++k) {
    if (text[k] == '\n') {
      ++line;
      column = 1;
    } else {
      ++column;
    }
  }
  return {line, column};
}

//! Levenshtein's edit distance between a and b (insertions, deletions, substitutions).
inline std::size_t edit_distance(const std::string& a, const std::string& b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diagonal = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t up = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diagonal = up;
    }
  }
  return row[b.size()];
}

//! " (did you mean 'x'?)" for the one of `known` nearest to `word`, where it is near enough to
//! be a slip (at most a third of the word's letters, and at least one, differ; a word of fewer
//! than four letters is taken as meant); else "".
inline std::string did_you_mean(const std::string& word, const std::vector<std::string>& known) {
  if (word.size() < 4) return "";
  std::size_t best = std::numeric_limits<std::size_t>::max();
  const std::string* nearest = nullptr;
  for (const std::string& k : known) {
    const std::size_t d = edit_distance(word, k);
    if (d < best) {
      best = d;
      nearest = &k;
    }
  }
  if (nearest == nullptr || best > std::max<std::size_t>(1, word.size() / 3)) return "";
  return " (did you mean '" + *nearest + "'?)";
}

//! Reads a scene's values, collecting one Issue per problem.
class Reader {
 public:
  std::vector<Issue> issues;

  void fail(const std::string& where, const std::string& what) { issues.push_back({where, what}); }

  //! Reports every key of `object` (at `where`) that is not in `allowed`.
  void only_keys(const Json& object, const std::string& where,
                 const std::vector<std::string>& allowed) {
    for (const auto& item : object.items()) {
      if (std::find(allowed.begin(), allowed.end(), item.key()) == allowed.end()) {
        fail(path(where, item.key()), "unknown key" + did_you_mean(item.key(), allowed) +
                                          " (expected one of: " + join(allowed) + ")");
      }
    }
  }

  static std::string path(const std::string& where, const std::string& key) {
    return where.empty() ? key : where + "." + key;
  }
  static std::string index(const std::string& where, std::size_t k) {
    return where + "[" + std::to_string(k) + "]";
  }

  //! object[key] as an object, or nullptr (with an issue when present but not an object, or
  //! absent and `required`).
  const Json* object(const Json& o, const std::string& where, const std::string& key,
                     bool required) {
    const Json* v = find(o, where, key, required);
    if (v != nullptr && !v->is_object()) {
      fail(path(where, key), "must be an object, got " + v->dump());
      return nullptr;
    }
    return v;
  }

  //! object[key] as a number obeying `ok` (rule text `rule`); `fallback` when absent and not
  //! required.
  template <class Ok>
  double number(const Json& o, const std::string& where, const std::string& key, bool required,
                double fallback, const std::string& rule, Ok&& ok) {
    const Json* v = find(o, where, key, required);
    if (v == nullptr) return fallback;
    if (!v->is_number()) {
      fail(path(where, key), "must be a number, got " + v->dump());
      return fallback;
    }
    const double x = v->get<double>();
    if (!std::isfinite(x) || !ok(x)) {
      fail(path(where, key), "must be " + rule + ", got " + number_text(x));
      return fallback;
    }
    return x;
  }
  double positive(const Json& o, const std::string& where, const std::string& key, bool required,
                  double fallback = 0.0) {
    return number(o, where, key, required, fallback, "> 0", [](double x) { return x > 0.0; });
  }
  double finite(const Json& o, const std::string& where, const std::string& key, bool required,
                double fallback = 0.0) {
    return number(o, where, key, required, fallback, "finite", [](double) { return true; });
  }
  double non_negative(const Json& o, const std::string& where, const std::string& key,
                      bool required, double fallback = 0.0) {
    return number(o, where, key, required, fallback, ">= 0", [](double x) { return x >= 0.0; });
  }
  int integer(const Json& o, const std::string& where, const std::string& key, bool required,
              int fallback, int min) {
    const Json* v = find(o, where, key, required);
    if (v == nullptr) return fallback;
    if (!v->is_number_integer()) {
      fail(path(where, key), "must be an integer, got " + v->dump());
      return fallback;
    }
    const auto x = v->get<std::int64_t>();
    if (x < min || x > 1'000'000'000) {
      fail(path(where, key), "must be >= " + std::to_string(min) + ", got " + std::to_string(x));
      return fallback;
    }
    return static_cast<int>(x);
  }
  bool boolean(const Json& o, const std::string& where, const std::string& key, bool fallback) {
    const Json* v = find(o, where, key, false);
    if (v == nullptr) return fallback;
    if (!v->is_boolean()) {
      fail(path(where, key), "must be true or false, got " + v->dump());
      return fallback;
    }
    return v->get<bool>();
  }
  //! object[key] as one of `choices`.
  std::string choice(const Json& o, const std::string& where, const std::string& key, bool required,
                     const std::string& fallback, const std::vector<std::string>& choices) {
    const Json* v = find(o, where, key, required);
    if (v == nullptr) return fallback;
    if (!v->is_string() ||
        std::find(choices.begin(), choices.end(), v->get<std::string>()) == choices.end()) {
      fail(path(where, key),
           "must be one of " + join(choices) + ", got " + shown(*v) +
               (v->is_string() ? did_you_mean(v->get<std::string>(), choices) : ""));
      return fallback;
    }
    return v->get<std::string>();
  }
  //! A sorted list of times in (0, end] at object[key]: either an array of numbers or
  //! {"count": N} (N evenly spaced times, the last at `end`).
  std::vector<double> times(const Json& o, const std::string& where, const std::string& key,
                            double end, std::optional<int>& count) {
    const Json* v = find(o, where, key, false);
    std::vector<double> out;
    if (v == nullptr || !(end > 0.0)) return out;  // a bad end_time is an issue of its own
    const std::string at = path(where, key);
    if (v->is_object()) {
      only_keys(*v, at, {"count"});
      const int n = integer(*v, at, "count", true, 0, 1);
      if (n > 0) count = n;
      return evenly_spaced(end, n);
    }
    if (!v->is_array()) {
      fail(at, "must be an array of times or {\"count\": N}, got " + v->dump());
      return out;
    }
    for (std::size_t k = 0; k < v->size(); ++k) {
      const Json& t = (*v)[k];
      if (!t.is_number() || !(t.get<double>() > 0.0) || !(t.get<double>() <= end)) {
        fail(index(at, k),
             "must be a time in (0, end_time " + number_text(end) + "], got " + t.dump());
        continue;
      }
      out.push_back(t.get<double>());
    }
    std::sort(out.begin(), out.end());
    out.erase(std::unique(out.begin(), out.end()), out.end());
    return out;
  }

 private:
  const Json* find(const Json& o, const std::string& where, const std::string& key, bool required) {
    const auto it = o.find(key);
    if (it == o.end()) {
      if (required) fail(path(where, key), "required key is missing");
      return nullptr;
    }
    return &*it;
  }
};

//! The library entry `name` as a MaterialSpec (a solid or a gas), or nullopt.
inline std::optional<MaterialSpec> library_material(const std::string& name) {
  for (const hvsph::Material& m : hvsph::material_library()) {
    if (name == m.name) {
      MaterialSpec out;
      out.name = m.name;
      out.eos = "mie-gruneisen";
      out.rho0 = m.rho0;
      out.c0 = m.c0;
      out.s = m.s;
      out.gamma0 = m.gamma0;
      out.p_min = m.p_min;
      out.shear_modulus = m.shear_modulus();  // what "strength": "von-mises" takes by default
      out.yield_stress = m.yield_stress();
      out.library = m.name;
      return out;
    }
  }
  for (const hvsph::Gas& g : hvsph::gas_library()) {
    if (name == g.name) {
      MaterialSpec out;
      out.name = g.name;
      out.eos = "ideal-gas";
      out.gamma = g.gamma;
      return out;
    }
  }
  return std::nullopt;
}

//! The strength keys of a solid's object (docs/scene-files.md): "strength" ("none", "von-mises"
//! or "steinberg-guinan"), and with von-mises "yield_stress" (> 0) and "shear_modulus" (> 0) or
//! "poisson_ratio" (in (-1, 0.5): G = 3K(1 - 2ν)/(2(1 + ν)), K = ρ0 c0²), each required unless
//! the library material has it. steinberg-guinan takes a library material's parameters
//! (Steinberg 1996) and no key of its own.
inline void read_strength(Reader& r, const Json& m, const std::string& at, MaterialSpec& spec) {
  spec.strength =
      r.choice(m, at, "strength", false, "none", {"none", "von-mises", "steinberg-guinan"});
  if (spec.strength != "von-mises") {
    for (const char* key : {"shear_modulus", "poisson_ratio", "yield_stress"}) {
      if (m.contains(key)) {
        r.fail(Reader::path(at, key),
               spec.strength == "none"
                   ? "needs \"strength\": \"von-mises\""
                   : "is von-mises's: steinberg-guinan takes the library's parameters");
      }
    }
    if (spec.strength == "steinberg-guinan" && spec.library.empty()) {
      r.fail(Reader::path(at, "strength"),
             "steinberg-guinan needs a library material (its parameters are Steinberg 1996's), "
             "got the scene's own '" +
                 spec.name + "'");
    }
    return;
  }
  const bool library = spec.shear_modulus > 0.0;
  if (m.contains("shear_modulus") && m.contains("poisson_ratio")) {
    r.fail(Reader::path(at, "poisson_ratio"), "give shear_modulus or poisson_ratio, not both");
  } else if (m.contains("poisson_ratio")) {
    const double nu = r.number(m, at, "poisson_ratio", true, 0.0, "in (-1, 0.5)",
                               [](double x) { return x > -1.0 && x < 0.5; });
    const double k = spec.rho0 * spec.c0 * spec.c0;
    if (nu > -1.0 && nu < 0.5) spec.shear_modulus = 3.0 * k * (1.0 - 2.0 * nu) / (2.0 * (1.0 + nu));
  } else {
    spec.shear_modulus = r.positive(m, at, "shear_modulus", !library, spec.shear_modulus);
  }
  spec.yield_stress = r.positive(m, at, "yield_stress", !library, spec.yield_stress);
}

inline std::string library_names() {
  return hvsph::detail::joined_names(hvsph::material_library()) + ", " +
         hvsph::detail::joined_names(hvsph::gas_library());
}

}  // namespace detail

//! The scene in `text` (the contents of `file`); throws SceneError with every problem found.
Scene parse_scene(const std::string& text, const std::filesystem::path& file = {});

//! The scene in `file`; throws SceneError (a file that cannot be read is one issue too).
inline Scene read_scene(const std::filesystem::path& file) {
  std::error_code error;
  if (std::filesystem::is_directory(file, error)) {
    throw SceneError(std::vector<Issue>{{file.string(), "is a directory, not a scene file"}});
  }
  std::ifstream in(file, std::ios::binary);
  if (!in) throw SceneError(std::vector<Issue>{{file.string(), "cannot open the scene file"}});
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  return parse_scene(text, file);
}

inline Scene parse_scene(const std::string& text, const std::filesystem::path& file) {
  Json doc;
  try {
    doc = Json::parse(text);
  } catch (const Json::parse_error& e) {
    const auto [line, column] = detail::line_column(text, e.byte == 0 ? 0 : e.byte - 1);
    throw SceneError(std::vector<Issue>{
        {file.string() + ":" + std::to_string(line) + ":" + std::to_string(column),
         "JSON syntax error: " + detail::json_error_text(e)}});
  }
  detail::Reader r;
  Scene s;
  s.file = file;
  if (!doc.is_object())
    throw SceneError(std::vector<Issue>{{"", "the scene must be a JSON object"}});
  r.only_keys(doc, "",
              {"description", "dimension", "kernel", "interaction", "solver", "materials", "bodies",
               "setup", "impact", "boundaries", "end_time", "output", "checkpoints"});
  for (const char* key : {"dimension", "materials", "bodies", "setup", "impact"}) {
    const auto it = doc.find(key);
    s.identity.emplace_back(key, it == doc.end() ? std::string() : it->dump());
  }
  if (const auto d = doc.find("description"); d != doc.end() && !d->is_string()) {
    r.fail("description", "must be a string, got " + d->dump());
  }
  s.dimension = r.choice(doc, "", "dimension", true, "", {"1d", "2d", "rz", "3d"});
  s.kernel = r.choice(doc, "", "kernel", false, "cubic-bspline", {"cubic-bspline"});
  s.end_time = r.positive(doc, "", "end_time", true, 0.0);
  r.choice(doc, "", "boundaries", false, "free", {"free"});

  if (const Json* i = r.object(doc, "", "interaction", true)) {
    r.only_keys(*i, "interaction", {"scheme", "viscosity", "heat_flux", "contact_pressure"});
    InteractionSpec& in = s.interaction;
    // Every name of the library's table (hvsph/interaction/named.hpp); a name with a variant in
    // it is its base scheme with the variant's key set, which must then be left out.
    std::vector<std::string> names;
    for (const hvsph::SchemeName& n : hvsph::scheme_names()) names.emplace_back(n.name);
    const std::string name = r.choice(*i, "interaction", "scheme", true, "riemann", names);
    in.scheme = name;
    const char* implied = nullptr;  // the key the name sets
    if (name == "standard-no-heat-flux") {
      in.scheme = "standard";
      in.heat_flux = false;
      implied = "heat_flux";
    } else if (name.ends_with("-nc")) {
      in.scheme = name.substr(0, name.size() - 3);
      in.contact_pressure = "bounded";
      implied = "contact_pressure";
    }
    if (implied != nullptr && i->contains(implied)) {
      r.fail(
          std::string("interaction.") + implied,
          "the scheme " + name + " sets it (leave it out, or name the scheme " + in.scheme + ")");
    }
    const bool standard = in.scheme == "standard";
    for (const char* key : {"viscosity", "heat_flux"}) {
      if (!standard && i->contains(key)) {
        r.fail(std::string("interaction.") + key,
               "only the standard scheme has it (scheme is " + name + ")");
      }
    }
    if (standard && i->contains("contact_pressure")) {
      r.fail("interaction.contact_pressure",
             "only the riemann schemes have it (scheme is standard)");
    }
    if (const Json* v = r.object(*i, "interaction", "viscosity", false); v && standard) {
      r.only_keys(*v, "interaction.viscosity", {"alpha", "beta"});
      in.alpha = r.non_negative(*v, "interaction.viscosity", "alpha", false, 1.0);
      in.beta = r.non_negative(*v, "interaction.viscosity", "beta", false, 2.0);
    }
    if (const auto h = i->find("heat_flux"); h != i->end() && standard && implied == nullptr) {
      if (h->is_boolean()) {
        in.heat_flux = h->get<bool>();
      } else if (h->is_object()) {
        r.only_keys(*h, "interaction.heat_flux", {"alpha"});
        in.heat_flux_alpha = r.non_negative(*h, "interaction.heat_flux", "alpha", false, 1.0);
      } else {
        r.fail("interaction.heat_flux", "must be true, false or {\"alpha\": A}, got " + h->dump());
      }
    }
    if (!standard && implied == nullptr && i->contains("contact_pressure")) {
      in.contact_pressure =
          r.choice(*i, "interaction", "contact_pressure", true, "", {"acoustic", "bounded"});
    }
  }

  if (const Json* o = r.object(doc, "", "solver", false)) {
    r.only_keys(
        *o, "solver",
        {"courant", "acceleration", "eta", "min_dt_fraction", "reorder_every", "integrator"});
    s.courant = r.positive(*o, "solver", "courant", false, s.courant);
    s.acceleration = r.positive(*o, "solver", "acceleration", false, s.acceleration);
    s.eta = r.positive(*o, "solver", "eta", false, s.eta);
    s.min_dt_fraction = r.number(*o, "solver", "min_dt_fraction", false, s.min_dt_fraction,
                                 "> 0 and < 1", [](double x) { return x > 0.0 && x < 1.0; });
    s.reorder_every = r.integer(*o, "solver", "reorder_every", false, s.reorder_every, 1);
    s.integrator = hvsph::integrator_named(r.choice(*o, "solver", "integrator", false,
                                                    hvsph::to_string(s.integrator),
                                                    {"ssp_rk2", "leapfrog", "ssp_rk3"}));
  }

  // Materials: by library name, or explicit EOS parameters.
  std::vector<std::string> material_names;
  const auto materials = doc.find("materials");
  if (materials == doc.end() || !materials->is_array() || materials->empty()) {
    r.fail("materials", materials == doc.end()
                            ? "required key is missing"
                            : "must be a non-empty array, got " + materials->dump());
  } else {
    for (std::size_t k = 0; k < materials->size(); ++k) {
      const std::string at = detail::Reader::index("materials", k);
      const Json& m = (*materials)[k];
      MaterialSpec spec;
      if (m.is_string()) {
        const auto found = detail::library_material(m.get<std::string>());
        if (!found) {
          r.fail(at, "unknown library material '" + m.get<std::string>() +
                         "' (known: " + detail::library_names() + ")");
          spec.name = m.get<std::string>();  // so that references to it raise no second issue
        } else {
          spec = *found;
        }
      } else if (m.is_object() && !m.contains("eos") && m.contains("name") &&
                 m["name"].is_string() && detail::library_material(m["name"].get<std::string>())) {
        // a library material with its strength: {"name": "al6061-t6", "strength": "von-mises"}
        spec = *detail::library_material(m["name"].get<std::string>());
        if (spec.eos == "ideal-gas") {
          r.only_keys(m, at, {"name", "strength"});
          if (m.contains("strength")) {
            r.fail(detail::Reader::path(at, "strength"),
                   "an ideal gas has no strength ('" + spec.name + "' is one)");
          }
        } else {
          r.only_keys(m, at,
                      {"name", "strength", "shear_modulus", "poisson_ratio", "yield_stress"});
          detail::read_strength(r, m, at, spec);
        }
      } else if (m.is_object()) {
        spec.eos = r.choice(m, at, "eos", true, "", {"mie-gruneisen", "ideal-gas"});
        if (const auto n = m.find("name"); n != m.end() && n->is_string()) {
          spec.name = n->get<std::string>();
        } else {
          r.fail(detail::Reader::path(at, "name"),
                 n == m.end() ? "required key is missing" : "must be a string, got " + n->dump());
        }
        if (spec.eos == "mie-gruneisen") {
          r.only_keys(m, at,
                      {"name", "eos", "rho0", "c0", "s", "gamma0", "p_min", "fragments", "strength",
                       "shear_modulus", "poisson_ratio", "yield_stress"});
          spec.rho0 = r.positive(m, at, "rho0", true);
          spec.c0 = r.positive(m, at, "c0", true);
          spec.s = r.positive(m, at, "s", true);
          spec.gamma0 = r.positive(m, at, "gamma0", true);
          spec.p_min = r.number(m, at, "p_min", false, -std::numeric_limits<double>::infinity(),
                                "<= 0", [](double x) { return x <= 0.0; });
          spec.fragments = r.boolean(m, at, "fragments", true);
          detail::read_strength(r, m, at, spec);
        } else if (spec.eos == "ideal-gas") {
          if (m.contains("strength")) {
            r.fail(detail::Reader::path(at, "strength"), "an ideal gas has no strength");
          }
          r.only_keys(m, at, {"name", "eos", "gamma", "strength"});
          spec.gamma = r.number(m, at, "gamma", true, 1.4, "> 1", [](double x) { return x > 1.0; });
        }
      } else {
        r.fail(at, "must be a library name or an object, got " + m.dump());
      }
      if (!spec.name.empty() && std::find(material_names.begin(), material_names.end(),
                                          spec.name) != material_names.end()) {
        r.fail(at, "material '" + spec.name + "' is listed twice");
      }
      material_names.push_back(spec.name);
      if (!s.materials.empty() && !spec.eos.empty() && spec.eos == s.materials.front().eos &&
          spec.strength != s.materials.front().strength) {
        r.fail(detail::Reader::path(at, "strength"),
               "every material of a scene must have the strength model of materials[0] (" +
                   s.materials.front().strength + "), got " + spec.strength);
      }
      if (!s.materials.empty() && !spec.eos.empty() && !s.materials.front().eos.empty() &&
          spec.eos != s.materials.front().eos) {
        r.fail(detail::Reader::path(at, "eos"),
               "every material of a scene must have the equation of state of materials[0] (" +
                   s.materials.front().eos + "), got " + spec.eos);
      }
      s.materials.push_back(spec);
    }
  }
  // contact_pressure left out: "bounded" for solids where the scheme has that variant (the
  // debris clouds' choice, and the one hvsph-run compiles for them), else the seed's "acoustic".
  if (InteractionSpec& in = s.interaction; in.contact_pressure.empty()) {
    const bool solid = !s.materials.empty() && s.materials.front().eos == "mie-gruneisen";
    const bool has_bounded = std::ranges::any_of(hvsph::scheme_names(), [&](const auto& n) {
      return std::string(n.name) == in.scheme + "-nc";
    });
    in.contact_pressure = in.scheme != "standard" && solid && has_bounded ? "bounded" : "acoustic";
  }
  // A reference to a material by name, as an index.
  const auto material_ref = [&](const Json& o, const std::string& where) -> std::size_t {
    const auto v = o.find("material");
    const std::string at = detail::Reader::path(where, "material");
    if (v == o.end()) {
      r.fail(at, "required key is missing");
      return 0;
    }
    if (v->is_string()) {
      const auto it =
          std::find(material_names.begin(), material_names.end(), v->get<std::string>());
      if (it != material_names.end()) return static_cast<std::size_t>(it - material_names.begin());
    }
    r.fail(at, "must name a material of \"materials\" (" + detail::join(material_names) +
                   "), got " + detail::shown(*v));
    return 0;
  };
  const auto eos_of = [&](std::size_t k) {
    return k < s.materials.size() ? s.materials[k].eos : std::string();
  };

  // Bodies: a generic description (2d, rz, 3d: sphere, cylinder, plate; 1d: slab).
  const auto bodies = doc.find("bodies");
  const bool has_setup = doc.contains("setup");
  if (bodies != doc.end() && has_setup) {
    r.fail("bodies", "a scene has either bodies or a setup, not both");
  } else if (bodies == doc.end() && !has_setup) {
    r.fail("bodies", "required key is missing (or give a \"setup\")");
  } else if (bodies != doc.end() && (!bodies->is_array() || bodies->empty())) {
    r.fail("bodies", "must be a non-empty array, got " + bodies->dump());
  } else if (bodies != doc.end()) {
    const std::vector<std::string> shapes =
        s.dimension == "1d" ? std::vector<std::string>{"slab"}
                            : std::vector<std::string>{"sphere", "cylinder", "plate"};
    for (std::size_t k = 0; k < bodies->size(); ++k) {
      const std::string at = detail::Reader::index("bodies", k);
      const Json& b = (*bodies)[k];
      if (!b.is_object()) {
        r.fail(at, "must be an object, got " + b.dump());
        continue;
      }
      BodySpec body;
      body.shape = r.choice(b, at, "shape", true, "", shapes);
      std::vector<std::string> keys{"name",    "shape",   "z",      "velocity", "material",
                                    "spacing", "density", "energy", "pressure", "held"};
      if (body.shape == "sphere") {
        keys.push_back("diameter");
        body.diameter = r.positive(b, at, "diameter", true);
      } else if (body.shape == "cylinder") {
        keys.insert(keys.end(), {"diameter", "length"});
        body.diameter = r.positive(b, at, "diameter", true);
        body.length = r.positive(b, at, "length", true);
      } else if (body.shape == "plate") {
        keys.insert(keys.end(), {"thickness", "radius"});
        body.thickness = r.positive(b, at, "thickness", true);
        body.radius = r.positive(b, at, "radius", false);  // 0: an impact target's default
      } else if (body.shape == "slab") {
        keys.push_back("length");
        body.length = r.positive(b, at, "length", true);
      }
      r.only_keys(b, at, keys);
      if (const auto n = b.find("name"); n != b.end()) {
        if (n->is_string()) {
          body.name = n->get<std::string>();
        } else {
          r.fail(detail::Reader::path(at, "name"), "must be a string, got " + n->dump());
        }
      }
      if (b.contains("z")) body.z = r.finite(b, at, "z", true);
      body.velocity = r.finite(b, at, "velocity", false, 0.0);
      body.material = material_ref(b, at);
      body.spacing = r.positive(b, at, "spacing", true);
      body.held = r.boolean(b, at, "held", false);
      const std::string eos = eos_of(body.material);
      if (eos == "mie-gruneisen") {
        body.density = r.positive(b, at, "density", false, s.materials[body.material].rho0);
        body.energy = r.finite(b, at, "energy", false, 0.0);
        if (b.contains("pressure")) {
          r.fail(detail::Reader::path(at, "pressure"),
                 "a solid's initial state is its density and energy (give \"energy\")");
        }
      } else if (eos == "ideal-gas") {
        body.density = r.positive(b, at, "density", true);
        const bool e = b.contains("energy"), p = b.contains("pressure");
        if (e == p) {
          r.fail(at, "a gas body needs exactly one of \"energy\" and \"pressure\"");
        } else if (e) {
          body.energy = r.positive(b, at, "energy", true);
        } else {
          const double pressure = r.positive(b, at, "pressure", true);
          body.energy = pressure / ((s.materials[body.material].gamma - 1.0) * body.density);
        }
      }
      s.bodies.push_back(body);
    }
  }

  // An impact: time from first contact, the projectile placed before the target.
  if (const Json* i = r.object(doc, "", "impact", false)) {
    r.only_keys(*i, "impact", {"projectile", "target", "gap"});
    ImpactSpec impact;
    const auto body_ref = [&](const char* key, std::size_t& out) {
      const auto v = i->find(key);
      const std::string at = std::string("impact.") + key;
      if (v == i->end()) {
        r.fail(at, "required key is missing");
        return;
      }
      for (std::size_t k = 0; k < s.bodies.size(); ++k) {
        if (v->is_string() && !s.bodies[k].name.empty() &&
            s.bodies[k].name == v->get<std::string>()) {
          out = k;
          return;
        }
      }
      std::vector<std::string> names;
      for (const BodySpec& b : s.bodies) {
        if (!b.name.empty()) names.push_back(b.name);
      }
      r.fail(at, "must name a body of \"bodies\" (" + detail::join(names) + "), got " +
                     detail::shown(*v));
    };
    body_ref("projectile", impact.projectile);
    body_ref("target", impact.target);
    if (i->contains("gap")) impact.gap = r.non_negative(*i, "impact", "gap", true);
    if (s.dimension == "1d") r.fail("impact", "impacts are 2d, rz or 3d scenes, not 1d");
    if (impact.projectile == impact.target && s.bodies.size() > 1) {
      r.fail("impact.target", "must be another body than the projectile");
    }
    if (impact.projectile < s.bodies.size() && impact.target < s.bodies.size()) {
      const BodySpec& p = s.bodies[impact.projectile];
      const BodySpec& t = s.bodies[impact.target];
      if (p.z)
        r.fail(detail::Reader::index("bodies", impact.projectile) + ".z",
               "the projectile is placed by \"impact\" (leave z out)");
      if (!(p.velocity > 0.0)) {
        r.fail(detail::Reader::index("bodies", impact.projectile) + ".velocity",
               "must be > 0 (toward the target, +z), got " + detail::number_text(p.velocity));
      }
      if (t.shape != "plate") {
        r.fail(detail::Reader::index("bodies", impact.target) + ".shape",
               "the target of an impact must be a plate, got " + t.shape);
      }
      if (!eos_of(p.material).empty() && eos_of(p.material) != "mie-gruneisen") {
        r.fail("impact", "the cloud analysis is for solids (mie-gruneisen materials)");
      }
    }
    s.impact = impact;
  }
  for (std::size_t k = 0; k < s.bodies.size(); ++k) {
    BodySpec& b = s.bodies[k];
    if (!b.z && !(s.impact && s.impact->projectile == k)) {
      r.fail(detail::Reader::index("bodies", k) + ".z", "required key is missing");
    }
    if (b.shape == "plate" && b.radius == 0.0) {
      if (s.impact && s.impact->target == k && s.impact->projectile < s.bodies.size()) {
        // The debris clouds' plate: 1.5 projectile diameters, at least D/2 + 5 mm
        // (hvsph::DebrisCloud::resolved_plate_radius).
        hvsph::DebrisCloud c;
        c.diameter = s.bodies[s.impact->projectile].diameter;
        b.radius = c.resolved_plate_radius();
      } else if (!(s.impact && s.impact->target == k)) {
        r.fail(detail::Reader::index("bodies", k) + ".radius",
               "required key is missing (only an impact's target has a default)");
      }
    }
  }

  // Special set-ups.
  if (const Json* u = r.object(doc, "", "setup", false)) {
    SetupSpec setup;
    const std::string at = "setup";
    setup.type = r.choice(*u, at, "type", true, "", {"shock-tube", "sedov", "noh"});
    if (setup.type == "shock-tube") {
      r.only_keys(
          *u, at,
          {"type", "left", "right", "x0", "domain", "particles", "pressure_ramp", "held_layers"});
      if (s.dimension != "1d")
        r.fail("setup.type", "shock-tube is a 1d set-up (dimension is " + s.dimension + ")");
      for (auto [key, side] : {std::pair{"left", &setup.left}, std::pair{"right", &setup.right}}) {
        const std::string where = detail::Reader::path(at, key);
        if (const Json* o = r.object(*u, at, key, true)) {
          r.only_keys(*o, where, {"material", "density", "velocity", "pressure"});
          side->material = material_ref(*o, where);
          side->density = r.positive(*o, where, "density", true);
          side->velocity = r.finite(*o, where, "velocity", false, 0.0);
          side->pressure = r.positive(*o, where, "pressure", true);
          if (!eos_of(side->material).empty() && eos_of(side->material) != "ideal-gas") {
            r.fail(detail::Reader::path(where, "material"), "a shock tube holds ideal gases");
          }
        }
      }
      const auto domain = u->find("domain");
      if (domain == u->end() || !domain->is_array() || domain->size() != 2 ||
          !(*domain)[0].is_number() || !(*domain)[1].is_number() ||
          !((*domain)[0].get<double>() < (*domain)[1].get<double>())) {
        r.fail("setup.domain", domain == u->end()
                                   ? "required key is missing"
                                   : "must be [A, B] with A < B, got " + domain->dump());
      } else {
        setup.domain_lo = (*domain)[0].get<double>();
        setup.domain_hi = (*domain)[1].get<double>();
        const double lo = setup.domain_lo, hi = setup.domain_hi;
        setup.x0 = r.number(
            *u, at, "x0", true, 0.5 * (lo + hi),
            "inside the domain (" + detail::number_text(lo) + ", " + detail::number_text(hi) + ")",
            [&](double x) { return x > lo && x < hi; });
      }
      setup.particles = r.integer(*u, at, "particles", true, 20, 20);
      setup.pressure_ramp = r.non_negative(*u, at, "pressure_ramp", false, 0.75);
      setup.held_layers = r.integer(*u, at, "held_layers", false, 8, 1);
    } else if (setup.type == "sedov" || setup.type == "noh") {
      const bool sedov = setup.type == "sedov";
      std::vector<std::string> keys{"type", "material", "density", "energy", "spacing", "extent"};
      if (sedov) {
        keys.insert(keys.end(), {"blast_energy", "deposit_radius"});
        if (s.dimension == "1d" || s.dimension == "2d") {
          r.fail("setup.type", "sedov is an rz or 3d set-up (dimension is " + s.dimension + ")");
        }
      } else {
        keys.insert(keys.end(), {"speed", "axial_length", "held_end_layers"});
        if (s.dimension == "2d") {
          r.fail("setup.type", "noh is a 1d, rz or 3d set-up (dimension is 2d)");
        }
      }
      r.only_keys(*u, at, keys);
      setup.material = material_ref(*u, at);
      if (!eos_of(setup.material).empty() && eos_of(setup.material) != "ideal-gas") {
        r.fail("setup.material", setup.type + " is a problem of an ideal gas");
      }
      setup.density = r.positive(*u, at, "density", false, 1.0);
      setup.energy = r.positive(*u, at, "energy", false, sedov ? 1e-6 : 1e-8);
      setup.spacing = r.positive(*u, at, "spacing", true);
      setup.extent = r.positive(*u, at, "extent", true);
      if (sedov) {
        setup.blast_energy = r.positive(*u, at, "blast_energy", false, 1.0);
        setup.deposit_radius = r.positive(*u, at, "deposit_radius", true);
      } else {
        setup.speed = r.positive(*u, at, "speed", false, 1.0);
        setup.axial_length = r.positive(*u, at, "axial_length", false, 1.6);
        setup.held_end_layers = r.integer(*u, at, "held_end_layers", false, 0, 0);
      }
    }
    s.setup = setup;
  }

  if (const Json* o = r.object(doc, "", "output", false)) {
    r.only_keys(*o, "output", {"times", "fields", "vtu", "vtu_format", "csv"});
    s.output_times = r.times(*o, "output", "times", s.end_time, s.output_count);
    s.vtu = r.boolean(*o, "output", "vtu", true);
    s.vtu_binary =
        r.choice(*o, "output", "vtu_format", false, "binary", {"binary", "ascii"}) == "binary";
    s.csv = r.boolean(*o, "output", "csv", false);
    if (const auto f = o->find("fields"); f != o->end()) {
      if (!f->is_array() || f->empty()) {
        r.fail("output.fields", "must be a non-empty array of field names, got " + f->dump());
      } else {
        s.fields.clear();
        for (std::size_t k = 0; k < f->size(); ++k) {
          const Json& name = (*f)[k];
          const auto& known = known_fields();
          if (!name.is_string() ||
              std::find(known.begin(), known.end(), name.get<std::string>()) == known.end()) {
            r.fail(detail::Reader::index("output.fields", k),
                   "must be one of " + detail::join(known) + ", got " + detail::shown(name));
          } else {
            s.fields.push_back(name.get<std::string>());
          }
        }
      }
    }
  }
  if (s.output_times.empty() && s.end_time > 0.0) s.output_times = {s.end_time};
  if (const Json* c = r.object(doc, "", "checkpoints", false)) {
    r.only_keys(*c, "checkpoints", {"times", "every_steps", "every_minutes"});
    s.checkpoint_times = r.times(*c, "checkpoints", "times", s.end_time, s.checkpoint_count);
    s.checkpoint_every_steps = r.integer(*c, "checkpoints", "every_steps", false, 0, 1);
    s.checkpoint_every_minutes = r.positive(*c, "checkpoints", "every_minutes", false, 0.0);
  }
  if (!r.issues.empty()) throw SceneError(std::move(r.issues));
  return s;
}

}  // namespace runner
