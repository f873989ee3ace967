// The CLI's verbs, one file each (app/cli/verb_*.cc): addXxxVerb declares the verb's subcommand, options and help on
// app, bound to the verb's own state, and returns it with the code that runs it after a successful parse. run() returns
// the exit code and throws the app's errors (main turns them into messages and exit codes).
#pragma once

#include <CLI/CLI.hpp>

#include <functional>
#include <string>

namespace imubench {

struct Verb {
  CLI::App* cmd = nullptr;
  std::function<int()> run;
};

// The verbs in the order --help lists them.
Verb addRunVerb(CLI::App& app);
Verb addReplayVerb(CLI::App& app);
Verb addScoreVerb(CLI::App& app);
Verb addSimRealVerb(CLI::App& app);
Verb addBenchVerb(CLI::App& app);
Verb addSweepVerb(CLI::App& app);
Verb addReportAllVerb(CLI::App& app);
Verb addGradeVerb(CLI::App& app);
Verb addWorksheetVerb(CLI::App& app);
Verb addCampaignVerb(CLI::App& app);
Verb addLiveVerb(CLI::App& app);
Verb addResolveVerb(CLI::App& app);
Verb addSchemaVerb(CLI::App& app);
Verb addListVerb(CLI::App& app);

// An option's check: a finite number (parseNumber's rules), named NUMBER in --help.
CLI::Validator finiteNumber();
// --estimators' check: at least one name (an empty list is an error, not "every estimator").
CLI::Validator estimatorList();

}  // namespace imubench
