#include "app/util/lang.h"

#include <atomic>
#include <cmath>
#include <cstdio>
#include <cstdlib>

namespace imubench {

const char* langName(Lang lang) { return lang == Lang::fr ? "fr" : "en"; }

bool parseLang(const std::string& text, Lang& out) {
  if (text == "en") out = Lang::en;
  else if (text == "fr") out = Lang::fr;
  else return false;
  return true;
}

Lang langFromEnvironment() {
  for (const char* var : {"LC_ALL", "LC_MESSAGES", "LANG"}) {
    const char* v = std::getenv(var);
    if (v == nullptr || *v == '\0') continue;
    return (v[0] == 'f' && v[1] == 'r') ? Lang::fr : Lang::en;
  }
  return Lang::en;
}

namespace {
// -1: not set yet (the environment decides on first use). Atomic: the sweep's threads read it.
std::atomic<int> message_lang{-1};
}  // namespace

Lang messageLang() {
  int v = message_lang.load(std::memory_order_relaxed);
  if (v < 0) {
    v = static_cast<int>(langFromEnvironment());
    message_lang.store(v, std::memory_order_relaxed);
  }
  return static_cast<Lang>(v);
}

void setMessageLang(Lang lang) { message_lang.store(static_cast<int>(lang), std::memory_order_relaxed); }

std::string number(Lang lang, double value, int decimals) {
  if (!std::isfinite(value)) return "\xE2\x80\x94";  // an em dash
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", decimals < 0 ? 0 : decimals, value);
  std::string s = buf;
  if (s == "-0" || (s.size() > 2 && s.compare(0, 2, "-0") == 0 && s.find_first_not_of("-0.") == std::string::npos))
    s.erase(0, 1);  // no "-0.00"
  if (lang == Lang::fr)
    for (char& ch : s)
      if (ch == '.') ch = ',';
  return s;
}

std::string significant(Lang lang, double value, int digits) {
  if (!std::isfinite(value)) return "\xE2\x80\x94";
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*g", digits < 1 ? 1 : digits, value);
  std::string s = buf;
  if (lang == Lang::fr)
    for (char& ch : s)
      if (ch == '.') ch = ',';
  return s;
}

}  // namespace imubench
