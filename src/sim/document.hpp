// A report as blocks (headings, paragraphs, tables, figures) rendered two ways from one source:
// Markdown (results.md, report.md) and static HTML (index.html, no JavaScript), so the two
// cannot disagree. Inline markup is limited to `code` spans; everything else is text (HTML
// escapes it). A figure is a file stem relative to the document: stem.png is shown, stem.svg
// and stem.csv are linked.
#pragma once
#include <string>
#include <vector>

namespace animat::sim {

struct Table {
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;
};

struct Block {
  enum class Kind { Heading, Text, Table, Figure };
  Kind kind = Kind::Text;
  int level = 0;     // heading level
  std::string text;  // heading, paragraph, figure caption
  std::string stem;  // figure file stem
  Table table;
};

class Document {
 public:
  void heading(int level, std::string text);
  void text(std::string paragraph);
  void table(Table t);
  void figure(std::string stem, std::string caption);
  void append(const Document& other);
  const std::vector<Block>& blocks() const { return blocks_; }

  std::string markdown() const;
  std::string html(const std::string& title) const;
  // Every file the document links or shows (figures' .png, .svg and .csv), relative paths.
  std::vector<std::string> files() const;

 private:
  std::vector<Block> blocks_;
};

}  // namespace animat::sim
