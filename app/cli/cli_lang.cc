#include "app/cli/cli_lang.h"

#include <cstdio>
#include <cstdlib>
#include <memory>
#include <regex>

#include "app/util/lang.h"

namespace imubench {

namespace {

// CLI11's words in --help, as French labels (Formatter::get_label looks every one of them up).
const std::pair<const char*, const char*> kLabels[] = {
    {"Usage", "Utilisation "},   {"OPTIONS", "OPTIONS"}, {"SUBCOMMAND", "VERBE"},    {"SUBCOMMANDS", "VERBES"},
    {"Positionals", "Arguments "}, {"REQUIRED", "OBLIGATOIRE"}, {"Env", "Variable"}, {"Needs", "Nécessite"},
    {"Excludes", "Exclut"},     {"TEXT", "TEXTE"},      {"INT", "ENTIER"},          {"UINT", "ENTIER"},
    {"FLOAT", "RÉEL"},          {"NUMBER", "NOMBRE"},   {"LIST", "LISTE"},
};

// Under French, an option's type text with its validators' descriptions ("FLOAT:FLOAT in [0.1 - 100000]",
// "TEXT:{a,b}") in French words; the rest of the help is CLI11's own formatting.
class FrenchFormatter : public CLI::Formatter {
 public:
  std::string make_option_opts(const CLI::Option* opt) const override {
    std::string s = CLI::Formatter::make_option_opts(opt);
    static const std::regex in_range(R"( in \[)");
    s = std::regex_replace(s, in_range, " dans [");
    for (const auto& [en, fr] : kLabels) {
      const std::regex word(std::string(R"(\b)") + en + R"(\b)");
      s = std::regex_replace(s, word, fr);
    }
    return s;
  }
};

// "0.100000" -> "0,1", "100000.000000" -> "100000": the shortest text of the number, with a decimal comma.
std::string bound(const std::string& text) {
  char* end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  if (end == text.c_str() || *end != '\0') return text;
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.15g", v);
  std::string s = buf;
  for (char& c : s)
    if (c == '.') c = ',';
  return s;
}

}  // namespace

void localiseApp(CLI::App& app) {
  // French puts a space before the colon CLI11 adds after a group name.
  app.option_defaults()->group(msgText("Options", "Options "));
  app.set_help_flag("-h,--help", msgText("Print this help message and exit", "Afficher cette aide et quitter"));
  if (messageLang() != Lang::fr) return;
  auto f = std::make_shared<FrenchFormatter>();
  for (const auto& [en, fr] : kLabels) f->label(en, fr);
  app.formatter(f);
}

void localiseVerbs(CLI::App& app) {
  for (CLI::App* sub : app.get_subcommands([](CLI::App*) { return true; }))
  {
    sub->group(msgText("Subcommands", "Verbes "));
    // A verb's help flag is made from the app's before the verb takes the app's option defaults.
    if (CLI::Option* help = sub->get_help_ptr()) help->group(msgText("Options", "Options "));
  }
}

void addMessageLangOption(CLI::App* verb) {
  auto lang = std::make_shared<std::string>();
  verb->add_option_function<std::string>("--lang", [lang](const std::string& v) { *lang = v; },
                                         msgText("en or fr: the messages (default LC_ALL/LC_MESSAGES/LANG)",
                                                 "en ou fr : la langue des messages (par défaut LC_ALL/LC_MESSAGES/LANG)"))
      ->check(CLI::IsMember({"en", "fr"}));
}

std::string parseErrorText(const CLI::ParseError& e) {
  const std::string m = e.what();
  if (messageLang() != Lang::fr) return m;
  struct Rule {
    std::regex en;
    const char* fr;
  };
  static const Rule rules[] = {
      {std::regex(R"(^Requires at least (\d+) subcommands?$)"), "un verbe est attendu (run, list, ...)"},
      {std::regex(R"(^A subcommand is required$)"), "un verbe est attendu (run, list, ...)"},
      {std::regex(R"(^(.+) is required$)"), "$1 est obligatoire"},
      {std::regex(R"(^The following arguments were not expected: (.*)$)"), "arguments inattendus : $1"},
      {std::regex(R"(^The following argument was not expected: (.*)$)"), "argument inattendu : $1"},
      {std::regex(R"(^(.+): (.*) not in (\{.*\})$)"), "$1 : « $2 » n'est pas l'une des valeurs $3"},
      {std::regex(R"(^(.+): \d+ required .* missing$)"), "$1 : il manque sa valeur"},
      {std::regex(R"(^Could not convert: (.+) = (.*)$)"), "$1 : impossible de convertir « $2 »"},
      {std::regex(R"(^(.+): At least (\d+) required but received (\d+)$)"), "$1 : au moins $2 valeurs attendues, $3 reçues"},
      {std::regex(R"(^(.+): At Most (\d+) required but received (\d+)$)"), "$1 : au plus $2 valeurs attendues, $3 reçues"},
      {std::regex(R"(^Expected exactly (\d+) arguments to (.+), got (\d+)$)"), "$2 : exactement $1 valeurs attendues, $3 reçues"},
      {std::regex(R"(^(.+) requires (.+)$)"), "$1 nécessite $2"},
      {std::regex(R"(^(.+) excludes (.+)$)"), "$1 exclut $2"},
      // Our own validators' messages are already French (msgText): only the colon after the option name.
      {std::regex(R"(^(--?[A-Za-z][-A-Za-z]*): (.*)$)"), "$1 : $2"},
  };
  // CLI::Range prints its bounds with std::to_string ("0.100000"): as a French reader writes them ("0,1").
  static const std::regex range(R"(^(.+): Value (.*) not in range (\S+) to (\S+)$)");
  std::smatch g;
  if (std::regex_match(m, g, range))
    return g[1].str() + " : la valeur « " + g[2].str() + " » n'est pas comprise entre " + bound(g[3].str()) + " et " +
           bound(g[4].str());
  for (const Rule& r : rules)
    if (std::regex_match(m, r.en)) return std::regex_replace(m, r.en, r.fr);
  return m;
}

}  // namespace imubench
