// imubench list: the scenarios of a folder with their setup, duration and description (an invalid one says why).
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "app/cli/verbs.h"
#include "app/config/scenario.h"
#include "app/pipeline/simulate.h"

namespace fs = std::filesystem;

namespace imubench {

namespace {

int cmdList(const std::string& dir) {
  std::vector<fs::path> files;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(dir, ec))
    if (e.path().extension() == ".yaml") files.push_back(e.path());
  if (ec) {
    std::fprintf(stderr, "imubench: %s: cannot list scenarios: %s\n", dir.c_str(), ec.message().c_str());
    return 2;
  }
  std::sort(files.begin(), files.end());
  int bad = 0;
  for (const auto& f : files) {
    try {
      const Scenario s = loadScenario(f.string());
      std::printf("%-26s %-12s %7.1f s  %s\n", f.filename().string().c_str(), setupName(s.setup), s.duration_s,
                  s.description.c_str());
    } catch (const ScenarioError& e) {
      std::printf("%-26s INVALID: %s\n", f.filename().string().c_str(), e.what());
      ++bad;
    }
  }
  return bad ? 2 : 0;
}

}  // namespace

Verb addListVerb(CLI::App& app) {
  auto dir = std::make_shared<std::string>(imubenchHome() + "/scenarios");
  CLI::App* list = app.add_subcommand("list", "List the scenarios with their descriptions");
  list->add_option("--dir", *dir, "Scenario folder");
  return {list, [dir] { return cmdList(*dir); }};
}

}  // namespace imubench
