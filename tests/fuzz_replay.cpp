// fuzz_replay.cpp — the committed fuzzer inputs (fuzz/regressions/) through the loader or the
// parser as mechgen is built, without libFuzzer: `fuzz_replay description|expression PATH...`,
// each PATH a file or a folder of inputs (its regular files, in name order). An input passes
// when it loads or is a positioned DescriptionError — the harnesses' own judgement, from
// fuzz/fuzz_targets.hpp —; another exception fails it (a crash or a hang fails the test).
// Exit 0 when every input passes, 1 otherwise, 2 on a bad command line or an unreadable input.
#include <algorithm>
#include <cstdint>
#include <exception>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <iterator>
#include <string>
#include <vector>

#include "fuzz_targets.hpp"

namespace fs = std::filesystem;
using mechgen::fuzz::Outcome;
using mechgen::fuzz::Result;

int main(int argc, char** argv) {
  const std::string harness = argc > 1 ? argv[1] : "";
  if (argc < 3 || (harness != "description" && harness != "expression")) {
    std::cerr << "usage: fuzz_replay description|expression PATH...\n";
    return 2;
  }
  std::vector<fs::path> inputs;
  for (int i = 2; i < argc; ++i) {
    const fs::path p = argv[i];
    std::error_code ec;
    if (fs::is_directory(p, ec)) {
      std::vector<fs::path> in_folder;
      for (const auto& e : fs::directory_iterator(p))
        if (e.is_regular_file()) in_folder.push_back(e.path());
      std::sort(in_folder.begin(), in_folder.end());
      inputs.insert(inputs.end(), in_folder.begin(), in_folder.end());
    } else if (fs::is_regular_file(p, ec)) {
      inputs.push_back(p);
    } else {
      std::cerr << "fuzz_replay: " << p.string() << ": no such file or folder\n";
      return 2;
    }
  }

  int failed = 0;
  for (const auto& path : inputs) {
    std::ifstream in(path, std::ios::binary);
    const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    if (!in.good() && !in.eof()) {
      std::cerr << "fuzz_replay: " << path.string() << ": cannot read\n";
      return 2;
    }
    // Named before it runs: a crash or a hang shows which input it was.
    std::cout << path.string() << " (" << bytes.size() << " bytes): " << std::flush;
    const auto* data = reinterpret_cast<const std::uint8_t*>(bytes.data());
    try {
      const Result r = harness == "description" ? mechgen::fuzz::run_description(data, bytes.size())
                                                : mechgen::fuzz::run_expression(data, bytes.size());
      switch (r.outcome) {
        case Outcome::accepted:
          std::cout << "ok, accepted\n";
          break;
        case Outcome::error:
          std::cout << "ok, " << r.message << "\n";
          break;
        case Outcome::unpositioned:
          std::cout << "FAILED: an error without a position: " << r.message << "\n";
          ++failed;
          break;
      }
    } catch (const std::exception& e) {
      std::cout << "FAILED: an exception other than DescriptionError: " << e.what() << "\n";
      ++failed;
    } catch (...) {
      std::cout << "FAILED: an exception other than DescriptionError (not a std::exception)\n";
      ++failed;
    }
  }
  std::cout << inputs.size() << " " << harness << " input" << (inputs.size() == 1 ? "" : "s")
            << ", " << failed << " failed\n";
  return failed == 0 ? 0 : 1;
}
