// imubench resolve: a scenario checked and printed with every default filled in, as a run's scenario.yaml.
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "app/cli/verbs.h"
#include "app/config/scenario.h"

namespace imubench {

namespace {

struct ResolveArgs {
  std::string file;
  std::vector<std::string> sets;
  std::string estimators;
};

}  // namespace

Verb addResolveVerb(CLI::App& app) {
  auto a = std::make_shared<ResolveArgs>();
  CLI::App* resolve = app.add_subcommand("resolve", "Check a scenario and print it resolved (every default filled in), as a run's scenario.yaml");
  resolve->add_option("scenario", a->file, "Scenario file")->required();
  resolve->add_option("--set", a->sets, "As run's --set");
  resolve->add_option("--estimators", a->estimators, "As run's --estimators")->check(estimatorList());
  return {resolve, [a] {
            std::fputs(toYaml(loadScenario(a->file, a->sets, a->estimators)).c_str(), stdout);
            return 0;
          }};
}

}  // namespace imubench
