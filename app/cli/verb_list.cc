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
#include "app/util/lang.h"

namespace fs = std::filesystem;

namespace imubench {

namespace {

int cmdList(const std::string& dir, const std::string& lang_arg) {
  // --lang, else the environment's (a scenario's own outputs.lang says how its run writes, not how this list reads).
  Lang lang = langFromEnvironment();
  if (!lang_arg.empty() && !parseLang(lang_arg, lang))
    throw ScenarioError("--lang " + lang_arg + ": expected en or fr");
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
      std::printf("%-26s %-12s %7s s  %s\n", f.filename().string().c_str(), setupName(s.setup),
                  number(lang, s.duration_s, 1).c_str(), scenarioDescription(s, lang).c_str());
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
  auto lang = std::make_shared<std::string>();
  CLI::App* list = app.add_subcommand("list", msgText("List the scenarios with their descriptions",
              "Lister les scénarios avec leur description"));
  list->add_option("--dir", *dir, msgText("Scenario folder",
              "Dossier des scénarios"));
  list->add_option("--lang", *lang, msgText("en or fr: the descriptions and numbers (default LC_ALL/LC_MESSAGES/LANG)",
              "en ou fr : les descriptions et les nombres (par défaut LC_ALL/LC_MESSAGES/LANG)"))
      ->check(CLI::IsMember({"en", "fr"}));
  return {list, [dir, lang] { return cmdList(*dir, *lang); }};
}

}  // namespace imubench
