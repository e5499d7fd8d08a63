// mechsim — the built-in mechanisms, or any description by its path (tools/compiled_model), from
// the command line: CLI11 wiring over the commands.
//
//   mechsim list                     one mechanism name per line
//   mechsim info NAME                JSON: names of coordinates, independent coordinates,
//                                    actuators; parameters with their defaults (tools/model_json)
//   mechsim eval NAME --q K=V,...    JSON: the reduced model M#, v#, g# at (q, q'), and
//        [--param K=V,...] [--qd K=V,...] [--qdd K=V,... | --tau K=V,...]
//                                    inverse dynamics (tau) or forward dynamics (qdd)
//                                    (tools/eval_command)
//   mechsim simulate NAME            JSON summary of a closed-loop (or free) simulation
//        [--param K=V,...] [--plant-param K=V,...] [--controller smc|smc-paper|ctc|none]
//        [--trajectory SPEC] [--duration T] [--dt H] [--control-rate HZ] [--csv FILE]
//        [--integrator rk4|dp5] [--tol TOL] [--lambda L] [--k K] [--phi PHI] [--kp KP] [--kd KD]
//        [--torque-limit U] [--plot FILE.svg]
//                                    tools/simulate_command (the summary's keys), SPEC:
//                                    tools/trajectory_spec
//
// NAME is a built-in's name or a description's path. mechsim --verbose COMMAND says on stderr
// whether a description's compiled kernels came from the cache or were built.
//
// JSON goes to stdout, diagnostics to stderr. Exit 0 on success; 1 on bad input, with a
// one-line reason ("mechsim: error: ...": report_error), on a result with a number that is not
// finite (tools/result_json: NaN and inf are never printed), and on a run stopped at a singular
// posture (its summary printed first).
#include "tools/eval_command.hpp"
#include "tools/input_error.hpp"
#include "tools/message_text.hpp"
#include "tools/model_json.hpp"
#include "tools/built_in_model.hpp"
#include "tools/compiled_model.hpp"
#include "tools/result_json.hpp"
#include "tools/simulate_command.hpp"

#include "runtime/registry.hpp"

#include <CLI/CLI.hpp>

#include <iostream>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace {

using namespace mechgen::tools;

// The one way mechsim reports an error: "mechsim: error: " and the message on one line, with
// every stretch copied from the command line longer than 60 characters cut short and control
// characters escaped (tools/message_text.hpp), so that no throw needs to take care. Exit 1.
int report_error(std::string_view message, std::span<const std::string_view> command_line) {
  std::cerr << "mechsim: error: " << one_line(message, command_line) << '\n';
  return 1;
}

// NAME, in every command: a built-in mechanism or a description's path (tools/compiled_model.hpp).
constexpr const char* name_help =
    "Mechanism: a built-in's name (see `mechsim list`), or a description's path (holding a / or ending in "
    ".yaml or .yml: generated and compiled once, then taken from the cache)";

// A K=V list option of `command`: repeatable, all occurrences kept (parse_assignments joins them).
CLI::Option* add_assignments(CLI::App& command, const char* flag, std::vector<std::string>& target, const char* help) {
  return command.add_option(flag, target, help)->type_name("K=V[,K=V...]")->expected(1)
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
}

CLI::App* add_eval(CLI::App& app, EvalOptions& opt) {
  auto* cmd = app.add_subcommand(
      "eval", "Reduced model M#, v#, g# at a state, with inverse (--qdd) or forward (--tau) dynamics (JSON)");
  cmd->add_option("NAME", opt.mechanism, name_help)->required();
  add_assignments(*cmd, "--param", opt.param, "Parameter values (others keep their defaults)");
  add_assignments(*cmd, "--q", opt.q,
                  "Coordinates: every one (serial), or any set fixing the posture (closed chains; the rest "
                  "solved from the assembly guess)")->required();
  add_assignments(*cmd, "--qd", opt.qd,
                  "Coordinate rates: missing ones are 0 (serial, or none given), else any set fixing the "
                  "motion (closed chains; given only independent ones, those left out are 0)");
  add_assignments(*cmd, "--qdd", opt.qdd,
                  "Accelerations: of the independent coordinates, missing ones 0 (serial); of any set "
                  "fixing them (closed chains; only independent ones: those left out are 0): prints qdd "
                  "and tau");
  add_assignments(*cmd, "--tau", opt.tau, "Actuator efforts (missing ones are 0): prints qdd");
  return cmd;
}

CLI::App* add_simulate(CLI::App& app, SimulateOptions& opt) {
  auto* cmd = app.add_subcommand(
      "simulate", "Simulate a mechanism under a controller tracking a trajectory (JSON summary)");
  cmd->add_option("NAME", opt.mechanism, name_help)->required();
  add_assignments(*cmd, "--param", opt.param, "Parameters of the plant and of the controller's model");
  add_assignments(*cmd, "--plant-param", opt.plant_param,
                  "Parameters of the plant only, after --param (model errors of the controller)");
  cmd->add_option("--controller", opt.controller,
                  "smc (model-based sliding mode on q#), smc-paper (the paper's law over all "
                  "coordinates), ctc (computed torque), none (free motion, u = 0)")
      ->check(CLI::IsMember({"smc", "smc-paper", "ctc", "none"}))->capture_default_str();
  cmd->add_option("--trajectory", opt.trajectory,
                  "KIND[:K=V,...]: circle (cx, cy, r, f; default when the independent coordinates are "
                  "an effector's x, y (the five-bar, the Delta): r 0.05 m, f 1 Hz about the assembly "
                  "guess), sine (amp, f, bias; default otherwise), "
                  "quintic (delta, T); offset: the initial error of the first coordinate; "
                  "point:NAME,circle:cx=..,cy=..,r=..,f=.. or point:NAME,line:ax=..,ay=..,bx=..,by=..,T=.. "
                  "(a named point on a task-space path, inverse kinematics; error in m; spatial "
                  "mechanisms add cz, or az and bz: the circle horizontal at height cz)");
  cmd->add_option("--duration", opt.duration, "Simulated time (s)")->capture_default_str();
  cmd->add_option("--dt", opt.dt, "RK4 step and sample interval (s)")->capture_default_str();
  cmd->add_option("--control-rate", opt.control_rate, "Controller rate (Hz), zero-order hold")
      ->capture_default_str();
  cmd->add_option("--csv", opt.csv, "Write every sample (t, q, q', u, q#_d, error) to FILE");
  cmd->add_option("--integrator", opt.integrator, "rk4 (fixed step dt) or dp5 (Dormand-Prince 5(4))")
      ->check(CLI::IsMember({"rk4", "dp5"}))->capture_default_str();
  cmd->add_option("--tol", opt.tol, "dp5 absolute and relative tolerance")->capture_default_str();
  cmd->add_option("--lambda", opt.lambda, "Sliding surface slope (1/s)")->capture_default_str();
  cmd->add_option("--k", opt.k, "Switching gain")->capture_default_str();
  cmd->add_option("--phi", opt.phi, "Boundary layer (0: sign)")->capture_default_str();
  cmd->add_option("--kp", opt.kp, "Computed torque: position gain (1/s^2)")->capture_default_str();
  cmd->add_option("--kd", opt.kd, "Computed torque: rate gain (1/s)")->capture_default_str();
  cmd->add_option("--torque-limit", opt.torque_limit, "Clamp |u| per actuator (0: none)")
      ->capture_default_str();
  cmd->add_option("--plot", opt.plot,
                  "Draw the tracking error and the efforts over time to FILE.svg (needs gnuplot)");
  return cmd;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"mechsim: evaluate and simulate the built-in mechanisms, or any description given by its path"};
  app.require_subcommand(1);
  bool verbose = false;
  app.add_flag("-v,--verbose", verbose,
               "Say on stderr whether a description's compiled kernels came from the cache or were built");

  auto* list_cmd = app.add_subcommand("list", "Print the built-in mechanisms, one per line");

  std::string info_name;
  auto* info_cmd = app.add_subcommand("info", "Names and default parameters of a mechanism (JSON)");
  info_cmd->add_option("NAME", info_name, name_help)->required();

  EvalOptions eval_opt;
  auto* eval_cmd = add_eval(app, eval_opt);
  SimulateOptions sim_opt;
  auto* sim_cmd = add_simulate(app, sim_opt);

  const std::vector<std::string_view> command_line(argv, argv + argc);
  try {
    app.parse(argc, argv);
    if (verbose) set_module_notes(&std::cerr);
    if (*list_cmd) {
      for (std::string_view name : mechgen::runtime::model_names()) std::cout << name << '\n';
    } else if (*info_cmd) {
      print_result(info_json(*find_model(info_name)), "among the defaults");
    } else if (*eval_cmd) {
      print_result(eval_command(eval_opt), "at this state");
    } else if (*sim_cmd) {
      const Json summary = simulate_command(sim_opt);
      print_result(summary, "in this run");
      if (summary.contains("stopped")) return report_error(summary["stopped"].get<std::string>(), command_line);
    }
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    return report_error(e.what(), command_line);
  } catch (const PassedThroughError& e) {  // mechgen's own FILE:LINE:COL line, as it wrote it
    std::cerr << e.what() << '\n';
    return 1;
  } catch (const FileInputError& e) {  // paths in full
    std::cerr << "mechsim: error: " << escape_control_characters(e.what()) << '\n';
    return 1;
  } catch (const InputError& e) {
    return report_error(e.what(), command_line);
  }
  return 0;
}
