// The command line in the messages' language (messageLang(), app/util/lang.h): --help's labels, group and type names,
// and CLI11's parse errors. The verbs' own descriptions are written in both languages where they are declared
// (msgText); this file holds what CLI11 itself says.
#pragma once

#include <CLI/CLI.hpp>

#include <string>

namespace imubench {

// Before the verbs are added (subcommands copy these from the app): the help flag, the "Options" group, the labels
// ("Usage", "REQUIRED", "TEXT", ...) and, under French, a formatter that also words the validators' type descriptions.
void localiseApp(CLI::App& app);
// After the verbs are added: their group ("Subcommands").
void localiseVerbs(CLI::App& app);
// --lang on a verb that writes nothing in a language (score, simreal, bench, resolve, schema): en or fr, the messages'
// language (main reads it before parsing, see messageLang).
void addMessageLangOption(CLI::App* verb);
// A parse error as the person reads it: CLI11's English message, or its French wording under French (the option
// names and values unchanged). A message this file does not know stays as CLI11 wrote it.
std::string parseErrorText(const CLI::ParseError& e);

}  // namespace imubench
