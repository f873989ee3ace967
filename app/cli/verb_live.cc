// imubench live: move the rig by hand in a browser while the firmware (or your sketch) runs (docs/live.md).
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "app/cli/verbs.h"
#include "app/config/scenario.h"
#include "app/pipeline/simulate.h"
#include "app/util/lang.h"
#include "app/verbs/live.h"

namespace imubench {

namespace {

struct LiveArgs {
  std::string file, sketch, out, lang, listen = "127.0.0.1", estimators;
  std::vector<std::string> sets;
  int port = 8765;
  bool no_browser = false, no_view = false;
};

std::string utcName() {
  const std::time_t now = std::time(nullptr);
  std::tm tm{};
  gmtime_r(&now, &tm);
  char b[40];
  std::strftime(b, sizeof(b), "runs/live-%Y%m%dT%H%M%SZ", &tm);
  return b;
}

int cmdLive(const LiveArgs& a) {
  std::vector<std::string> sets = a.sets;
  if (!a.lang.empty()) sets.push_back("outputs.lang=" + a.lang);
  if (!a.sketch.empty()) sets.push_back(sketchSet(a.sketch));
  const std::string file = a.file.empty() ? imubenchHome() + "/scenarios/live/rig.yaml" : a.file;
  const Scenario s = loadScenario(file, sets, a.estimators);
  LiveOptions o;
  o.out_dir = a.out.empty() ? utcName() : a.out;
  // The recordings' folder, made and tried now: a folder that cannot be written is said before the lab starts, not
  // at the first recording's stop.
  {
    std::error_code ec;
    std::filesystem::create_directories(o.out_dir, ec);
    const std::string probe = o.out_dir + "/.imubench-live-probe";
    std::FILE* f = ec ? nullptr : std::fopen(probe.c_str(), "w");
    if (!f)
      throw ScenarioError("--out " + o.out_dir +
                          msgText(": cannot write the recordings there", " : impossible d'y écrire les enregistrements") +
                          (ec ? " (" + ec.message() + ")" : std::string()));
    std::fclose(f);
    std::remove(probe.c_str());
  }
  o.render = !a.no_view;
  LiveLab lab(s, o);
  LiveServerOptions so;
  so.listen = a.listen;
  so.port = a.port;
  so.browser = !a.no_browser;
  return serveLive(lab, so);
}

}  // namespace

Verb addLiveVerb(CLI::App& app) {
  auto a = std::make_shared<LiveArgs>();
  CLI::App* live = app.add_subcommand(
      "live", msgText("Move the rig by hand in your browser while the firmware or your sketch runs (the live lab)",
                      "Déplacer le banc à la main dans le navigateur pendant que le firmware ou votre programme tourne "
                      "(le labo en direct)"));
  live->add_option("scenario", a->file,
                   msgText("Scenario whose setup, chip and firmware run (default scenarios/live/rig.yaml); its motion is "
                           "yours",
                           "Scénario dont le montage, la puce et le firmware tournent (par défaut scenarios/live/rig.yaml) ; "
                           "son mouvement, c'est vous"));
  live->add_option("--sketch", a->sketch,
                   msgText("Run your own Arduino sketch (.ino or sketch folder) on the emulated Uno",
                           "Faire tourner votre propre programme Arduino (.ino ou dossier du programme) sur l'Uno émulé"));
  live->add_option("--port", a->port, msgText("TCP port (default 8765; 0: any free port)",
                                              "Port TCP (par défaut 8765 ; 0 : un port libre quelconque)"))
      ->check(CLI::Range(0, 65535));
  live->add_option("--listen", a->listen,
                   msgText("Address to listen on (default 127.0.0.1, this machine only; another address requires the "
                           "random token the printed URL carries)",
                           "Adresse d'écoute (par défaut 127.0.0.1, cette machine seule ; une autre adresse demande le "
                           "jeton aléatoire que porte l'URL affichée)"));
  live->add_option("--out", a->out, msgText("Folder of the recordings (default runs/live-<UTC timestamp>)",
                                            "Dossier des enregistrements (par défaut runs/live-<horodatage UTC>)"));
  live->add_option("--set", a->sets, msgText("Override a scenario key: key.path=value",
                                             "Remplace une clé du scénario : chemin.de.la.clé=valeur"));
  live->add_option("--estimators", a->estimators, msgText("Comma-separated estimators to run (default: the scenario's)",
                                                          "Estimateurs à faire tourner, séparés par des virgules (par "
                                                          "défaut : ceux du scénario)"))
      ->check(estimatorList());
  live->add_flag("--no-browser", a->no_browser, msgText("Do not open a browser (print the URL only)",
                                                        "Ne pas ouvrir de navigateur (afficher l'URL seulement)"));
  live->add_flag("--no-view", a->no_view, msgText("No 3-D view (no GL context is made)",
                                                  "Sans la vue 3D (aucun contexte GL n'est créé)"));
  live->add_option("--lang", a->lang, msgText("en or fr: the page, the recordings and the messages (default the "
                                              "scenario's, else LC_ALL/LC_MESSAGES/LANG)",
                                              "en ou fr : la page, les enregistrements et les messages (par défaut celle "
                                              "du scénario, sinon LC_ALL/LC_MESSAGES/LANG)"))
      ->check(CLI::IsMember({"en", "fr"}));
  return {live, [a] { return cmdLive(*a); }};
}

}  // namespace imubench
