// imubench resolve: a scenario checked and printed with every default filled in, as a run's scenario.yaml.
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "app/cli/cli_lang.h"
#include "app/cli/verbs.h"
#include "app/util/lang.h"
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
  CLI::App* resolve = app.add_subcommand("resolve", msgText("Check a scenario and print it resolved (every default filled in), as a run's scenario.yaml",
                                                            "Vérifier un scénario et l'afficher résolu (toutes les valeurs par défaut remplies), comme le scenario.yaml d'une simulation"));
  resolve->add_option("scenario", a->file, msgText("Scenario file", "Fichier de scénario"))->required();
  resolve->add_option("--set", a->sets, msgText("As run's --set", "Comme --set de run"));
  resolve->add_option("--estimators", a->estimators, msgText("As run's --estimators",
                                                             "Comme --estimators de run"))->check(estimatorList());
  addMessageLangOption(resolve);
  return {resolve, [a] {
            std::fputs(toYaml(loadScenario(a->file, a->sets, a->estimators)).c_str(), stdout);
            return 0;
          }};
}

}  // namespace imubench
