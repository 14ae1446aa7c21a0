// hvsph-run: runs a scene file (docs/scene-files.md).
//   hvsph-run SCENE_FILE [--output-dir DIR] [--restart CHECKPOINT] [--threads N] [--quiet]
//             [--overwrite] [--coarsen F] [--end-time T]
//   hvsph-run --list-schemes | --version
// Exit status: 0 on success; 2 on a bad option or scene file (every problem of the file is
// printed, one a line, and nothing is run or written); 1 when the run fails (a run that fails
// with a hvsph::SimulationFault writes its last good state to <output-dir>/last_good.vtu);
// 128 + the signal (130 for Ctrl-C, 143 for SIGTERM) when a signal stopped it: the step was
// finished, <output-dir>/interrupted.ckp and summary.json written and the command that
// continues the run printed (a second signal stops at once).
// Built with HVSPH_MPI, `mpirun -n R hvsph-run SCENE_FILE ...` runs an RZ or 3D scene on R ranks
// (program_ranks.hpp): the same options and outputs, the snapshots then .pvtu files of one piece
// a rank, each rank's last good state last_good_<rank>.vtu, and the checkpoints one file that
// restarts at any rank count.
#include <CLI/CLI.hpp>

#ifdef _OPENMP
#include <omp.h>
#endif

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iostream>
#include <optional>
#include <string>
#include <vector>

#include <hvsph/fault.hpp>
#include <hvsph/io/vtk.hpp>
#include <hvsph/version.hpp>

#include "../fault_output.hpp"
#include "../program_ranks.hpp"
#include "build.hpp"
#include "interrupt.hpp"
#include "parse.hpp"
#include "run.hpp"
#include "schemes.hpp"

namespace {

//! The bodies as the run will build them, so that what only the builders see (overlapping
//! bodies, a body with no lattice cell inside) is a scene error before the run; throws
//! SceneError.
void check_bodies(const runner::Scene& s) {
  if (s.bodies.empty()) return;
  std::vector<runner::Issue> issues;
  if (s.dimension == "1d") {
    // Slabs [z, z + length] must be disjoint.
    for (std::size_t j = 0; j < s.bodies.size(); ++j) {
      for (std::size_t i = 0; i < j; ++i) {
        const runner::BodySpec &a = s.bodies[i], &b = s.bodies[j];
        if (std::max(*a.z, *b.z) < std::min(*a.z + a.length, *b.z + b.length)) {
          issues.push_back(
              {"bodies[" + std::to_string(j) + "]",
               "overlaps bodies[" + std::to_string(i) + "] (bodies must not overlap)"});
        }
      }
    }
  } else {
    try {
      if (s.dimension == "rz") {
        runner::build_particles<hvsph::Axisymmetric>(s);
      } else if (s.dimension == "2d") {
        runner::build_particles<hvsph::Plane>(s);
      } else {
        runner::build_particles<hvsph::Space>(s);
      }
    } catch (const std::invalid_argument& e) {
      issues.push_back({"bodies", e.what()});
    }
  }
  if (!issues.empty()) throw runner::SceneError(std::move(issues));
}

void list_schemes() {
  std::cout << "compiled schemes (dimension interaction eos: solver type):\n";
  for (const runner::Scheme& s : runner::schemes()) {
    std::cout << "  " << s.name() << ": " << s.type << "\n";
  }
}

}  // namespace

int main(int argc, char** argv) {
  runner::catch_interrupts();  // from the start: a Ctrl-C while the scene is checked is no crash
  // --help, --version, --list-schemes and a bad command line are answered before MPI starts (its
  // start may print, and takes time); under mpirun the first rank answers
  const bool first_rank = hvsph_examples::ProgramRanks::launched_first();
  CLI::App app{"hvsph-run: runs an hvsph scene file (docs/scene-files.md)"};
  app.set_version_flag("--version", std::string("hvsph-run (hvsph ") + hvsph::version_string + ")");
  std::string scene_file;
  std::string output_dir;
  std::string restart;
  int threads = 0;
  double coarsen = 1.0, end_time = 0.0;
  bool quiet = false, overwrite = false, list = false, dry_run = false;
  app.add_option("SCENE_FILE", scene_file, "The scene (JSON)")->type_name("FILE");
  app.add_option("--output-dir", output_dir,
                 "Directory of the outputs (default: the scene file's name without .json)")
      ->type_name("DIR");
  app.add_option("--restart", restart, "Continue from a checkpoint_<k>.ckp of this scene")
      ->type_name("CHECKPOINT");
  app.add_option("--threads", threads, "OpenMP threads (default: OpenMP's)")->type_name("N");
  app.add_option("--coarsen", coarsen,
                 "Multiply every particle spacing by F (a shock tube: divide its particles by F)")
      ->type_name("F");
  app.add_option("--end-time", end_time, "Stop at T instead of the scene's end_time")
      ->type_name("T");
  app.add_flag("--quiet", quiet, "No progress on stderr");
  app.add_flag("--dry-run", dry_run,
               "Print the particles, memory, time step and estimates of the steps, wall time and "
               "output size (three steps are taken to time one); run nothing, write nothing");
  app.add_flag("--overwrite", overwrite, "Allow replacing files in --output-dir");
  app.add_flag("--list-schemes", list, "Print the compiled schemes and exit");
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    std::ostream& out = first_rank ? std::cout : hvsph_examples::no_output();
    return app.exit(e, out, first_rank ? std::cerr : hvsph_examples::no_output()) == 0 ? 0 : 2;
  }
  if (list) {
    if (!first_rank) return 0;
    list_schemes();
    return 0;
  }
  const auto given = [&](const char* name) { return app.count(name) > 0; };
  const hvsph_examples::ProgramRanks ranks(argc, argv);
  runner::catch_interrupts();  // (again: after MPI's start)
  // (every rank finds the same problems of the scene and options; rank 0 prints them)
  std::ostream& errors = ranks.writes() ? std::cerr : hvsph_examples::no_output();

  runner::RunOptions options;
  const runner::Scheme* scheme = nullptr;
  runner::Scene scene;
  try {
    if (scene_file.empty()) throw runner::UsageError("SCENE_FILE: required (or --list-schemes)");
    if (given("--threads") && threads < 1) {
      throw runner::UsageError("--threads: must be >= 1, got " + std::to_string(threads));
    }
    if (given("--coarsen") && !(std::isfinite(coarsen) && coarsen > 0.0)) {
      throw runner::UsageError("--coarsen: must be > 0, got " + hvsph::detail::to_text(coarsen));
    }
    if (given("--end-time") && !(std::isfinite(end_time) && end_time > 0.0)) {
      throw runner::UsageError("--end-time: must be > 0, got " + hvsph::detail::to_text(end_time));
    }
    scene = runner::read_scene(scene_file);
    const std::vector<std::string> notes =
        runner::apply_overrides(scene, given("--coarsen") ? std::optional(coarsen) : std::nullopt,
                                given("--end-time") ? std::optional(end_time) : std::nullopt);
    if (!quiet) {
      for (const std::string& note : notes) errors << "hvsph-run: " << note << "\n";
    }
    runner::check_buildable(scene);
    check_bodies(scene);
    if (scene.courant > 1.0) {  // allowed (a run made to fail), but never what one means
      errors << "hvsph-run: warning: solver.courant " << hvsph::detail::to_text(scene.courant)
             << " is above 1: a signal crosses more than a smoothing length in a step, and "
                "runs are unstable (the default is 0.3)\n";
    }
    scheme = &runner::scheme_for(scene);
    if (ranks.ranks() > 1 && !scheme->on_ranks) {
      throw runner::UsageError(
          "a " + scene.dimension + " scene runs on one process, and this run was started on " +
          std::to_string(ranks.ranks()) +
          " ranks: run it without mpirun (only rz and 3d scenes run on several ranks)");
    }
    options.rank = ranks.rank();
    options.ranks = ranks.ranks();
    options.output_dir = output_dir.empty() ? std::filesystem::path(scene_file).stem()
                                            : std::filesystem::path(output_dir);
    if (!restart.empty()) {
      const std::filesystem::path sidecar = runner::detail::sidecar_of(restart);
      for (const std::filesystem::path& f : {std::filesystem::path(restart), sidecar}) {
        if (!std::filesystem::is_regular_file(f)) {
          throw runner::UsageError("--restart: '" + f.string() + "' does not exist");
        }
      }
      std::ifstream in(sidecar);
      try {
        [[maybe_unused]] const nlohmann::json state = nlohmann::json::parse(in);
      } catch (const nlohmann::json::exception& e) {
        throw runner::UsageError(runner::detail::sidecar_error(sidecar, e));
      }
      options.restart = restart;
    }
    options.quiet = quiet || !ranks.writes();  // (progress and notes from rank 0)
    options.overwrite = overwrite;
    options.dry_run = dry_run;
    options.scheme = scheme->name();
    // The same scene and options but --restart and --overwrite (a run continues in place).
    std::string command = runner::shell_word(argv[0]) + " " + runner::shell_word(scene_file) +
                          " --output-dir " + runner::shell_word(options.output_dir.string());
    for (const char* name : {"--threads", "--coarsen", "--end-time"}) {
      if (given(name))
        command += std::string(" ") + name + " " + runner::shell_word(app[name]->as<std::string>());
    }
    if (quiet) command += " --quiet";
    options.restart_command = command;
    if (!dry_run) runner::prepare_output_dir(scene, options);
  } catch (const runner::SceneError& e) {
    for (const runner::Issue& issue : e.issues()) errors << issue.text() << "\n";
    errors << "hvsph-run: " << e.issues().size() << " problem"
           << (e.issues().size() == 1 ? "" : "s") << " in " << scene_file << "; nothing was run\n";
    return 2;
  } catch (const std::exception& e) {
    errors << "hvsph-run: " << e.what() << "\n";
    return 2;
  }
#ifdef _OPENMP
  if (threads > 0) omp_set_num_threads(threads);
#endif
  if (runner::interrupted_by != 0) {
    errors << "hvsph-run: interrupted by " << runner::signal_name(runner::interrupted_by)
           << " before the run started; nothing was written\n";
    return 128 + runner::interrupted_by;
  }
  try {
    if (!options.quiet) {
      std::cerr << "hvsph-run: " << scene_file << " with " << scheme->type
                << (ranks.ranks() > 1 ? " on " + std::to_string(ranks.ranks()) + " ranks" : "")
                << "\n";
    }
    return scheme->run(scene, options);
  } catch (const runner::UsageError& e) {
    errors << "hvsph-run: " << e.what() << "\n";
    return 2;
  } catch (const hvsph::SimulationFault& e) {
    errors << "hvsph-run: the run stopped: " << e.what() << "\n";
    const std::string file = hvsph_examples::last_good_name(ranks.rank(), ranks.ranks());
    try {  // (each rank its own)
      if (!hvsph_examples::write_last_good<hvsph::Line>(e, options.output_dir, "hvsph-run", file) &&
          !hvsph_examples::write_last_good<hvsph::Axisymmetric>(e, options.output_dir, "hvsph-run",
                                                                file) &&
          !hvsph_examples::write_last_good<hvsph::Space>(e, options.output_dir, "hvsph-run",
                                                         file)) {
        std::cerr << "hvsph-run: no last good state to write\n";
      }
    } catch (const std::exception& write_error) {
      std::cerr << "hvsph-run: " << write_error.what() << "\n";
    }
    return 1;
  } catch (const std::exception& e) {
    std::cerr << "hvsph-run: the run stopped: " << e.what() << "\n";
    return 1;
  }
}
