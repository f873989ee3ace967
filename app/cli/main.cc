// imubench: the command-line interface. Verbs (one file each, app/cli/verb_*.cc): run, replay, score, simreal, bench,
// sweep, report-all, grade, worksheet, resolve, schema, list.
// Exit codes: 0 done, 2 bad input (scenario, --set, output directory, usage), 1 a failure inside the run, 128 + signal
// when stopped by SIGINT/SIGTERM.
#include <CLI/CLI.hpp>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

#include "app/cli/verbs.h"
#include "app/config/scenario.h"
#include "app/verbs/replay.h"
#include "app/util/run_dir.h"
#include "sim/world.h"

using namespace imubench;

// Exit code and message when something stopped the command: our own stop flag decides, whatever the failure it caused
// (a child killed by the same Ctrl-C, a pipe read interrupted).
int failure(int code, const char* what) {
  if (stopRequested()) {
    std::fprintf(stderr, "imubench: stopped by signal %d; no run directory was written\n", stopSignal());
    return 128 + stopSignal();
  }
  std::fprintf(stderr, "imubench: %s%s\n", code == 1 ? "error: " : "", what);
  return code;
}

// Everything printed reached stdout (a full disk or /dev/full is an error, not a silent loss).
int flushed(int rc) {
  if (std::fflush(stdout) != 0 || std::ferror(stdout)) {
    std::fprintf(stderr, "imubench: stdout: write error: %s\n", std::strerror(errno));
    return rc ? rc : 1;
  }
  return rc;
}

int main(int argc, char** argv) {
  CLI::App app{"imubench: a physics-simulated virtual LSM6DS3 testbench for the inertial-sensor course"};
  app.require_subcommand(1);
  const std::vector<Verb> verbs = {addRunVerb(app),    addReplayVerb(app),    addScoreVerb(app),   addSimRealVerb(app),
                                   addBenchVerb(app),  addSweepVerb(app),     addReportAllVerb(app), addGradeVerb(app),
                                   addWorksheetVerb(app),
                                   addResolveVerb(app), addSchemaVerb(app), addListVerb(app)};
  if (argc > 1 && argv[1][0] != '-') {
    bool known = false;
    std::string names;
    for (const Verb& v : verbs) {
      known |= v.cmd->get_name() == argv[1];
      names += (names.empty() ? "" : ", ") + v.cmd->get_name();
    }
    if (!known) {
      std::fprintf(stderr, "imubench: unknown verb '%s' (expected one of: %s; see --help)\n", argv[1], names.c_str());
      return 2;
    }
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    if (e.get_exit_code() == 0) return app.exit(e);  // --help
    std::fprintf(stderr, "imubench: %s (see --help)\n", e.what());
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
    return failure(1, "interrupted");
  } catch (const std::exception& e) {
    return failure(1, e.what());
  }
  return 0;
}
