// imubench schema: every scenario key (type, range, default, what it does) as a Markdown table.
#include <cstdio>

#include "app/cli/verbs.h"
#include "app/config/scenario.h"

namespace imubench {

Verb addSchemaVerb(CLI::App& app) {
  CLI::App* schema = app.add_subcommand("schema", "Print every scenario key (type, range, default, what it does) as a Markdown table");
  return {schema, [] {
            std::fputs(schemaMarkdown().c_str(), stdout);
            return 0;
          }};
}

}  // namespace imubench
