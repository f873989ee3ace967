#include "app/outputs/markdown_html.h"

#include <cctype>

#include <algorithm>
#include <sstream>
#include <vector>

namespace imubench {

std::string htmlEscape(const std::string& s) {
  std::string o;
  for (char c : s) {
    if (c == '&')
      o += "&amp;";
    else if (c == '<')
      o += "&lt;";
    else if (c == '>')
      o += "&gt;";
    else if (c == '"')
      o += "&quot;";
    else
      o += c;
  }
  return o;
}

namespace {

// A link target the page may follow: relative (no scheme), #fragment, or http, https, mailto. A browser ignores ASCII
// whitespace and control characters inside a scheme and its case ("JaVa\tScRiPt:"), so they are ignored here too.
bool safeHref(const std::string& href) {
  std::string t;
  for (unsigned char c : href)
    if (c > 0x20 && c != 0x7F) t += static_cast<char>(std::tolower(c));
  const size_t colon = t.find(':');
  if (colon == std::string::npos) return true;
  const size_t cut = t.find_first_of("/?#");
  if (cut != std::string::npos && cut < colon) return true;  // the ':' is in a path, query or fragment: relative
  const std::string scheme = t.substr(0, colon);
  return scheme == "http" || scheme == "https" || scheme == "mailto";
}

// Inline Markdown: `code`, **bold**, [text](href); ![images](...) dropped; a link to another scheme is its text only.
std::string inlineMd(const std::string& s) {
  std::string o;
  for (size_t i = 0; i < s.size();) {
    if (s[i] == '`') {
      const size_t e = s.find('`', i + 1);
      if (e != std::string::npos) {
        o += "<code>" + htmlEscape(s.substr(i + 1, e - i - 1)) + "</code>";
        i = e + 1;
        continue;
      }
    }
    if (s.compare(i, 2, "**") == 0) {
      const size_t e = s.find("**", i + 2);
      if (e != std::string::npos) {
        o += "<strong>" + inlineMd(s.substr(i + 2, e - i - 2)) + "</strong>";
        i = e + 2;
        continue;
      }
    }
    const bool image = s[i] == '!' && i + 1 < s.size() && s[i + 1] == '[';
    if (s[i] == '[' || image) {
      const size_t b = s.find("](", i);
      const size_t e = b == std::string::npos ? b : s.find(')', b);
      if (e != std::string::npos) {
        const std::string href = s.substr(b + 2, e - b - 2);
        if (!image && safeHref(href))
          o += "<a href=\"" + htmlEscape(href) + "\">" + inlineMd(s.substr(i + 1, b - i - 1)) + "</a>";
        else if (!image)
          o += inlineMd(s.substr(i + 1, b - i - 1));
        i = e + 1;
        continue;
      }
    }
    o += htmlEscape(std::string(1, s[i]));
    ++i;
  }
  return o;
}

std::vector<std::string> cells(const std::string& line) {
  std::vector<std::string> c;
  std::string t = line;
  while (!t.empty() && (t.back() == ' ' || t.back() == '\r')) t.pop_back();
  if (!t.empty() && t.front() == '|') t.erase(0, 1);
  if (!t.empty() && t.back() == '|') t.pop_back();
  std::string cur;
  for (size_t i = 0; i < t.size(); ++i) {
    const char ch = t[i];
    if (ch == '\\' && i + 1 < t.size() && (t[i + 1] == '|' || t[i + 1] == '\\')) {  // an escaped | or \ (markdownCell)
      cur += t[++i];
    } else if (ch == '|') {
      c.push_back(cur);
      cur.clear();
    } else {
      cur += ch;
    }
  }
  c.push_back(cur);
  for (auto& x : c) {
    const size_t a = x.find_first_not_of(' '), b = x.find_last_not_of(' ');
    x = a == std::string::npos ? "" : x.substr(a, b - a + 1);
  }
  return c;
}


}  // namespace

std::string markdownToHtml(const std::string& md) {
  std::istringstream in(md);
  std::vector<std::string> lines;
  for (std::string l; std::getline(in, l);) lines.push_back(l);
  std::ostringstream o;
  std::string para;
  auto flush = [&] {
    if (!para.empty()) o << "<p>" << inlineMd(para) << "</p>\n";
    para.clear();
  };
  for (size_t i = 0; i < lines.size(); ++i) {
    const std::string& l = lines[i];
    if (l.rfind("```", 0) == 0) {
      flush();
      o << "<pre>";
      for (++i; i < lines.size() && lines[i].rfind("```", 0) != 0; ++i) o << htmlEscape(lines[i]) << "\n";
      o << "</pre>\n";
    } else if (l.rfind("#", 0) == 0) {
      flush();
      size_t n = l.find_first_not_of('#');
      const int level = static_cast<int>(std::min<size_t>(n, 4));
      o << "<h" << level << ">" << inlineMd(l.substr(std::min(l.size(), n + 1))) << "</h" << level << ">\n";
    } else if (l.rfind("|", 0) == 0) {
      flush();
      o << "<table>\n";
      bool head = i + 1 < lines.size() && lines[i + 1].rfind("|-", 0) == 0;
      for (; i < lines.size() && lines[i].rfind("|", 0) == 0; ++i) {
        if (lines[i].rfind("|-", 0) == 0) continue;
        o << "<tr>";
        for (const auto& c : cells(lines[i])) o << (head ? "<th>" : "<td>") << inlineMd(c) << (head ? "</th>" : "</td>");
        o << "</tr>\n";
        head = false;
      }
      --i;
      o << "</table>\n";
    } else if (l.rfind("- ", 0) == 0) {
      flush();
      o << "<ul>\n";
      for (; i < lines.size() && lines[i].rfind("- ", 0) == 0; ++i) o << "<li>" << inlineMd(lines[i].substr(2)) << "</li>\n";
      --i;
      o << "</ul>\n";
    } else if (l.find_first_not_of(" \t\r") == std::string::npos) {
      flush();
    } else if (l.rfind("![", 0) == 0) {
      flush();  // the PNGs: the page draws its own plots
    } else {
      para += (para.empty() ? "" : " ") + l;
    }
  }
  flush();
  return o.str();
}

std::string markdownCell(const std::string& text) {
  std::string o;
  for (char c : text) {
    if (c == '|' || c == '\\') o += '\\';
    o += c == '\n' || c == '\r' ? ' ' : c;
  }
  return o;
}

}  // namespace imubench
