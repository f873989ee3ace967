// imubench bench: the registration of the verb; the figures themselves are in bench.cc and pil_bench.cc.
#include <filesystem>
#include <memory>
#include <string>

#include "app/cli/bench.h"
#include "app/cli/cli_lang.h"
#include "app/cli/verbs.h"
#include "app/util/lang.h"
#include "app/config/scenario.h"

namespace imubench {

CLI::Validator finiteNumber() {
  return CLI::Validator(
      [](std::string& v) {
        double x = 0;
        return parseNumber(v, x) == NumberParse::Ok ? std::string() : msgText("expected a finite number, got '", "un nombre fini est attendu, pas « ") + v +
                                                                       msgText("'", " »");
      },
      "NUMBER");
}

CLI::Validator estimatorList() {
  return CLI::Validator(
      [](std::string& v) {
        return v.find_first_not_of(" \t,") == std::string::npos
                   ? std::string(msgText("an empty list of estimators (expected names separated by commas)",
                                         "une liste d'estimateurs vide (des noms séparés par des virgules sont attendus)"))
                   : std::string();
      },
      "LIST");
}

namespace {

struct BenchArgs {
  std::string json;
  double long_s = 3600;
  std::string only;  // issue 16
};

}  // namespace

Verb addBenchVerb(CLI::App& app) {
  auto a = std::make_shared<BenchArgs>();
  CLI::App* bench = app.add_subcommand("bench", msgText("Performance: AVR cycles (simavr), host ns/update, pipeline, memory, render",
                                                        "Performances : cycles AVR (simavr), ns par mise à jour sur l'hôte, chaîne complète, mémoire, rendu"));
  bench->add_option("--json", a->json, msgText("Also write the figures as JSON", "Écrit aussi les mesures en JSON"));
  bench->add_option("--long-s", a->long_s, msgText("Duration of the flat-memory run (0: skip it)",
                                                   "Durée de la simulation longue qui vérifie que la mémoire reste stable (0 : sans elle)"))->check(CLI::Range(0.0, 86400.0));
  bench->add_option("--only", a->only, msgText("Only this section: end_to_end, sketch or launcher",
                                               "Seulement cette partie : end_to_end, sketch ou launcher"))
      ->check(CLI::IsMember({"end_to_end", "sketch", "launcher"}));
  bench->get_option("--long-s")->check(finiteNumber());
  addMessageLangOption(bench);
  return {bench, [a] {
            return runBench(a->json, a->long_s, std::filesystem::read_symlink("/proc/self/exe").string(), a->only);
          }};
}

}  // namespace imubench
