// Markdown -> HTML through cmark-gfm (CommonMark with GitHub's table extension, Debian libcmark-gfm-dev). What this
// file adds to the library is the pages' policy, applied on the parsed document before it is rendered:
// - a link is kept only when its target is relative, a #fragment, or http, https, mailto; any other becomes its text;
// - images are left out (the pages draw their own plots);
// - raw HTML is shown as the text it is (escaped), never passed through.
#include "app/outputs/markdown_html.h"

#include <cmark-gfm-core-extensions.h>
#include <cmark-gfm.h>

#include <cctype>
#include <cstdio>
#include <cstdlib>
#include <mutex>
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

std::string urlSegment(const std::string& s) {
  std::string o;
  for (unsigned char c : s) {
    if (std::isalnum(c) || c == '-' || c == '.' || c == '_' || c == '~') {
      o += static_cast<char>(c);
    } else {
      char b[4];
      std::snprintf(b, sizeof(b), "%%%02X", c);
      o += b;
    }
  }
  return o;
}

namespace {

// A link target the page may follow: relative (no scheme), #fragment, or http, https, mailto. A browser ignores ASCII
// whitespace and control characters inside a scheme and its case ("JaVa\tScRiPt:"), so they are ignored here too.
bool safeHref(const char* href) {
  std::string t;
  for (const unsigned char* p = reinterpret_cast<const unsigned char*>(href ? href : ""); *p; ++p)
    if (*p > 0x20 && *p != 0x7F) t += static_cast<char>(std::tolower(*p));
  const size_t colon = t.find(':');
  if (colon == std::string::npos) return true;
  const size_t cut = t.find_first_of("/?#");
  if (cut != std::string::npos && cut < colon) return true;  // the ':' is in a path, query or fragment: relative
  const std::string scheme = t.substr(0, colon);
  return scheme == "http" || scheme == "https" || scheme == "mailto";
}

// Moves `node`'s children before it, then frees it: a link becomes its text.
void unwrap(cmark_node* node) {
  while (cmark_node* child = cmark_node_first_child(node)) cmark_node_insert_before(node, child);
  cmark_node_free(node);
}

// Replaces `node` by a text node (inline) or a paragraph holding one (block) of its literal.
void asText(cmark_node* node, bool block) {
  const char* literal = cmark_node_get_literal(node);
  cmark_node* text = cmark_node_new(CMARK_NODE_TEXT);
  cmark_node_set_literal(text, literal ? literal : "");
  if (block) {
    cmark_node* para = cmark_node_new(CMARK_NODE_PARAGRAPH);
    cmark_node_append_child(para, text);
    text = para;
  }
  cmark_node_replace(node, text);
  cmark_node_free(node);
}

// The nodes the policy changes, found first (the tree is not changed while it is walked), then changed.
void applyPolicy(cmark_node* doc) {
  std::vector<cmark_node*> links, images, html_inline, html_block;
  cmark_iter* it = cmark_iter_new(doc);
  for (cmark_event_type ev; (ev = cmark_iter_next(it)) != CMARK_EVENT_DONE;) {
    if (ev != CMARK_EVENT_ENTER) continue;
    cmark_node* n = cmark_iter_get_node(it);
    switch (cmark_node_get_type(n)) {
      case CMARK_NODE_LINK:
        if (!safeHref(cmark_node_get_url(n))) links.push_back(n);
        break;
      case CMARK_NODE_IMAGE: images.push_back(n); break;
      case CMARK_NODE_HTML_INLINE: html_inline.push_back(n); break;
      case CMARK_NODE_HTML_BLOCK: html_block.push_back(n); break;
      default: break;
    }
  }
  cmark_iter_free(it);
  for (cmark_node* n : html_inline) asText(n, false);
  for (cmark_node* n : html_block) asText(n, true);
  // Images before links: an image inside an unsafe link goes with its own node, not with the link's.
  for (cmark_node* n : images) {
    cmark_node* parent = cmark_node_parent(n);
    cmark_node_free(n);
    // A paragraph that held only the image would be an empty <p>.
    if (parent && cmark_node_get_type(parent) == CMARK_NODE_PARAGRAPH && !cmark_node_first_child(parent))
      cmark_node_free(parent);
  }
  for (cmark_node* n : links) unwrap(n);
}

}  // namespace

std::string markdownToHtml(const std::string& md) {
  static std::once_flag registered;
  std::call_once(registered, [] { cmark_gfm_core_extensions_ensure_registered(); });
  // CMARK_OPT_DEFAULT is the library's safe mode: raw HTML and javascript:/vbscript:/file:/data: links are not
  // rendered; the policy above is stricter still.
  const int options = CMARK_OPT_DEFAULT;
  cmark_parser* parser = cmark_parser_new(options);
  if (cmark_syntax_extension* table = cmark_find_syntax_extension("table"))
    cmark_parser_attach_syntax_extension(parser, table);
  cmark_parser_feed(parser, md.data(), md.size());
  cmark_node* doc = cmark_parser_finish(parser);
  applyPolicy(doc);
  char* html = cmark_render_html(doc, options, cmark_parser_get_syntax_extensions(parser));
  std::string out = html ? html : "";
  std::free(html);
  cmark_node_free(doc);
  cmark_parser_free(parser);
  return out;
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
