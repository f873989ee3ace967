// Markdown to HTML for the pages (report.html, index.html): what report.md writes, nothing more.
#pragma once

#include <string>

namespace imubench {

// Text as HTML: & < > " escaped.
std::string htmlEscape(const std::string& s);
// A path segment as a URL (a student's folder in a page's link): every byte outside RFC 3986's unreserved set
// percent-encoded.
std::string urlSegment(const std::string& s);

// Markdown as report.md writes it (headings, paragraphs, lists, tables, code blocks, `code`, **bold**, links; images are
// left out: the page draws its own plots) as HTML. Any Markdown table a section adds to report.md (the course's
// tables) comes out as an HTML table with no change here.
std::string markdownToHtml(const std::string& md);
// A Markdown table cell from any text (a file name, a label): `|` and `\` escaped (markdownToHtml reads them back),
// line breaks as spaces; the HTML it becomes is escaped by markdownToHtml.
std::string markdownCell(const std::string& text);

}  // namespace imubench
