// The language of what a person reads (report, HUD, plot titles and axes, course tables, the run's printed summary,
// --help, warnings and error messages): English or French, the course's language. CSV files never change with the
// language (point decimals, comma-separated, the column names of docs/outputs.md).
// Two languages are at work: a run's (Scenario::lang: outputs.lang, --lang, else the environment) for what the run
// writes, and the messages' (messageLang(): --lang on the command line, else the environment) for what the program says
// at the terminal before and around a run - an error in a scenario file is said before that file's outputs.lang is
// known. An error keeps its place exactly as in English ("FILE:LINE:COL: key 'a.b': ..."); only the words change.
//
// One mechanism: every string a person reads is written at its point of use in both languages, tr(lang, "Roll", "Roulis"),
// so the two never drift apart and a new output cannot forget one. Numbers go through number(): a decimal comma under fr.
#pragma once

#include <string>

namespace imubench {

enum class Lang { en, fr };

// "en" or "fr".
const char* langName(Lang lang);
// Parses "en" / "fr"; false for anything else.
bool parseLang(const std::string& text, Lang& out);
// The default when neither --lang nor outputs.lang says: the first of LC_ALL, LC_MESSAGES, LANG that is set and not
// empty; French if it starts with "fr" (fr_FR.UTF-8, fr_CA, fr), English otherwise (C, POSIX, en_US.UTF-8, unset).
Lang langFromEnvironment();

inline const char* tr(Lang lang, const char* en, const char* fr) { return lang == Lang::fr ? fr : en; }

// The messages' language: what main set from the command line's --lang, else langFromEnvironment().
Lang messageLang();
// main, once, before the command line is parsed (tests may call it too).
void setMessageLang(Lang lang);
// tr in the messages' language: every error, warning and --help text.
inline const char* msgText(const char* en, const char* fr) { return tr(messageLang(), en, fr); }

// `value` with `decimals` digits after the separator: "36.00" (en) or "36,00" (fr); "nan"/"inf" as "—" (not a number
// a person can use).
std::string number(Lang lang, double value, int decimals);
// `value` to `digits` significant digits as printf's %g writes it ("0.25", "3", "1e+03"), the decimal comma under fr.
std::string significant(Lang lang, double value, int digits);

}  // namespace imubench
