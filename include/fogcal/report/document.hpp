/// @file
/// A report as a list of blocks (headings, paragraphs, tables, figures, lists) rendered two
/// ways from the same content: Markdown (report.md, figures linked beside it) and one
/// self-contained HTML page (report.html: the figures embedded as data: URIs, a table of
/// contents linking every section, no external resource), so that the page can be mailed or
/// archived alone.
///
/// Inline text is the Markdown subset the renderers agree on: **bold**, *italic*, `code`,
/// [text](#anchor) links to sections, and plain Unicode. HTML special characters are escaped.
/// Section anchors are slugs of the heading text (lower case, runs of other characters -> "-").
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace fogcal::report {

struct Table {
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;  ///< each as long as the header
};

struct Block {
  enum class Kind { heading, paragraph, table, figure, list, numbered_list };
  Kind kind = Kind::paragraph;
  int level = 2;     ///< heading level
  std::string text;  ///< heading, paragraph, figure caption
  std::string id;    ///< heading anchor
  std::string file;  ///< figure image, relative to the report's folder
  Table table;
  std::vector<std::string> items;  ///< lists
};

class Document {
 public:
  explicit Document(std::string title) : title_(std::move(title)) {}

  /// A heading; its anchor is slug(text) unless given. Returns the anchor.
  std::string heading(int level, const std::string& text, std::string id = {});
  void paragraph(std::string text);
  /// InputError-free: a row shorter or longer than the header is an internal error (assert).
  void table(Table t);
  void figure(std::string file, std::string caption);
  void list(std::vector<std::string> items, bool numbered = false);

  const std::string& title() const { return title_; }
  const std::vector<Block>& blocks() const { return blocks_; }

  std::string markdown() const;
  /// The page; figures are read from `dir` and embedded (InputError naming a missing one).
  std::string html(const std::filesystem::path& dir) const;

 private:
  std::string title_;
  std::vector<Block> blocks_;
};

/// The anchor of a heading text.
std::string slug(const std::string& text);
/// Inline Markdown (see the file comment) to HTML, escaped.
std::string inline_html(const std::string& text);
/// RFC 4648 base64.
std::string base64(const std::string& bytes);

}  // namespace fogcal::report
