// imubench schema: every scenario key (type, range, default, what it does) as a Markdown table.
#include <cstdio>

#include "app/cli/cli_lang.h"
#include "app/cli/verbs.h"
#include "app/util/lang.h"
#include "app/config/scenario.h"

namespace imubench {

Verb addSchemaVerb(CLI::App& app) {
  CLI::App* schema = app.add_subcommand("schema", msgText("Print every scenario key (type, range, default, what it does) as a Markdown table",
                                                          "Afficher chaque clé de scénario (type, domaine, valeur par défaut, rôle) en tableau Markdown"));
  addMessageLangOption(schema);
  return {schema, [] {
            std::fputs(schemaMarkdown().c_str(), stdout);
            return 0;
          }};
}

}  // namespace imubench
