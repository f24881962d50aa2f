#include "fogcal/report/document.hpp"

#include <cassert>
#include <cctype>
#include <fstream>
#include <iterator>

#include <fmt/format.h>

#include "fogcal/core/error.hpp"
#include "fogcal/core/output_file.hpp"

namespace fogcal::report {

namespace fs = std::filesystem;

namespace {

std::string escape(const std::string& s) {
  std::string out;
  for (char c : s) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

std::string mime_of(const fs::path& p) {
  return p.extension() == ".svg" ? "image/svg+xml" : "image/png";
}

// Page style: readable measure, tables that scroll sideways on narrow screens, figures scaled to
// the page.
constexpr const char* kStyle =
    R"(body{font-family:sans-serif;max-width:60em;margin:2em auto;padding:0 1em;line-height:1.45;color:#222}
table{border-collapse:collapse;margin:1em 0;font-size:90%;display:block;overflow-x:auto}
th,td{border:1px solid #bbb;padding:0.25em 0.5em;text-align:right}
th{background:#eee}td:first-child,th:first-child{text-align:left}
figure{margin:1.5em 0}figure img{max-width:100%;height:auto;border:1px solid #ddd}
figcaption{font-size:90%;color:#444}code{background:#f3f3f3;padding:0 0.2em}
nav.toc{background:#f7f7f7;padding:0.5em 1em;border:1px solid #ddd})";

}  // namespace

std::string slug(const std::string& text) {
  std::string s;
  bool dash = false;
  for (unsigned char c : text) {
    if (std::isalnum(c)) {
      if (dash && !s.empty()) s += '-';
      s += static_cast<char>(std::tolower(c));
      dash = false;
    } else {
      dash = true;
    }
  }
  return s.empty() ? "section" : s;
}

std::string inline_html(const std::string& t) {
  std::string out;
  std::size_t i = 0;
  auto closing = [&](const std::string& mark, std::size_t from) { return t.find(mark, from); };
  while (i < t.size()) {
    if (t.compare(i, 2, "**") == 0) {
      const std::size_t e = closing("**", i + 2);
      if (e != std::string::npos) {
        out += "<strong>" + inline_html(t.substr(i + 2, e - i - 2)) + "</strong>";
        i = e + 2;
        continue;
      }
    }
    if (t[i] == '`') {
      const std::size_t e = closing("`", i + 1);
      if (e != std::string::npos) {
        out += "<code>" + escape(t.substr(i + 1, e - i - 1)) + "</code>";
        i = e + 1;
        continue;
      }
    }
    if (t[i] == '*' && i + 1 < t.size() && t[i + 1] != ' ') {
      const std::size_t e = closing("*", i + 1);
      if (e != std::string::npos && e > i + 1) {
        out += "<em>" + inline_html(t.substr(i + 1, e - i - 1)) + "</em>";
        i = e + 1;
        continue;
      }
    }
    if (t[i] == '[') {
      const std::size_t close = t.find("](", i);
      const std::size_t end = close == std::string::npos ? close : t.find(')', close);
      if (end != std::string::npos && t.find('\n', i) > end) {
        out += "<a href=\"" + escape(t.substr(close + 2, end - close - 2)) + "\">" +
               inline_html(t.substr(i + 1, close - i - 1)) + "</a>";
        i = end + 1;
        continue;
      }
    }
    out += escape(std::string(1, t[i]));
    ++i;
  }
  return out;
}

std::string base64(const std::string& in) {
  static constexpr char kTable[] =
      "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  out.reserve((in.size() + 2) / 3 * 4);
  std::size_t i = 0;
  for (; i + 2 < in.size(); i += 3) {
    const auto n = (static_cast<unsigned>(static_cast<unsigned char>(in[i])) << 16) |
                   (static_cast<unsigned>(static_cast<unsigned char>(in[i + 1])) << 8) |
                   static_cast<unsigned>(static_cast<unsigned char>(in[i + 2]));
    out += kTable[(n >> 18) & 63];
    out += kTable[(n >> 12) & 63];
    out += kTable[(n >> 6) & 63];
    out += kTable[n & 63];
  }
  if (i < in.size()) {
    unsigned n = static_cast<unsigned>(static_cast<unsigned char>(in[i])) << 16;
    if (i + 1 < in.size()) n |= static_cast<unsigned>(static_cast<unsigned char>(in[i + 1])) << 8;
    out += kTable[(n >> 18) & 63];
    out += kTable[(n >> 12) & 63];
    out += i + 1 < in.size() ? kTable[(n >> 6) & 63] : '=';
    out += '=';
  }
  return out;
}

std::string Document::heading(int level, const std::string& text, std::string id) {
  Block b;
  b.kind = Block::Kind::heading;
  b.level = level;
  b.text = text;
  b.id = id.empty() ? slug(text) : std::move(id);
  blocks_.push_back(b);
  return b.id;
}

void Document::paragraph(std::string text) {
  Block b;
  b.kind = Block::Kind::paragraph;
  b.text = std::move(text);
  blocks_.push_back(std::move(b));
}

void Document::table(Table t) {
  for ([[maybe_unused]] const auto& row : t.rows) assert(row.size() == t.header.size());
  Block b;
  b.kind = Block::Kind::table;
  b.table = std::move(t);
  blocks_.push_back(std::move(b));
}

void Document::figure(std::string file, std::string caption) {
  Block b;
  b.kind = Block::Kind::figure;
  b.file = std::move(file);
  b.text = std::move(caption);
  blocks_.push_back(std::move(b));
}

void Document::list(std::vector<std::string> items, bool numbered) {
  Block b;
  b.kind = numbered ? Block::Kind::numbered_list : Block::Kind::list;
  b.items = std::move(items);
  blocks_.push_back(std::move(b));
}

std::string Document::markdown() const {
  std::string md = "# " + title_ + "\n\n";
  for (const Block& b : blocks_) {
    switch (b.kind) {
      case Block::Kind::heading:
        md += std::string(static_cast<std::size_t>(b.level), '#') + " " + b.text + "\n\n";
        break;
      case Block::Kind::paragraph:
        md += b.text + "\n\n";
        break;
      case Block::Kind::table: {
        auto row = [](const std::vector<std::string>& cells) {
          std::string s = "|";
          for (const auto& c : cells) s += " " + c + " |";
          return s + "\n";
        };
        md += row(b.table.header);
        md += "|";
        for (std::size_t i = 0; i < b.table.header.size(); ++i) md += "---|";
        md += "\n";
        for (const auto& r : b.table.rows) md += row(r);
        md += "\n";
        break;
      }
      case Block::Kind::figure:
        md += fmt::format("![{}]({})\n\n*{}*\n\n", b.text, b.file, b.text);
        break;
      case Block::Kind::list:
      case Block::Kind::numbered_list:
        for (std::size_t i = 0; i < b.items.size(); ++i) {
          md += (b.kind == Block::Kind::list ? std::string("- ") : fmt::format("{}. ", i + 1)) +
                b.items[i] + "\n";
        }
        md += "\n";
        break;
    }
  }
  return md;
}

std::string Document::html(const fs::path& dir) const {
  std::string body, toc;
  int figure_number = 0;
  for (const Block& b : blocks_) {
    switch (b.kind) {
      case Block::Kind::heading:
        body += fmt::format("<h{0} id=\"{1}\">{2}</h{0}>\n", b.level, b.id, inline_html(b.text));
        if (b.level == 2)
          toc += fmt::format("<li><a href=\"#{}\">{}</a></li>\n", b.id, inline_html(b.text));
        break;
      case Block::Kind::paragraph:
        body += "<p>" + inline_html(b.text) + "</p>\n";
        break;
      case Block::Kind::table:
        body += "<table>\n<thead><tr>";
        for (const auto& h : b.table.header) body += "<th>" + inline_html(h) + "</th>";
        body += "</tr></thead>\n<tbody>\n";
        for (const auto& r : b.table.rows) {
          body += "<tr>";
          for (const auto& c : r) body += "<td>" + inline_html(c) + "</td>";
          body += "</tr>\n";
        }
        body += "</tbody>\n</table>\n";
        break;
      case Block::Kind::figure: {
        const fs::path p = dir / b.file;
        std::ifstream in(written_output(p), std::ios::binary);
        if (!in) throw_input_error(p.string(), 0, "figure to embed in the HTML report is missing");
        const std::string bytes((std::istreambuf_iterator<char>(in)), {});
        body += fmt::format(
            "<figure id=\"figure-{}\"><img src=\"data:{};base64,{}\" alt=\"{}\">"
            "<figcaption>{}</figcaption></figure>\n",
            ++figure_number, mime_of(p), base64(bytes), escape(b.text), inline_html(b.text));
        break;
      }
      case Block::Kind::list:
      case Block::Kind::numbered_list: {
        const char* tag = b.kind == Block::Kind::list ? "ul" : "ol";
        body += fmt::format("<{}>\n", tag);
        for (const auto& i : b.items) body += "<li>" + inline_html(i) + "</li>\n";
        body += fmt::format("</{}>\n", tag);
        break;
      }
    }
  }
  return fmt::format(
      "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<meta "
      "name=\"viewport\" content=\"width=device-width, initial-scale=1\">\n<title>{0}</title>\n"
      "<style>\n{1}\n</style>\n</head>\n<body>\n<h1>{0}</h1>\n<nav class=\"toc\"><strong>"
      "Contents</strong>\n<ol>\n{2}</ol></nav>\n{3}</body>\n</html>\n",
      escape(title_), kStyle, toc, body);
}

}  // namespace fogcal::report
