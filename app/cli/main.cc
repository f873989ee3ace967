// imubench: the command-line interface. Verbs (one file each, app/cli/verb_*.cc): run, replay, score, simreal, bench,
// sweep, report-all, grade, worksheet, campaign, resolve, schema, list.
// Exit codes: 0 done, 2 bad input (scenario, --set, output directory, usage), 1 a failure inside the run, 128 + signal
// when stopped by SIGINT/SIGTERM.
#include <CLI/CLI.hpp>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

#include "app/cli/cli_lang.h"
#include "app/cli/verbs.h"
#include "app/config/scenario.h"
#include "app/verbs/replay.h"
#include "app/util/lang.h"
#include "app/util/run_dir.h"
#include "sim/world.h"

using namespace imubench;

// Exit code and message when something stopped the command: our own stop flag decides, whatever the failure it caused
// (a child killed by the same Ctrl-C, a pipe read interrupted).
int failure(int code, const char* what) {
  if (stopRequested()) {
    std::fprintf(stderr, msgText("imubench: stopped by signal %d; no run directory was written\n",
                                 "imubench : arrêté par le signal %d ; aucun dossier de résultats n'a été écrit\n"),
                 stopSignal());
    return 128 + stopSignal();
  }
  std::fprintf(stderr, msgText("imubench: %s%s\n", "imubench : %s%s\n"), code == 1 ? msgText("error: ", "erreur : ") : "",
               what);
  return code;
}

// Everything printed reached stdout (a full disk or /dev/full is an error, not a silent loss).
int flushed(int rc) {
  if (std::fflush(stdout) != 0 || std::ferror(stdout)) {
    std::fprintf(stderr, msgText("imubench: stdout: write error: %s\n", "imubench : sortie standard : erreur d'écriture : %s\n"),
                 std::strerror(errno));
    return rc ? rc : 1;
  }
  return rc;
}

// The messages' language (messageLang): the command line's --lang X or --lang=X, wherever it is (every verb that
// writes for a person has the option); a value that is not en or fr is left to the verb's own check.
void setMessageLangFromArgs(int argc, char** argv) {
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--") break;
    Lang l;
    if (a == "--lang" && i + 1 < argc && parseLang(argv[i + 1], l)) setMessageLang(l);
    else if (a.rfind("--lang=", 0) == 0 && parseLang(a.substr(7), l)) setMessageLang(l);
  }
}

int main(int argc, char** argv) {
  setMessageLangFromArgs(argc, argv);
  CLI::App app{msgText("imubench: a physics-simulated virtual LSM6DS3 testbench for the inertial-sensor course",
                        "imubench : un banc d'essai virtuel du LSM6DS3, simulé par la physique, pour le cours sur les "
                        "centrales inertielles")};
  app.require_subcommand(1);
  localiseApp(app);
  const std::vector<Verb> verbs = {addRunVerb(app),    addReplayVerb(app),    addScoreVerb(app),   addSimRealVerb(app),
                                   addBenchVerb(app),  addSweepVerb(app),     addReportAllVerb(app), addGradeVerb(app),
                                   addWorksheetVerb(app), addCampaignVerb(app), addLiveVerb(app),
                                   addResolveVerb(app), addSchemaVerb(app), addListVerb(app)};
  localiseVerbs(app);
  if (argc > 1 && argv[1][0] != '-') {
    bool known = false;
    std::string names;
    for (const Verb& v : verbs) {
      known |= v.cmd->get_name() == argv[1];
      names += (names.empty() ? "" : ", ") + v.cmd->get_name();
    }
    if (!known) {
      std::fprintf(stderr,
                   msgText("imubench: unknown verb '%s' (expected one of: %s; see --help)\n",
                           "imubench : verbe inconnu « %s » (verbes possibles : %s ; voir --help)\n"),
                   argv[1], names.c_str());
      return 2;
    }
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    if (e.get_exit_code() == 0) return app.exit(e);  // --help
    std::fprintf(stderr, msgText("imubench: %s (see --help)\n", "imubench : %s (voir --help)\n"), parseErrorText(e).c_str());
    return 2;
  }

  installStopSignals();
  try {
    for (const Verb& v : verbs)
      if (*v.cmd) return flushed(v.run());
  } catch (const ScenarioError& e) {
    return failure(2, e.what());
  } catch (const ModelError& e) {
    return failure(2, e.what());
  } catch (const ReplayError& e) {
    return failure(2, e.what());
  } catch (const OutputError& e) {
    return failure(2, e.what());
  } catch (const Interrupted&) {
    return failure(1, msgText("interrupted", "interrompu"));
  } catch (const std::exception& e) {
    return failure(1, e.what());
  }
  return 0;
}
