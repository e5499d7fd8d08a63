// mechgen — derives a mechanism's dynamics from its description and emits C++ kernels.
//   mechgen DESCRIPTION.yaml [-o DIR] [--report FILE.md] [--check] [--templates DIR] [--stats] [--no-balance]
//           [--fold-parameters] [--regressor] [--name NAME] [--inputs FILE]
#include "diagnostic.hpp"
#include "cpp_names.hpp"
#include "generate.hpp"
#include "input_files.hpp"
#include "load_description.hpp"
#include "progress.hpp"
#include "template_dir.hpp"
#include "write_files.hpp"

#include <CLI/CLI.hpp>

#include <chrono>
#include <filesystem>
#include <iostream>
#include <optional>

int main(int argc, char** argv) {
  CLI::App app{"mechgen: modular Gibbs-Appell dynamics of mechanisms, emitted as C++ kernels"};
  std::string description_path, out_dir = ".", template_dir = mechgen::default_template_dir();
  bool check = false, stats = false, no_balance = false, fold = false, regressor = false;
  std::string name_override, report_path, inputs_path;
  app.add_option("description", description_path, "mechanism description (YAML)")->required();
  app.add_option("-o,--output", out_dir, "folder for <name>.hpp and <name>.cpp");
  app.add_option("--report", report_path,
                 "also write the derivation (Markdown with LaTeX math) to this file");
  app.add_flag("--check", check, "write nothing; exit 1 when the files in the folder are stale");
  app.add_option("--templates", template_dir, "folder of the Mustache templates");
  app.add_flag("--stats", stats, "print operation counts and times to stderr");
  app.add_flag("--no-balance", no_balance,
               "ignore the balance: section: the unknowns stay free parameters (a plant whose "
               "counter-masses do not follow it)");
  app.add_flag("--fold-parameters", fold,
               "compute with the description's parameter values, folded at generation time (kernels "
               "that ignore Params, for a controller whose mechanism is known)");
  app.add_flag("--regressor", regressor,
               "also emit regressor() and base_parameters(): the inverse dynamics linear in the base "
               "inertial parameters (costly to derive for long chains)");
  CLI::Option* name_option =
      app.add_option("--name", name_override, "mechanism name (namespace and file names) instead of the description's");
  app.add_option("--inputs", inputs_path,
                 "also write the files the generation read (description, parts, templates), one absolute path a line");
  CLI11_PARSE(app, argc, argv);

  using clock = std::chrono::steady_clock;
  const auto t0 = clock::now();
  try {
    mechgen::Description d = mechgen::load_description(description_path);
    if (name_option->count() > 0) {  // given, even empty: checked as `mechanism:` is
      if (const std::string problem = mechgen::name_problem(name_override, "mechanism"); !problem.empty())
        throw std::runtime_error("--name: " + problem);
      d.name = name_override;
    }
    const auto t1 = clock::now();
    const std::string source_name = std::filesystem::path(description_path).filename().string();
    std::optional<mechgen::Generated> generated;
    {
      mechgen::Progress progress(d.name);  // a line on stderr while a long generation runs
      generated = mechgen::generate(d, {template_dir, source_name, !no_balance, fold, !report_path.empty(), regressor},
                                    [&](const std::string& step) { progress.step(step); });
    }
    const mechgen::Generated& g = *generated;
    const mechgen::EmittedKernels& k = g.kernels;
    std::vector<mechgen::OutputFile> files = {
        {(std::filesystem::path(out_dir) / k.header_name).string(), k.header},
        {(std::filesystem::path(out_dir) / k.source_name).string(), k.source}};
    if (g.report) files.push_back({report_path, *g.report});
    // What was read: the description, its parts, the templates (whatever their folder, kept by a
    // cache of compiled kernels, e.g. mechsim's, to know when they are stale).
    std::vector<std::string> inputs = mechgen::input_files(d);
    for (const char* t : {"kernel.hpp.mustache", "kernel.cpp.mustache"}) inputs.push_back(template_dir + "/" + t);
    if (!inputs_path.empty()) files.push_back({inputs_path, mechgen::input_list(inputs)});
    if (stats) {
      auto ms = [](auto a, auto b) { return std::chrono::duration<double, std::milli>(b - a).count(); };
      std::cerr << "mechgen: " << d.name << ": load " << ms(t0, t1) << " ms, derive " << g.derive_ms
                << " ms, cse " << k.cse_ms << " ms, emit " << k.render_ms << " ms";
      if (g.report) std::cerr << ", report " << g.report_ms << " ms";
      std::cerr << "\n";
      for (const auto& f : k.stats) std::cerr << "  " << f.name << ": " << f.counts.text() << "\n";
    }
    if (check) {
      const auto stale = mechgen::stale_files(files);
      for (const auto& path : stale) std::cerr << path << ": stale (differs from what these options give; regenerate with mechgen)\n";
      return stale.empty() ? 0 : 1;
    }
    mechgen::write_files(files, inputs);  // no output may replace what was read
  } catch (const mechgen::DescriptionError& e) {
    std::cerr << e.formatted() << "\n";
    return 1;
  } catch (const std::exception& e) {  // no position in the file: a command-line or output error
    std::cerr << mechgen::shown(description_path, std::string::npos) << ": error: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
