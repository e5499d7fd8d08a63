// compiled_description_test — mechsim given a description's path (tools/compiled_model.hpp): the
// description is generated and compiled into a module once, kept in the cache folder
// (MECHGEN_CACHE_DIR, one of its own per test), found there by later calls, rebuilt when the
// description or a part it includes changes; its numbers are the kernels' (a hand-derived double
// pendulum; the five-bar by path against the built-in five-bar); every failure is one line.
#include "file_support.hpp"
#include "process_support.hpp"
#include "tools/compiled_model.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <sys/stat.h>

#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

namespace {

namespace fs = std::filesystem;
using file_support::put;
using file_support::slurp;
using process_support::quoted;
using process_support::RunResult;
using nlohmann::json;

// A copy of tests/data/module (the description and its part, to be edited) and an empty cache,
// in a folder of the test's own.
struct Sandbox {
  fs::path root, description, part, cache;
  Sandbox() {
    const auto* test = ::testing::UnitTest::GetInstance()->current_test_info();
    root = fs::temp_directory_path() / ("mechgen_compiled." + std::to_string(::getpid()) + "." + test->name());
    fs::remove_all(root);
    fs::create_directories(root);
    fs::copy(fs::path(MECHGEN_TEST_DATA_DIR) / "module", root / "module", fs::copy_options::recursive);
    description = root / "module/double_pendulum.yaml";
    part = root / "module/parts/link_pair.yaml";
    cache = root / "cache";
  }
  ~Sandbox() { fs::remove_all(root); }

  RunResult mechsim(const std::vector<std::string>& args, const std::string& env = "") const {
    return process_support::run(MECHSIM_PATH, args, "MECHGEN_CACHE_DIR=" + quoted(cache.string()) + " " + env);
  }
  // The compiled modules in the cache.
  std::vector<fs::path> modules() const {
    std::vector<fs::path> found;
    if (fs::exists(cache))
      for (const auto& e : fs::directory_iterator(cache))
        if (e.path().extension() == ".so") found.push_back(e.path());
    return found;
  }
  // What a build leaves while it runs: its work folder (".build.*") and temporaries (".tmp.").
  std::vector<std::string> leftovers() const {
    std::vector<std::string> found;
    if (fs::exists(cache))
      for (const auto& e : fs::directory_iterator(cache)) {
        const std::string name = e.path().filename().string();
        if (name.rfind(".build.", 0) == 0 || name.find(".tmp.") != std::string::npos) found.push_back(name);
      }
    return found;
  }
};

// The inode and modification time of a file: unchanged when nothing rewrote it.
std::pair<ino_t, long long> identity(const fs::path& file) {
  struct stat st {};
  EXPECT_EQ(::stat(file.c_str(), &st), 0) << file;
  return {st.st_ino, static_cast<long long>(st.st_mtim.tv_sec) * 1000000000 + st.st_mtim.tv_nsec};
}

bool says(const RunResult& r, const std::string& text) { return r.err.find(text) != std::string::npos; }

// Exit 1, nothing on stdout, exactly one line on stderr holding `part`.
void expect_one_line_error(const RunResult& r, const std::string& part) {
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_EQ(r.out, "");
  ASSERT_FALSE(r.err.empty());
  EXPECT_EQ(r.err.find('\n'), r.err.size() - 1) << r.err;
  EXPECT_NE(r.err.find(part), std::string::npos) << r.err;
}

void replace_once(const fs::path& file, const std::string& from, const std::string& to) {
  std::string text = slurp(file);
  const auto at = text.find(from);
  ASSERT_NE(at, std::string::npos) << from << " not in " << file;
  text.replace(at, from.size(), to);
  put(file, text);
}

// The double pendulum by hand (relative angle th2; uniform links of mass m, length l, inertia J
// about the centre, link 2's centre at c from its hinge): M, v, g of M q'' + v + g = tau.
struct Pendulum {
  double l = 0.3, m = 0.5, J = 0.00375, g = 9.81, c = 0.15;
  double th1 = 0.3, th2 = -0.2, w1 = 1.1, w2 = -0.4;
  double M11() const { return 2 * J + m * l * l / 4 + m * (l * l + c * c + 2 * l * c * std::cos(th2)); }
  double M12() const { return J + m * (c * c + l * c * std::cos(th2)); }
  double M22() const { return J + m * c * c; }
  double h() const { return m * l * c * std::sin(th2); }
  double v1() const { return -h() * (2 * w1 * w2 + w2 * w2); }
  double v2() const { return h() * w1 * w1; }
  double g1() const { return m * g * (l / 2 + l) * std::cos(th1) + m * g * c * std::cos(th1 + th2); }
  double g2() const { return m * g * c * std::cos(th1 + th2); }
};

const std::vector<std::string> eval_args = {"--q", "th1=0.3,th2=-0.2", "--qd", "th1=1.1,th2=-0.4",
                                            "--qdd", "th1=0.7,th2=0.2"};

// 1e-12 relative (a scale of at least 1e-3): the kernels against the hand formulas, in doubles.
void expect_close(double got, double want, const char* what) {
  EXPECT_NEAR(got, want, 1e-12 * std::max(std::abs(want), 1e-3)) << what;
}

void expect_pendulum(const json& j, const Pendulum& p) {
  expect_close(j["M"][0][0], p.M11(), "M11");
  expect_close(j["M"][0][1], p.M12(), "M12");
  expect_close(j["M"][1][0], p.M12(), "M21");
  expect_close(j["M"][1][1], p.M22(), "M22");
  expect_close(j["v"][0], p.v1(), "v1");
  expect_close(j["v"][1], p.v2(), "v2");
  expect_close(j["g"][0], p.g1(), "g1");
  expect_close(j["g"][1], p.g2(), "g2");
  expect_close(j["tau"]["tau1"], p.M11() * 0.7 + p.M12() * 0.2 + p.v1() + p.g1(), "tau1");
  expect_close(j["tau"]["tau2"], p.M12() * 0.7 + p.M22() * 0.2 + p.v2() + p.g2(), "tau2");
}

std::vector<std::string> with(std::vector<std::string> head, const std::vector<std::string>& tail) {
  head.insert(head.end(), tail.begin(), tail.end());
  return head;
}

TEST(CompiledDescription, APathIsTakenForADescription) {
  using mechgen::tools::is_description_path;
  EXPECT_FALSE(is_description_path("rr"));
  EXPECT_FALSE(is_description_path("five_bar_balanced"));
  EXPECT_TRUE(is_description_path("rr.yaml"));
  EXPECT_TRUE(is_description_path("rr.yml"));
  EXPECT_TRUE(is_description_path("./rr"));
  EXPECT_TRUE(is_description_path("/home/me/four_bar.txt"));
}

// info builds the module; eval and simulate find it: the module's file untouched, no build.
TEST(CompiledDescription, InfoEvalAndSimulateCompileOnce) {
  const Sandbox s;
  const std::string path = s.description.string();
  const RunResult info = s.mechsim({"--verbose", "info", path});
  ASSERT_EQ(info.exit_code, 0) << info.err;
  EXPECT_TRUE(says(info, "generating (" MECHGEN_PATH ") and compiling its kernels into")) << info.err;
  const json i = json::parse(info.out);
  EXPECT_EQ(i["mechanism"], "double_pendulum");
  EXPECT_EQ(i["coordinates"], json({"th1", "th2"}));
  EXPECT_EQ(i["parameters"]["J"], 0.00375);
  ASSERT_EQ(s.modules().size(), 1u);
  const fs::path module = s.modules()[0];
  const auto built = identity(module);

  const RunResult eval = s.mechsim(with({"--verbose", "eval", path}, eval_args));
  ASSERT_EQ(eval.exit_code, 0) << eval.err;
  EXPECT_TRUE(says(eval, "from the cache")) << eval.err;
  EXPECT_FALSE(says(eval, "generating")) << eval.err;
  expect_pendulum(json::parse(eval.out), Pendulum{});

  const RunResult sim = s.mechsim({"--verbose", "simulate", path, "--duration", "0.05"});
  ASSERT_EQ(sim.exit_code, 0) << sim.err;
  EXPECT_TRUE(says(sim, "from the cache")) << sim.err;
  EXPECT_FALSE(says(sim, "generating")) << sim.err;
  const json summary = json::parse(sim.out);
  EXPECT_EQ(summary["mechanism"], "double_pendulum");
  EXPECT_EQ(summary["steps"], 50);

  EXPECT_EQ(s.modules(), std::vector<fs::path>{module});
  EXPECT_EQ(identity(module), built);
  EXPECT_EQ(s.leftovers(), std::vector<std::string>{});
  // Without --verbose, nothing on stderr.
  const RunResult quiet = s.mechsim({"info", path});
  EXPECT_EQ(quiet.exit_code, 0);
  EXPECT_EQ(quiet.err, "");
}

// After an edit of a module's input: the next eval builds a second module, with the edit in it.
void expect_rebuilt(const Sandbox& s, const Pendulum& edited) {
  const RunResult eval = s.mechsim(with({"--verbose", "eval", s.description.string()}, eval_args));
  ASSERT_EQ(eval.exit_code, 0) << eval.err;
  EXPECT_TRUE(says(eval, "and compiling its kernels into")) << eval.err;
  expect_pendulum(json::parse(eval.out), edited);
  EXPECT_EQ(s.modules().size(), 2u);
}

TEST(CompiledDescription, AChangedDescriptionIsCompiledAgain) {
  const Sandbox s;
  ASSERT_EQ(s.mechsim({"info", s.description.string()}).exit_code, 0);
  replace_once(s.description, "m: 0.5,", "m: 0.8,");
  Pendulum p;
  p.m = 0.8;
  expect_rebuilt(s, p);
}

TEST(CompiledDescription, AChangedPartIsCompiledAgain) {
  const Sandbox s;
  ASSERT_EQ(s.mechsim({"info", s.description.string()}).exit_code, 0);
  replace_once(s.part, "link2: {frame: L2, mass: m, com: [l/2, 0]", "link2: {frame: L2, mass: m, com: [l/3, 0]");
  Pendulum p;
  p.c = 0.1;  // l/3
  expect_rebuilt(s, p);
}

// The same kernels as the built-in five-bar, compiled apart and loaded beside it (its symbols
// hidden: no clash with mechgen::five_bar in mechsim): the same numbers, 1e-12 relative (the
// built-in's optimisation level differs; the code and its order of operations do not).
TEST(CompiledDescription, TheFiveBarByPathIsTheBuiltIn) {
  const Sandbox s;
  const std::vector<std::string> state = {"--q", "th11=2.1,th21=1.0", "--qd", "th11=1,th21=-0.5",
                                          "--qdd", "th11=3,th21=2"};
  const RunResult by_path = s.mechsim(with({"eval", MECHGEN_SOURCE_DIR "/mechanisms/five_bar.yaml"}, state));
  const RunResult built_in = s.mechsim(with({"eval", "five_bar"}, state));
  ASSERT_EQ(by_path.exit_code, 0) << by_path.err;
  ASSERT_EQ(built_in.exit_code, 0) << built_in.err;
  const json a = json::parse(by_path.out), b = json::parse(built_in.out);
  const json flat_a = a.flatten(), flat_b = b.flatten();
  ASSERT_EQ(flat_a.size(), flat_b.size());
  for (auto it = flat_b.begin(); it != flat_b.end(); ++it) {
    ASSERT_TRUE(flat_a.contains(it.key())) << it.key();
    if (it->is_number())
      EXPECT_NEAR(flat_a[it.key()].get<double>(), it->get<double>(), 1e-12 * std::max(1.0, std::abs(it->get<double>())))
          << it.key();
    else
      EXPECT_EQ(flat_a[it.key()], *it) << it.key();
  }
  EXPECT_TRUE(a.contains("reactions"));
}

// A module in the cache made against another Model interface is refused at load, naming both.
TEST(CompiledDescription, AModuleOfAnotherRuntimeIsRefused) {
  const Sandbox s;
  ASSERT_EQ(s.mechsim({"info", s.description.string()}).exit_code, 0);
  ASSERT_EQ(s.modules().size(), 1u);
  put(s.root / "other.cpp",
      "extern \"C\" const char* mechgen_model_abi() { return \"mechgen 0.0.0 other\"; }\n"
      "extern \"C\" void* mechgen_make_model() { return nullptr; }\n");
  const RunResult cc = process_support::run(
      MECHGEN_TEST_CXX, {"-shared", "-fPIC", (s.root / "other.cpp").string(), "-o", s.modules()[0].string()});
  ASSERT_EQ(cc.exit_code, 0) << cc.err;
  expect_one_line_error(s.mechsim({"info", s.description.string()}),
                        "were built for the runtime 'mechgen 0.0.0 other', this mechsim is 'mechgen ");
}

TEST(CompiledDescription, AMissingCompilerIsOneLine) {
  const Sandbox s;
  for (const std::string compiler : {"/nonexistent/c++", "no-such-compiler-anywhere"}) {
    const RunResult r = s.mechsim({"info", s.description.string()}, "MECHGEN_CXX=" + compiler);
    expect_one_line_error(r, "mechsim: error: no C++ compiler to build the kernels of " + s.description.string());
    EXPECT_TRUE(says(r, compiler)) << r.err;
  }
  EXPECT_FALSE(fs::exists(s.cache));
}

// A compiler that fails: one line saying so and where its output is kept; no module.
TEST(CompiledDescription, ACompilerErrorIsOneLineWithTheLog) {
  const Sandbox s;
  const fs::path fake = s.root / "failing-c++";
  put(fake, "#!/bin/sh\necho 'module.cpp:3:1: error: this compiler always fails' >&2\nexit 1\n");
  fs::permissions(fake, fs::perms::owner_all);
  const RunResult r = s.mechsim({"info", s.description.string()}, "MECHGEN_CXX=" + quoted(fake.string()));
  expect_one_line_error(r, "mechsim: error: the C++ compiler " + fake.string() + " failed on the kernels of ");
  const auto at = r.err.find("its output is in ");
  ASSERT_NE(at, std::string::npos) << r.err;
  const fs::path log = r.err.substr(at + 17, r.err.size() - at - 18);
  EXPECT_EQ(log.parent_path(), s.cache);
  EXPECT_NE(slurp(log).find("this compiler always fails"), std::string::npos) << log;
  EXPECT_EQ(s.modules().size(), 0u);
  EXPECT_EQ(s.leftovers(), std::vector<std::string>{});
}

// SIGTERM to mechsim and its compiler (as Ctrl-C reaches a terminal's foreground job) during a
// build: mechsim ends by that signal, after removing its work folder; no module, no log.
TEST(CompiledDescription, AnInterruptedBuildLeavesNothing) {
  const Sandbox s;
  const fs::path fake = s.root / "slow-c++", started = s.root / "started";
  put(fake, "#!/bin/sh\ntouch " + quoted(started.string()) + "\nsleep 30\n");
  fs::permissions(fake, fs::perms::owner_all);
  const std::string script = "MECHGEN_CXX=" + quoted(fake.string()) + " MECHGEN_CACHE_DIR=" + quoted(s.cache.string()) +
                             " setsid " + quoted(MECHSIM_PATH) + " info " + quoted(s.description.string()) +
                             " & pid=$!; while [ ! -e " + quoted(started.string()) +
                             " ]; do sleep 0.05; done; kill -TERM -$pid; wait $pid; echo $?";
  const RunResult r = process_support::run("/bin/sh", {"-c", script}, "", 120);
  EXPECT_EQ(r.out, "143\n") << r.err;  // 128 + SIGTERM: ended by the signal, not by an error
  EXPECT_EQ(s.modules().size(), 0u);
  EXPECT_EQ(s.leftovers(), std::vector<std::string>{});
  for (const auto& e : fs::directory_iterator(s.cache)) ADD_FAILURE() << "left in the cache: " << e.path();
}

// A bad description, or a bad part: mechgen's own FILE:LINE:COL line, as mechgen prints it.
TEST(CompiledDescription, ABadDescriptionGivesMechgensLine) {
  const Sandbox s;
  replace_once(s.part, "inertia: J}\n  link2", "inertia: J, colour: red}\n  link2");
  const RunResult r = s.mechsim({"info", s.description.string()});
  const RunResult mechgen = process_support::run(MECHGEN_PATH, {s.description.string(), "-o", s.root.string()});
  ASSERT_EQ(mechgen.exit_code, 1);
  expect_one_line_error(r, s.part.string() + ":8:");
  EXPECT_EQ(r.err, mechgen.err);
  EXPECT_EQ(s.modules().size(), 0u);
  EXPECT_EQ(s.leftovers(), std::vector<std::string>{});

  const RunResult missing = s.mechsim({"info", (s.root / "none.yaml").string()});
  expect_one_line_error(missing, "mechsim: error: cannot read the description '" + (s.root / "none.yaml").string());
}

TEST(CompiledDescription, AnUnwritableCacheIsOneLine) {
  const Sandbox s;
  put(s.root / "a_file", "");
  const fs::path cache = s.root / "a_file/cache";
  const RunResult r = process_support::run(MECHSIM_PATH, {"info", s.description.string()},
                                           "MECHGEN_CACHE_DIR=" + quoted(cache.string()));
  expect_one_line_error(r, "mechsim: error: cannot write the cache of compiled descriptions '" + cache.string() + "'");
}

// Two calls at once on an empty cache: both succeed, one whole module, nothing half-written.
TEST(CompiledDescription, ConcurrentCallsLeaveOneWholeModule) {
  const Sandbox s;
  const std::string one = quoted(MECHSIM_PATH) + " info " + quoted(s.description.string());
  const std::string script = "export MECHGEN_CACHE_DIR=" + quoted(s.cache.string()) + "; " + one + " > " +
                             quoted((s.root / "a.json").string()) + " & " + one + " > " +
                             quoted((s.root / "b.json").string()) + " & wait";
  const RunResult r = process_support::run("/bin/sh", {"-c", script});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  for (const char* out : {"a.json", "b.json"})
    EXPECT_EQ(json::parse(slurp(s.root / out))["mechanism"], "double_pendulum") << out;
  EXPECT_EQ(s.modules().size(), 1u);
  EXPECT_EQ(s.leftovers(), std::vector<std::string>{});
  const RunResult again = s.mechsim({"--verbose", "info", s.description.string()});
  EXPECT_EQ(again.exit_code, 0) << again.err;
  EXPECT_TRUE(says(again, "from the cache")) << again.err;
}

}  // namespace
