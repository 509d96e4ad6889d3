// A tool's options as one list of rows: each row's spellings, its value's
// placeholder, its help and the spec that checks it. The parse table and
// the help's option lines are both made from the rows, so that a range is
// written once (in the check) and an alias cannot be missing from either.
#pragma once

#include <map>
#include <string>
#include <vector>

#include "option_table.hpp"

namespace mrt::tools {

template <class Options>
struct OptionRow {
  std::vector<std::string> names;  // the first is the one the help leads with; none: a paragraph
  std::string value_name;          // "N", "FILE"; "" for a switch
  std::string help;                // "{range}" is replaced by `range`; without it, the range is appended
  OptionSpec<Options> spec;
  std::string range;               // what the check accepts, from the spec; "" if nothing to say
};

template <class Options>
OptionRow<Options> option_row(std::vector<std::string> names, std::string value_name, std::string help,
                              OptionSpec<Options> spec) {
  return {std::move(names), std::move(value_name), std::move(help), std::move(spec), ""};
}

template <class Options>
OptionRow<Options> option_row(std::vector<std::string> names, std::string value_name, std::string help,
                              RangedOptionSpec<Options> spec) {
  std::string range = spec.range;
  return {std::move(names), std::move(value_name), std::move(help), OptionSpec<Options>(std::move(spec)),
          std::move(range)};
}

// Text between the option lines (a heading, a paragraph), printed as is.
template <class Options>
OptionRow<Options> help_paragraph(std::string text) {
  return {{}, "", std::move(text), {}, ""};
}

// The parse table of the rows: every spelling of every option. With `seen`,
// each option taken also appends its first spelling there, so that checks
// after the parse can name the options given (an alias as its main name).
template <class Options>
std::map<std::string, OptionSpec<Options>> table_of(const std::vector<OptionRow<Options>> &rows,
                                                   std::vector<std::string> Options::*seen = nullptr) {
  std::map<std::string, OptionSpec<Options>> table;
  for (const OptionRow<Options> &row : rows) {
    if (row.names.empty()) continue;
    OptionSpec<Options> spec = row.spec;
    if (seen) {
      spec.handle = [seen, main = row.names.front(), inner = row.spec.handle](const std::string &v, Options &o) {
        std::string why = inner(v, o);
        if (why.empty()) (o.*seen).push_back(main);
        return why;
      };
    }
    for (const std::string &name : row.names) table[name] = spec;
  }
  return table;
}

namespace detail {

// Appends `text` to `out` wrapped at `width` columns, continuation lines
// indented by `indent`; `column` is where `out`'s last line stands.
inline void wrap_into(std::string &out, size_t column, const std::string &text, size_t indent, size_t width) {
  size_t i = 0;
  bool line_start = true;
  while (i < text.size()) {
    if (text[i] == '\n') {
      out += '\n' + std::string(indent, ' ');
      column = indent;
      line_start = true;
      ++i;
      continue;
    }
    if (text[i] == ' ') {
      ++i;
      continue;
    }
    size_t end = text.find_first_of(" \n", i);
    if (end == std::string::npos) end = text.size();
    const std::string word = text.substr(i, end - i);
    if (!line_start && column + 1 + word.size() > width) {
      out += '\n' + std::string(indent, ' ');
      column = indent;
      line_start = true;
    }
    if (!line_start) {
      out += ' ';
      ++column;
    }
    out += word;
    column += word.size();
    line_start = false;
    i = end;
  }
  out += '\n';
}

}  // namespace detail

// The rows as help lines: "  --name, --alias VALUE  help", the help from
// column 24 (below a lead longer than 40) wrapped at 80, each range where its help says "{range}" (or
// appended in parentheses); paragraphs as they are.
template <class Options>
std::string help_of(const std::vector<OptionRow<Options>> &rows) {
  constexpr size_t kHelpColumn = 24, kWidth = 80, kLongLead = 40;
  std::string out;
  for (const OptionRow<Options> &row : rows) {
    if (row.names.empty()) {
      out += row.help;
      continue;
    }
    if (row.help.empty()) continue;  // a hidden option: a paragraph describes it (as --publish* in mrt-fuse)
    std::string lead = "  ";
    for (size_t k = 0; k < row.names.size(); ++k) lead += (k ? ", " : "") + row.names[k];
    if (!row.value_name.empty()) lead += " " + row.value_name;
    std::string help = row.help;
    if (!row.range.empty())
      help = help.find("{range}") != std::string::npos ? with_range(help, row.range) : help + " (" + row.range + ")";
    out += lead;
    size_t column = lead.size();
    if (column + 2 <= kHelpColumn) {
      out += std::string(kHelpColumn - column, ' ');
      column = kHelpColumn;
    } else if (column > kLongLead) {  // the help would start too far right: below it
      out += '\n' + std::string(kHelpColumn, ' ');
      column = kHelpColumn;
    } else {
      out += "  ";
      column += 2;
    }
    detail::wrap_into(out, column, help, kHelpColumn, kWidth);
  }
  return out;
}

// A tool's rows built up in order, with parts written for a member of the
// options (the tracker's options inside mrt-replay's): the table and the
// help of one list.
template <class Options>
class OptionList {
 public:
  // Help text printed as it is (a section heading, a note).
  void text(std::string block) { rows_.push_back(help_paragraph<Options>(std::move(block))); }
  void add(std::string name, std::string value_name, OptionSpec<Options> spec, std::string help,
           std::vector<std::string> aliases = {}) {
    add_row(std::move(name), std::move(value_name), std::move(spec), "", std::move(help), std::move(aliases));
  }
  void add(std::string name, std::string value_name, RangedOptionSpec<Options> spec, std::string help,
           std::vector<std::string> aliases = {}) {
    std::string range = spec.range;
    add_row(std::move(name), std::move(value_name), OptionSpec<Options>(std::move(spec)), std::move(range),
            std::move(help), std::move(aliases));
  }
  void add_switch(std::string name, OptionSpec<Options> spec, std::string help) {
    add(std::move(name), "", std::move(spec), std::move(help));
  }
  void add_rows(std::vector<OptionRow<Options>> rows) {
    for (auto &row : rows) rows_.push_back(std::move(row));
  }
  // Every row of `part` (a list written for the Inner held in `member`), in
  // its order, paragraphs included.
  template <class Inner>
  void add_nested(Inner Options::*member, const OptionList<Inner> &part) {
    for (const OptionRow<Inner> &row : part.rows())
      rows_.push_back({row.names, row.value_name, row.help,
                       row.names.empty() ? OptionSpec<Options>{} : part_option(member, row.spec), row.range});
  }
  std::map<std::string, OptionSpec<Options>> table() const { return table_of(rows_); }
  std::string help_text() const { return help_of(rows_); }
  const std::vector<OptionRow<Options>> &rows() const { return rows_; }

 private:
  void add_row(std::string name, std::string value_name, OptionSpec<Options> spec, std::string range,
               std::string help, std::vector<std::string> aliases) {
    std::vector<std::string> names{std::move(name)};
    for (auto &a : aliases) names.push_back(std::move(a));
    rows_.push_back({std::move(names), std::move(value_name), std::move(help), std::move(spec), std::move(range)});
  }
  std::vector<OptionRow<Options>> rows_;
};

// The help rows every tool ends its option list with: -h/--help and
// --version, which parse_with_table itself answers.
template <class Options>
std::vector<OptionRow<Options>> help_and_version_rows() {
  return {help_paragraph<Options>("  -h, --help            this text\n"
                                  "  --version             the version\n")};
}

// help_of the rows with help_and_version_rows after them: a tool's whole
// option listing.
template <class Options>
std::string help_with_version_of(std::vector<OptionRow<Options>> rows) {
  for (OptionRow<Options> &row : help_and_version_rows<Options>()) rows.push_back(std::move(row));
  return help_of(rows);
}

}  // namespace mrt::tools
