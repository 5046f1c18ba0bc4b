#include "sim/document.hpp"

namespace animat::sim {

void Document::heading(int level, std::string text) { blocks_.push_back({Block::Kind::Heading, level, std::move(text), {}, {}}); }
void Document::text(std::string paragraph) { blocks_.push_back({Block::Kind::Text, 0, std::move(paragraph), {}, {}}); }
void Document::table(Table t) { blocks_.push_back({Block::Kind::Table, 0, {}, {}, std::move(t)}); }
void Document::figure(std::string stem, std::string caption) {
  blocks_.push_back({Block::Kind::Figure, 0, std::move(caption), std::move(stem), {}});
}
void Document::append(const Document& other) { blocks_.insert(blocks_.end(), other.blocks_.begin(), other.blocks_.end()); }

namespace {

std::string md_row(const std::vector<std::string>& cells) {
  std::string s = "|";
  for (const auto& c : cells) s += " " + c + " |";
  return s + "\n";
}

std::string escape(const std::string& s) {
  std::string out;
  for (char c : s) {
    if (c == '&') out += "&amp;";
    else if (c == '<') out += "&lt;";
    else if (c == '>') out += "&gt;";
    else if (c == '"') out += "&quot;";
    else out += c;
  }
  return out;
}

// Escaped text with `code` spans as <code>.
std::string inline_html(const std::string& s) {
  std::string out;
  bool code = false;
  std::string part;
  for (char c : s) {
    if (c == '`') {
      out += escape(part) + (code ? "</code>" : "<code>");
      part.clear();
      code = !code;
    } else {
      part += c;
    }
  }
  out += escape(part);
  if (code) out += "</code>";
  return out;
}

}  // namespace

std::string Document::markdown() const {
  std::string md;
  for (const auto& b : blocks_) {
    switch (b.kind) {
      case Block::Kind::Heading: md += std::string(b.level, '#') + " " + b.text + "\n\n"; break;
      case Block::Kind::Text: md += b.text + "\n\n"; break;
      case Block::Kind::Table: {
        md += md_row(b.table.header);
        md += md_row(std::vector<std::string>(b.table.header.size(), "---"));
        for (const auto& r : b.table.rows) md += md_row(r);
        md += "\n";
        break;
      }
      case Block::Kind::Figure:
        md += "![" + b.text + "](" + b.stem + ".png)\n\n" + b.text + " ([SVG](" + b.stem + ".svg), [CSV](" + b.stem + ".csv))\n\n";
        break;
    }
  }
  return md;
}

std::string Document::html(const std::string& title) const {
  std::string h = "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<title>" + escape(title) +
                  "</title>\n<style>\nbody{font-family:'DejaVu Sans',sans-serif;max-width:60em;margin:2em auto;padding:0 1em;"
                  "line-height:1.45;color:#222}\ntable{border-collapse:collapse;margin:1em 0}\nth,td{border:1px solid #bbb;"
                  "padding:.25em .6em;text-align:left;vertical-align:top}\nth{background:#eee}\nimg{max-width:100%}\n"
                  "figure{margin:1.5em 0}\ncode{background:#f3f3f3;padding:0 .2em}\n</style>\n</head>\n<body>\n";
  for (const auto& b : blocks_) {
    switch (b.kind) {
      case Block::Kind::Heading: {
        const std::string level = std::to_string(b.level);
        h.append("<h").append(level).append(">").append(inline_html(b.text)).append("</h").append(level).append(">\n");
        break;
      }
      case Block::Kind::Text: h += "<p>" + inline_html(b.text) + "</p>\n"; break;
      case Block::Kind::Table: {
        h += "<table>\n<tr>";
        for (const auto& c : b.table.header) h += "<th>" + inline_html(c) + "</th>";
        h += "</tr>\n";
        for (const auto& r : b.table.rows) {
          h += "<tr>";
          for (const auto& c : r) h += "<td>" + inline_html(c) + "</td>";
          h += "</tr>\n";
        }
        h += "</table>\n";
        break;
      }
      case Block::Kind::Figure:
        h += "<figure>\n<a href=\"" + escape(b.stem) + ".svg\"><img src=\"" + escape(b.stem) + ".png\" alt=\"" + escape(b.text) +
             "\"></a>\n<figcaption>" + inline_html(b.text) + " (<a href=\"" + escape(b.stem) + ".svg\">SVG</a>, <a href=\"" +
             escape(b.stem) + ".csv\">CSV</a>)</figcaption>\n</figure>\n";
        break;
    }
  }
  return h + "</body>\n</html>\n";
}

std::vector<std::string> Document::files() const {
  std::vector<std::string> f;
  for (const auto& b : blocks_)
    if (b.kind == Block::Kind::Figure)
      for (const char* ext : {".png", ".svg", ".csv"}) f.push_back(b.stem + ext);
  return f;
}

}  // namespace animat::sim
